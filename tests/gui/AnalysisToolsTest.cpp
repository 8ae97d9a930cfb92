// The analysis tools of the GUI. The timeline: a seek back replays the session to the very sea it
// showed, a wind set after a seek back rewrites the later edits, and the window's steps, slider
// and charts follow the time. The wave gauges: their records are the surface at the gauge at each
// sample time, they follow seeks, a click on the sea places one, and their CSV reads back.
#include "ChartSaving.h"
#include "ChartsDock.h"
#include "DirectionsDock.h"
#include "GaugeDock.h"
#include "MainWindow.h"
#include "MainWindowParts.h"
#include "ShownWindow.h"
#include "SimulationController.h"
#include "Timeline.h"
#include "TimelineScale.h"
#include "ViewActions.h"

#include <seastate/core/RecordStatistics.h>
#include <seastate/core/WaveGauge.h>
#include <seastate/vis/ChartOverlays.h>
#include <seastate/vis/ChartPicking.h>
#include <seastate/vis/DirectionChart.h>
#include <seastate/vis/SurfaceArrays.h>
#include <seastate/vis/SurfacePolyData.h>

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QLabel>
#include <QSettings>
#include <QSlider>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QToolTip>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkChartXY.h>
#include <vtkDataArray.h>
#include <vtkPlot.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

using namespace seastate;

namespace {

core::Scenario smallScenario() {
    core::Scenario scenario;
    scenario.grid.cells = 16;
    scenario.grid.levels = 2;
    scenario.wind = {{0.0, 8.0, 0.0, core::WindChange::Step},
                     {0.8, 12.0, 0.4, core::WindChange::Ramp}};
    return scenario;
}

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

constexpr double kPi = 3.14159265358979323846;

/// |a - b| as an angle, in [0, pi] (rad).
double angleBetween(double a, double b) {
    return std::abs(std::remainder(a - b, 2.0 * kPi));
}

/// The circular mean of the directions (rad) of the points the direction chart's plots of
/// `state` draw, and how many there are.
std::pair<double, int> meanPlottedDirection(const vis::DirectionChart& chart,
                                            vis::ComponentState state) {
    double sx = 0.0;
    double sz = 0.0;
    int n = 0;
    for (int size = 0; size < vis::DirectionChart::kSizeClasses; ++size) {
        vtkTable* table = chart.statePlot(state, size)->GetInput();
        for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row) {
            const double x = table->GetValue(row, 0).ToDouble();
            const double z = -table->GetValue(row, 1).ToDouble(); // drawn with +z down
            const double r = std::hypot(x, z);
            sx += x / r;
            sz += z / r;
            ++n;
        }
    }
    return {std::atan2(sz, sx), n};
}

/// The component of `points` (pixels of a chart's data) farthest from its nearest neighbour: the
/// one a pointer picks most surely.
std::size_t loneliestPoint(const std::vector<std::array<double, 2>>& points) {
    std::size_t best = 0;
    double bestGap = -1.0;
    for (std::size_t c = 0; c < points.size(); ++c) {
        double gap = 1e300;
        for (std::size_t d = 0; d < points.size(); ++d) {
            if (d != c) {
                gap = std::min(
                    gap, std::hypot(points[d][0] - points[c][0], points[d][1] - points[c][1]));
            }
        }
        if (gap > bestGap) {
            bestGap = gap;
            best = c;
        }
    }
    return best;
}

/// The component of `points` nearest `pixel`.
std::size_t nearestTo(const std::vector<std::array<double, 2>>& points,
                      const std::array<double, 2>& pixel) {
    std::size_t best = 0;
    for (std::size_t c = 1; c < points.size(); ++c) {
        if (std::hypot(points[c][0] - pixel[0], points[c][1] - pixel[1]) <
            std::hypot(points[best][0] - pixel[0], points[best][1] - pixel[1])) {
            best = c;
        }
    }
    return best;
}

/// Moves the mouse over the pixel (render window pixels, origin bottom left) of `view`, to the
/// nearest whole widget position; returns the render window pixel the mouse is at.
std::array<double, 2> moveMouseTo(QWidget* view, const std::array<double, 2>& pixel) {
    const qreal ratio = view->devicePixelRatioF();
    const QPoint at(static_cast<int>(std::lround(pixel[0] / ratio)),
                    static_cast<int>(std::lround(view->height() - 1 - pixel[1] / ratio)));
    QMouseEvent move(QEvent::MouseMove, at, view->mapToGlobal(at), Qt::NoButton, Qt::NoButton,
                     Qt::NoModifier);
    QApplication::sendEvent(view, &move);
    return {at.x() * ratio, (view->height() - 1 - at.y()) * ratio};
}

