// SimulationController without a window (no display): a seek back replays the session to the very
// sea it showed, a wind set after a seek back rewrites the later edits, and the wave gauges'
// records are the surface at the gauge at each sample time, follow seeks, are capped and write a
// CSV that reads back.
#include "SmallScenario.h"

#include <seastate/app/gui/window/SimulationController.h>
#include <seastate/core/records/RecordStatistics.h>
#include <seastate/core/records/WaveGauge.h>
#include <seastate/core/session/SeaSession.h>
#include <seastate/vis/datasets/SurfaceArrays.h>
#include <seastate/vis/datasets/SurfacePolyData.h>

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

using namespace seastate;

namespace {

/// The surface's points and every point array, in order.
std::vector<double> surfaceValues(app::SimulationController& controller) {
    controller.updateSurface();
    vtkPolyData* data = controller.surface().polyData();
    std::vector<double> values;
    for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
        double p[3];
        data->GetPoint(i, p);
        values.insert(values.end(), p, p + 3);
    }
    for (int k = 0; k < data->GetPointData()->GetNumberOfArrays(); ++k) {
        vtkDataArray* array = data->GetPointData()->GetArray(k);
        for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i) {
            values.push_back(
                array->GetComponent(i / array->GetNumberOfComponents(),
                                    static_cast<int>(i % array->GetNumberOfComponents())));
        }
    }
    return values;
}

} // namespace

TEST(SimulationController, seekBackReplaysTheSeaItShowed) {
    // Frames of irregular length with a run of wind edits and a viewpoint moved by hand; a
    // seek back to 1.3 s shows, bit for bit, what a controller stepped straight there shows,
    // and a seek forward again the sea of the first pass.
    app::SimulationController shown(test::smallScenario());
    app::SimulationController straight(test::smallScenario());
    shown.setSurfaceArrays(vis::kAllSurfaceArrays);
    straight.setSurfaceArrays(vis::kAllSurfaceArrays);
    const auto play = [](app::SimulationController& c, int frames) {
        for (int i = 0; i < frames; ++i) {
            c.advance(0.013 + 0.011 * (i % 3));
            if (i == 40 || i == 41) {
                c.setWind(13.0 + 0.5 * (i - 40), 0.2);
            }
        }
    };
    play(shown, 120); // about 2.7 s
    shown.moveViewpoint(6.0, -2.5);
    const double end = shown.time();
    const std::vector<double> atEnd = surfaceValues(shown);
    ASSERT_GT(end, 2.0);
    ASSERT_DOUBLE_EQ(shown.latestTime(), end);

    play(straight, 60);
    straight.seek(1.3); // the viewpoint moved at the end is not moved yet at 1.3 s
    ASSERT_NE(straight.viewX(), shown.viewX());
    shown.seek(1.3);
    ASSERT_DOUBLE_EQ(shown.time(), 1.3);
    ASSERT_EQ(shown.session().edits().size(), std::size_t{2});
    ASSERT_EQ(surfaceValues(shown), surfaceValues(straight));
    ASSERT_DOUBLE_EQ(shown.viewX(), straight.viewX());
    ASSERT_DOUBLE_EQ(shown.latestTime(), end); // the timeline still reaches the end

    shown.seek(end);
    ASSERT_EQ(surfaceValues(shown), atEnd); // the viewpoint moved again at its time
    // The Hs history is that of the time shown: nothing later than it.
    shown.seek(0.5);
    ASSERT_FALSE(shown.history().t.empty());
    ASSERT_LE(shown.history().t.back(), 0.5);
    ASSERT_THROW(shown.seek(-1.0), std::invalid_argument);
}

TEST(SimulationController, aWindSetAfterASeekBackRewritesTheLaterEdits) {
    app::SimulationController controller(test::smallScenario());
    for (int i = 0; i < 60; ++i) {
        controller.advance(1.0 / 30.0);
        if (i == 10 || i == 50) {
            controller.setWind(9.0 + i / 10.0, 0.0);
        }
    }
    ASSERT_EQ(controller.session().edits().size(), std::size_t{2});
    const double editTime = controller.session().edits().front().time;
    controller.seek(1.0); // between the two edits
    controller.setWind(15.0, 0.5);
    const auto& edits = controller.session().edits();
    ASSERT_EQ(edits.size(), std::size_t{2});
    ASSERT_DOUBLE_EQ(edits.front().time, editTime);
    ASSERT_DOUBLE_EQ(edits.back().time, 1.0);
    ASSERT_DOUBLE_EQ(edits.back().speed, 15.0);
    ASSERT_DOUBLE_EQ(controller.latestTime(), 1.0);
}