/// Hovers over the loneliest of `pixels` in `view` and checks that the tooltip names the
/// component nearest the mouse.
bool tooltipNamesTheComponent(QWidget* view, const std::vector<std::array<double, 2>>& pixels,
                              const std::vector<std::uint64_t>& ids) {
    const std::array<double, 2> mouse = moveMouseTo(view, pixels[loneliestPoint(pixels)]);
    const QString named = QStringLiteral("id %1\n").arg(ids[nearestTo(pixels, mouse)]);
    if (!QToolTip::text().contains(named)) {
        qWarning("tooltip \"%s\" does not name \"%s\"", qPrintable(QToolTip::text()),
                 qPrintable(named));
        return false;
    }
    return true;
}

core::Scenario steadyWind() {
    core::Scenario scenario;
    scenario.grid.cells = 16;
    scenario.grid.levels = 2;
    scenario.wind = {{0.0, 10.0, 0.0, core::WindChange::Step}};
    return scenario;
}

} // namespace

class AnalysisToolsTest : public QObject {
    Q_OBJECT

private slots:
    void seekBackReplaysTheSeaItShowed() {
        // Frames of irregular length with a run of wind edits and a viewpoint moved by hand; a
        // seek back to 1.3 s shows, bit for bit, what a controller stepped straight there shows,
        // and a seek forward again the sea of the first pass.
        app::SimulationController shown(smallScenario());
        app::SimulationController straight(smallScenario());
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
        QVERIFY(end > 2.0);
        QCOMPARE(shown.latestTime(), end);

        play(straight, 60);
        straight.seek(1.3); // the viewpoint moved at the end is not moved yet at 1.3 s
        QVERIFY(straight.viewX() != shown.viewX());
        shown.seek(1.3);
        QCOMPARE(shown.time(), 1.3);
        QCOMPARE(shown.session().edits().size(), std::size_t{2});
        QVERIFY(surfaceValues(shown) == surfaceValues(straight));
        QCOMPARE(shown.viewX(), straight.viewX());
        QCOMPARE(shown.latestTime(), end); // the timeline still reaches the end

        shown.seek(end);
        QVERIFY(surfaceValues(shown) == atEnd); // the viewpoint moved again at its time
        // The Hs history is that of the time shown: nothing later than it.
        shown.seek(0.5);
        QVERIFY(!shown.history().t.empty());
        QVERIFY(shown.history().t.back() <= 0.5);
        QVERIFY_EXCEPTION_THROWN(shown.seek(-1.0), std::invalid_argument);
    }

    void aWindSetAfterASeekBackRewritesTheLaterEdits() {
        app::SimulationController controller(smallScenario());
        for (int i = 0; i < 60; ++i) {
            controller.advance(1.0 / 30.0);
            if (i == 10 || i == 50) {
                controller.setWind(9.0 + i / 10.0, 0.0);
            }
        }
        QCOMPARE(controller.session().edits().size(), std::size_t{2});
        const double editTime = controller.session().edits().front().time;
        controller.seek(1.0); // between the two edits
        controller.setWind(15.0, 0.5);
        const auto& edits = controller.session().edits();
        QCOMPARE(edits.size(), std::size_t{2});
        QCOMPARE(edits.front().time, editTime);
        QCOMPARE(edits.back().time, 1.0);
        QCOMPARE(edits.back().speed, 15.0);
        QCOMPARE(controller.latestTime(), 1.0);
    }

    void stepsAndSliderMoveTheWindowsTime() {
        QTemporaryDir settings;
        const auto window = test::shownWindow(smallScenario(), QSize(1024, 700));
        QVERIFY(window);
        for (int i = 0; i < 10; ++i) {
            window->frame();
        }
        app::Timeline* timeline = window->parts().timeline;
        QAction* pause = window->actions()->pause();
        QVERIFY(!pause->isChecked());

        const double before = window->controller().time();
        QTest::keyClick(window->parts().view, Qt::Key_Period);
        QVERIFY(pause->isChecked()); // a step pauses on its frame
        QCOMPARE(window->controller().time(), before + app::Timeline::kStep);
        window->frame();
        window->frame();
        QCOMPARE(window->controller().time(), before + app::Timeline::kStep);
        QTest::keyClick(window->parts().view, Qt::Key_Comma);
        QTest::keyClick(window->parts().view, Qt::Key_Comma);
        QCOMPARE(window->controller().time(), before - app::Timeline::kStep);

        // The slider reaches the scenario's end and shows the time it is set to; the charts
        // follow: after the ramp (8 to 12 m/s, ending at 0.8 s) the spectrum chart shows the 12 m/s
        // sea's Hs.
        QSlider* slider = timeline->slider();
        QCOMPARE(slider->maximum(),
                 app::TimelineScale(window->controller().time(), window->timelineEnd()).lastTick());
        slider->setValue(60); // 3 s
        QCOMPARE(window->controller().time(), 60 * app::TimelineScale::kTick);
        QCOMPARE(window->controller().windSpeed(), 12.0);
        window->frame();
        QCOMPARE(window->scene().overlays().spectrum().hs,
                 window->controller().info().hsComponents);
        slider->setValue(10); // 0.5 s, in the ramp from 8 to 12 m/s that ends at 0.8 s
        core::SeaSession reference(smallScenario());
        reference.advanceTo(0.5);
        QCOMPARE(window->controller().windSpeed(), reference.model().windSpeed());
        QVERIFY(window->controller().windSpeed() < 12.0);
        QCOMPARE(window->scene().overlays().spectrum().hs,
                 window->controller().info().hsComponents);
        QCOMPARE(slider->value(), 10);
    }

    void gaugesRecordTheSurfaceAtTheirPositionAtEachSampleTime() {
        // Frames of irregular length through a ramp; each sample is the Eulerian gauge of a
        // session stepped straight to the sample's time (to the solver's tolerance), every 0.1 s.
        app::SimulationController controller(smallScenario());
        controller.addGauge(3.7, -2.2);
        for (int i = 0; i < 90; ++i) {
            controller.advance(0.013 + 0.011 * (i % 3));
        }
        const app::GaugeRecord& record = controller.gauges().gauges().front();
        QVERIFY(record.t.size() >= 15);
        QCOMPARE(record.t.front(), 0.0);
        core::SeaSession straight(smallScenario());
        for (std::size_t i = 0; i < record.t.size(); ++i) {
            QVERIFY(std::abs(record.t[i] - 0.1 * static_cast<double>(i)) < 1e-12);
            straight.advanceTo(record.t[i]);
            const core::GaugeReading reading =
                core::solveGauge(straight.waves(), 3.7, -2.2, record.t[i], 3.7, -2.2);
            QVERIFY(reading.status == core::GaugeStatus::Converged);
            QVERIFY2(std::abs(record.eta[i] - reading.sample.dy) < 1e-8,
                     qPrintable(QString::number(record.t[i])));
            QVERIFY(std::abs(record.dx[i] - reading.sample.dx) < 1e-8);
        }
        QVERIFY(record.t.back() <= controller.time());

        // A seek back drops the later samples; stepping on records them again, the same.
        const std::vector<double> eta = record.eta;
        const double last = record.t.back();
        controller.seek(0.75);
        QCOMPARE(controller.gauges().gauges().front().t.back(), 0.7);
        controller.seek(last + 0.01);
        QCOMPARE(controller.gauges().gauges().front().eta.size(), eta.size());
        for (std::size_t i = 0; i < eta.size(); ++i) {
            QVERIFY(std::abs(controller.gauges().gauges().front().eta[i] - eta[i]) < 1e-8);
        }
    }

    void gaugeCsvHasTheProbesColumnsAndReadsBack() {
        // Gauge 2 is placed 1 s after gauge 1: its cells before its first sample are empty.
        app::SimulationController controller(smallScenario());
        controller.addGauge(0.0, 0.0);
        controller.seek(1.0);
        controller.addGauge(5.0, 5.0);
        controller.seek(8.0);
        const std::string csv = controller.gauges().csv();
        QVERIFY(csv.rfind("# SeaState wave gauges", 0) == 0);
        QVERIFY(csv.find("\nt,eta_1,dx_1,dz_1,folded_1,eta_2,dx_2,dz_2,folded_2\n") !=
                std::string::npos);
        QVERIFY(csv.find("\n0.5,") != std::string::npos);
        QVERIFY(csv.find(",,,,\n") != std::string::npos); // gauge 2 before it was placed
        std::size_t rows = 0;
        for (const char c : csv) {
            rows += c == '\n' ? 1U : 0U;
        }
        QCOMPARE(rows, std::size_t{2 + 81}); // comment, header, t = 0 ... 8 s
        const app::GaugeRecords::Analysis analysis = controller.gauges().analyse(0);
        QVERIFY(analysis.ok);
        QCOMPARE(analysis.statistics.samples, 81);
        QVERIFY(analysis.statistics.hs > 0.0);
    }