TEST(SimulationControllerGauges, recordTheSurfaceAtTheirPositionAtEachSampleTime) {
    // Frames of irregular length through a ramp; each sample is the Eulerian gauge of a
    // session stepped straight to the sample's time (to the solver's tolerance), every 0.1 s.
    app::SimulationController controller(test::smallScenario());
    controller.addGauge(3.7, -2.2);
    for (int i = 0; i < 90; ++i) {
        controller.advance(0.013 + 0.011 * (i % 3));
    }
    const core::GaugeRecord& record = controller.gauges().gauges().front();
    ASSERT_GE(record.t.size(), 15U);
    ASSERT_DOUBLE_EQ(record.t.front(), 0.0);
    core::SeaSession straight(test::smallScenario());
    for (std::size_t i = 0; i < record.t.size(); ++i) {
        ASSERT_NEAR(record.t[i], 0.1 * static_cast<double>(i), 1e-12);
        straight.advanceTo(record.t[i]);
        const core::GaugeReading reading =
            core::solveGauge(straight.waves(), 3.7, -2.2, record.t[i], 3.7, -2.2);
        ASSERT_EQ(reading.status, core::GaugeStatus::Converged);
        ASSERT_NEAR(record.eta[i], reading.sample.dy, 1e-8) << "t = " << record.t[i];
        ASSERT_NEAR(record.dx[i], reading.sample.dx, 1e-8);
    }
    ASSERT_LE(record.t.back(), controller.time());

    // A seek back drops the later samples; stepping on records them again, the same.
    const std::vector<double> eta = record.eta;
    const double last = record.t.back();
    controller.seek(0.75);
    ASSERT_DOUBLE_EQ(controller.gauges().gauges().front().t.back(), 0.7);
    controller.seek(last + 0.01);
    ASSERT_EQ(controller.gauges().gauges().front().eta.size(), eta.size());
    for (std::size_t i = 0; i < eta.size(); ++i) {
        ASSERT_NEAR(controller.gauges().gauges().front().eta[i], eta[i], 1e-8);
    }
}

TEST(SimulationControllerGauges, csvHasTheProbesColumnsAndReadsBack) {
    // Gauge 2 is placed 1 s after gauge 1: its cells before its first sample are empty.
    app::SimulationController controller(test::smallScenario());
    controller.addGauge(0.0, 0.0);
    controller.seek(1.0);
    controller.addGauge(5.0, 5.0);
    controller.seek(8.0);
    const std::string csv = controller.gauges().csv();
    ASSERT_EQ(csv.rfind("# SeaState wave gauges", 0), 0U);
    ASSERT_NE(csv.find("\nt,eta_1,dx_1,dz_1,folded_1,eta_2,dx_2,dz_2,folded_2\n"),
              std::string::npos);
    ASSERT_NE(csv.find("\n0.5,"), std::string::npos);
    ASSERT_NE(csv.find(",,,,\n"), std::string::npos); // gauge 2 before it was placed
    std::size_t rows = 0;
    for (const char c : csv) {
        rows += c == '\n' ? 1U : 0U;
    }
    ASSERT_EQ(rows, std::size_t{2 + 81}); // comment, header, t = 0 ... 8 s
    const core::GaugeRecords::Analysis analysis = controller.gauges().analyse(0);
    ASSERT_TRUE(analysis.ok);
    ASSERT_EQ(analysis.statistics.samples, 81);
    ASSERT_GT(analysis.statistics.hs, 0.0);
}

TEST(SimulationControllerGauges, gaugesAndTheirRecordsAreCapped) {
    // At most kMaxGauges gauges; a record keeps its last kMaxSeconds (one sample a tenth of a
    // second), the older samples dropped.
    app::SimulationController controller(test::smallScenario());
    controller.addGauge(0.0, 0.0);
    for (std::size_t i = 1; i < core::GaugeRecords::kMaxGauges; ++i) {
        controller.removeGauge(i); // out of range: ignored
        controller.addGauge(static_cast<double>(i), 0.0);
    }
    ASSERT_THROW(controller.addGauge(99.0, 0.0), std::invalid_argument);
    while (controller.gauges().gauges().size() > 1) {
        controller.removeGauge(controller.gauges().gauges().size() - 1);
    }
    ASSERT_THROW(controller.addGauge(std::nan(""), 0.0), std::invalid_argument);
    controller.seek(core::GaugeRecords::kMaxSeconds + 50.0);
    const core::GaugeRecord& record = controller.gauges().gauges().front();
    const auto kept =
        static_cast<std::size_t>(core::GaugeRecords::kMaxSeconds / core::GaugeRecords::kInterval) +
        1;
    ASSERT_EQ(record.t.size(), kept);
    ASSERT_NEAR(record.t.back(), core::GaugeRecords::kMaxSeconds + 50.0, 1e-6);
    ASSERT_NEAR(record.t.front(), 50.0, 1e-6);
}