    void gaugesAndTheirRecordsAreCapped() {
        // At most kMaxGauges gauges; a record keeps its last kMaxSeconds (one sample a tenth of a
        // second), the older samples dropped.
        app::SimulationController controller(smallScenario());
        controller.addGauge(0.0, 0.0);
        for (std::size_t i = 1; i < app::GaugeRecords::kMaxGauges; ++i) {
            controller.removeGauge(i); // out of range: ignored
            controller.addGauge(static_cast<double>(i), 0.0);
        }
        QVERIFY_EXCEPTION_THROWN(controller.addGauge(99.0, 0.0), std::invalid_argument);
        while (controller.gauges().gauges().size() > 1) {
            controller.removeGauge(controller.gauges().gauges().size() - 1);
        }
        QVERIFY_EXCEPTION_THROWN(controller.addGauge(std::nan(""), 0.0), std::invalid_argument);
        controller.seek(app::GaugeRecords::kMaxSeconds + 50.0);
        const app::GaugeRecord& record = controller.gauges().gauges().front();
        const auto kept = static_cast<std::size_t>(app::GaugeRecords::kMaxSeconds /
                                                   app::GaugeRecords::kInterval) +
                          1;
        QCOMPARE(record.t.size(), kept);
        QVERIFY(std::abs(record.t.back() - (app::GaugeRecords::kMaxSeconds + 50.0)) < 1e-6);
        QVERIFY(std::abs(record.t.front() - 50.0) < 1e-6);
    }

    void aClickOnTheSeaPlacesAGaugeThere() {
        const auto window = test::shownWindow(smallScenario());
        QVERIFY(window);
        app::GaugeDock* dock = window->gauges();
        QVERIFY(!dock->isVisible());
        // The camera looks at the viewpoint: the view's centre shows the sea near it.
        dock->placeByClick()->setChecked(true);
        QWidget* view = window->parts().view;
        vtkCamera* camera = window->scene().renderer()->GetActiveCamera();
        double before[3];
        camera->GetPosition(before);
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, view->rect().center());
        QCOMPARE(window->controller().gauges().gauges().size(), std::size_t{1});
        QVERIFY(!dock->placeByClick()->isChecked()); // one gauge per click
        QVERIFY(dock->isVisible());
        const app::GaugeRecord& gauge = window->controller().gauges().gauges().front();
        const core::ViewGrid& grid = window->controller().grid();
        QVERIFY(std::abs(gauge.x - window->controller().viewX()) < grid.levelSize(0));
        QVERIFY(std::abs(gauge.z - window->controller().viewZ()) < grid.levelSize(0));
        double after[3];
        camera->GetPosition(after);
        QCOMPARE(after[0], before[0]); // the click did not turn the camera
        for (int i = 0; i < 30; ++i) {
            window->frame();
            QTest::qWait(10);
        }
        dock->refresh();
        QVERIFY(dock->statistics()->text().contains(QStringLiteral("<b>1</b>")));
        QVERIFY(dock->charts().elevationChart()->GetNumberOfPlots() >= 1);

        QTemporaryDir dir;
        const QString path = dir.filePath("gauges.csv");
        QVERIFY(dock->saveRecords(path));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(file.readAll().contains("t,eta_1,dx_1,dz_1"));
        QVERIFY(!dock->saveRecords(dir.filePath("missing/folder/gauges.csv")));
    }

    void directionsDockShowsAWindTurn() {
        const auto window = test::shownWindow(steadyWind());
        QVERIFY(window);
        app::DirectionsDock* dock = window->directions();
        window->frame();
        // A tab behind the charts: neither fed nor rendered, even when the sea changes.
        QVERIFY(!dock->shown());
        const unsigned long long hidden = dock->chart().generation();
        window->controller().setWind(14.0, 1.0);
        window->controller().advance(0.5);
        window->refreshOverlays();
        window->frame();
        QCOMPARE(dock->chart().generation(), hidden);
        window->controller().setWind(10.0, 0.0);
        window->controller().advance(30.0); // settled again
        dock->raise();
        QTRY_VERIFY(dock->shown());
        window->frame();
        QVERIFY(!dock->chart().data().w.empty());

        const double before = window->controller().windDirection();
        const double after = before + 0.5 * kPi;
        window->controller().setWind(10.0, after);
        window->controller().advance(0.5);
        window->refreshOverlays();
        window->frame();
        const auto [dying, dyingCount] =
            meanPlottedDirection(dock->chart(), vis::ComponentState::Dying);
        const auto [growing, growingCount] =
            meanPlottedDirection(dock->chart(), vis::ComponentState::Growing);
        QVERIFY(dyingCount > 0);
        QVERIFY(growingCount > 0);
        // Dying on the old wind's side, growing on the new one's.
        QVERIFY2(angleBetween(dying, before) < angleBetween(dying, after),
                 qPrintable(QString::number(dying)));
        QVERIFY2(angleBetween(growing, after) < angleBetween(growing, before),
                 qPrintable(QString::number(growing)));
        QCOMPARE(dock->chart().windDirection(), window->controller().windDirection());

        // File > Save chart writes what it shows: a row per component, and its picture.
        const std::vector<app::SavableChart>& savable = window->parts().chartSaving->charts();
        const auto directions = std::find_if(savable.begin(), savable.end(), [](const auto& c) {
            return c.title == QStringLiteral("Directions");
        });
        QVERIFY(directions != savable.end());
        QCOMPARE(directions->table().rows.size(), dock->chart().data().w.size());
        const QImage picture = directions->picture();
        QVERIFY(!picture.isNull());
        QCOMPARE(picture.width(),
                 static_cast<int>(dock->view()->width() * dock->view()->devicePixelRatioF()));
    }

    void chartsBehindAnotherTabAreNotDrawn() {
        // A dock behind another's tab stays "visible" as a widget: the Charts dock must not draw
        // its charts (nor the Gauges dock refresh) while the other tab is in front.
        const auto window = test::shownWindow(smallScenario());
        QVERIFY(window);
        app::ChartsDock* charts = window->parts().charts;
        QVERIFY(charts->shown());
        QVERIFY(window->gauges()->addGauge(1.0, 2.0)); // raises the Gauges tab over the charts
        QTest::qWait(50);
        QVERIFY(charts->isVisible()); // what Qt says of the widget ...
        QVERIFY(!charts->shown());    // ... though its tab is behind
        const vis::ChartOverlays& overlays = window->scene().overlays();
        const int drawn = overlays.chartRenders();
        window->controller().setWind(window->controller().windSpeed() + 4.0,
                                     window->controller().windDirection());
        for (int i = 0; i < 5; ++i) {
            window->frame();
        }
        window->refreshOverlays();
        QVERIFY(!charts->renderIfChanged());
        QVERIFY(charts->chartImage(0).isNull());
        QCOMPARE(overlays.chartRenders(), drawn);
        charts->raise(); // the window's next frame draws the changed charts
        QTest::qWait(50);
        QVERIFY(charts->shown());
        window->frame();
        QVERIFY(overlays.chartRenders() > drawn);
    }

    void hoveringOverAComponentNamesIt() {
        const auto window = test::shownWindow(steadyWind());
        QVERIFY(window);
        window->controller().setWind(10.0, 0.5 * kPi); // components of every state
        window->controller().advance(0.5);
        window->refreshOverlays();
        window->frame();

        // The amplitude chart of the Charts dock.
        const vis::ChartOverlays& charts = window->scene().overlays();
        const vis::AmplitudeChartData& shown = charts.amplitudes();
        std::vector<std::array<double, 2>> pixels;
        for (std::size_t c = 0; c < shown.w.size(); ++c) {
            pixels.push_back(
                vis::chartPixel(charts.amplitudeChart(),
                                vis::amplitudeChartX(shown.w[c], shown.dw[c], shown.relative[c]),
                                shown.amplitude[c]));
        }
        QWidget* chartsView = window->findChild<QWidget*>(QStringLiteral("chartsView"));
        QVERIFY(chartsView != nullptr);
        QVERIFY(tooltipNamesTheComponent(chartsView, pixels, shown.id));
        // Far from every marker: no tooltip.
        moveMouseTo(chartsView, {2.0, 2.0});
        QTRY_VERIFY(!QToolTip::isVisible());

        // The directional chart.
        app::DirectionsDock* dock = window->directions();
        dock->raise();
        QTRY_VERIFY(dock->shown());
        window->frame();
        const vis::AmplitudeChartData& components = dock->chart().data();
        pixels.clear();
        for (std::size_t d = 0; d < components.w.size(); ++d) {
            const std::array<double, 2> p = vis::DirectionChart::position(components, d);
            pixels.push_back(vis::chartPixel(dock->chart().chart(), p[0], p[1]));
        }
        QVERIFY(tooltipNamesTheComponent(dock->view(), pixels, components.id));
    }
};

int main(int argc, char** argv) {
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication application(argc, argv);
    QApplication::setOrganizationName("SeaStateTests");
    QApplication::setApplicationName("seastate-analysis-tools-tests");
    const QTemporaryDir settings;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
    AnalysisToolsTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "AnalysisToolsTest.moc"
