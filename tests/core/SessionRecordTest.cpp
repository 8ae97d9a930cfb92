// The record of a session: seeking back and forth gives the record of a straight run, bit for bit.
#include <seastate/core/session/SessionRecord.h>
#include <seastate/core/spectra/ComponentSet.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace seastate::core {
namespace {

Scenario changingSea() {
    Scenario scenario;
    scenario.grid.cells = 16;
    scenario.grid.levels = 1;
    scenario.wind = {{0.0, 8.0, 0.0, WindChange::Step}, {3.0, 12.0, 20.0, WindChange::Ramp}};
    scenario.edits.wind = {{6.05, 14.0, 0.5}, {6.4, 15.0, 0.6}}; // one run of edits
    scenario.edits.viewpoint = {{7.0, 30.0, -12.0}};
    return scenario;
}

void expectSameRecord(const SessionRecord& a, const SessionRecord& b) {
    ASSERT_EQ(a.history().size(), b.history().size());
    for (std::size_t i = 0; i < a.history().size(); ++i) {
        EXPECT_EQ(a.history()[i].t, b.history()[i].t) << i;
        EXPECT_EQ(a.history()[i].hs, b.history()[i].hs) << i;
        EXPECT_EQ(a.history()[i].hsTarget, b.history()[i].hsTarget) << i;
        EXPECT_EQ(a.history()[i].settledWind, b.history()[i].settledWind) << i;
    }
    ASSERT_EQ(a.gauges().gauges().size(), b.gauges().gauges().size());
    for (std::size_t g = 0; g < a.gauges().gauges().size(); ++g) {
        const GaugeRecord& x = a.gauges().gauges()[g];
        const GaugeRecord& y = b.gauges().gauges()[g];
        EXPECT_EQ(x.t, y.t);
        ASSERT_EQ(x.eta.size(), y.eta.size());
        for (std::size_t i = 0; i < x.eta.size(); ++i) {
            EXPECT_EQ(x.eta[i], y.eta[i]) << "gauge " << g << " sample " << i; // no NaN here
            EXPECT_EQ(x.dx[i], y.dx[i]);
            EXPECT_EQ(x.dz[i], y.dz[i]);
        }
        EXPECT_EQ(x.folded, y.folded);
    }
}

void expectSameCurves(const SpectrumCurves& a, const SpectrumCurves& b) {
    EXPECT_EQ(a.w, b.w);
    EXPECT_EQ(a.target, b.target);
    EXPECT_EQ(a.previous, b.previous);
    ASSERT_EQ(a.live.size(), b.live.size());
    for (std::size_t i = 0; i < a.live.size(); ++i) {
        EXPECT_EQ(a.live[i].w, b.live[i].w);
        EXPECT_EQ(a.live[i].density, b.live[i].density);
        EXPECT_EQ(a.live[i].dw, b.live[i].dw);
    }
    EXPECT_EQ(a.hs, b.hs);
    EXPECT_EQ(a.tp, b.tp);
}

TEST(SessionRecord, SeekingBackAndForthGivesTheRecordOfAStraightRun) {
    SeaSession straight(changingSea());
    SessionRecord straightRecord(straight);
    straightRecord.addGauge(straight, 3.0, -2.0);
    straightRecord.addGauge(straight, -10.0, 5.0);

    SeaSession seeking(changingSea());
    SessionRecord seekingRecord(seeking);
    seekingRecord.addGauge(seeking, 3.0, -2.0);
    seekingRecord.addGauge(seeking, -10.0, 5.0);
    // Irregular frames out to 9 s, back to 2.3 s (before the ramp and the edits), out to 8.2 s,
    // back to 6.2 s (inside the run of edits), then on to 9 s.
    for (double t = 0.0; t < 9.0; t += 0.037) {
        seekingRecord.advance(seeking, t);
    }
    seekingRecord.seek(seeking, 2.3);
    EXPECT_EQ(seeking.time(), 2.3);
    EXPECT_EQ(seekingRecord.history().back().t, 2.25);
    seekingRecord.seek(seeking, 8.2);
    seekingRecord.seek(seeking, 6.2);
    for (double t = 6.2; t < 9.0; t += 0.051) {
        seekingRecord.advance(seeking, t);
    }
    seekingRecord.seek(seeking, 9.0);
    straightRecord.advance(straight, 9.0);

    ASSERT_EQ(straightRecord.history().size(), 37U); // 0, 0.25, ..., 9
    ASSERT_EQ(straightRecord.gauges().gauges()[0].t.size(), 91U);
    expectSameRecord(seekingRecord, straightRecord);
    expectSameCurves(seekingRecord.spectrum(seeking), straightRecord.spectrum(straight));
    // The viewpoint moved by hand is an edit the replays kept.
    EXPECT_EQ(seeking.viewX(), 30.0);
    EXPECT_EQ(seeking.viewZ(), -12.0);
}

TEST(SessionRecord, AChangeShowsTheWindItComesFrom) {
    Scenario scenario;
    scenario.wind = {{0.0, 8.0, 0.0, WindChange::Step}, {2.0, 12.0, 0.0, WindChange::Step}};
    SeaSession session(scenario);
    SessionRecord record(session);
    record.advance(session, 1.0);
    EXPECT_TRUE(record.spectrum(session).previous.empty()); // settled in 8 m/s
    EXPECT_EQ(record.history().back().settledWind, 8.0);
    record.advance(session, 3.0);
    const SpectrumCurves curves = record.spectrum(session);
    ASSERT_EQ(curves.previous.size(), curves.w.size());
    SeaParams before = scenario.seaParams(8.0, 0.0);
    const auto eight = makeSpectrum(before.spectrumParams());
    for (std::size_t i = 0; i < curves.w.size(); i += 37) {
        EXPECT_EQ(curves.previous[i], eight->density(curves.w[i]));
    }
    EXPECT_LT(curves.hs, curves.hsTarget); // growing toward 12 m/s
}

TEST(SessionRecord, AGaugeRecordsFromTheTimeItIsAdded) {
    SeaSession session(Scenario{});
    SessionRecord record(session);
    record.advance(session, 0.35);
    record.addGauge(session, 0.0, 0.0); // 0.35 is off the grid: the first sample is at 0.4
    EXPECT_TRUE(record.gauges().gauges()[0].t.empty());
    record.advance(session, 1.0);
    const GaugeRecord& gauge = record.gauges().gauges()[0];
    ASSERT_EQ(gauge.t.size(), 7U);
    EXPECT_NEAR(gauge.t.front(), 0.4, 1e-12);
    EXPECT_THROW(record.seek(session, -1.0), std::invalid_argument);
    EXPECT_THROW(record.advance(session, 0.5), std::invalid_argument);
}

} // namespace
} // namespace seastate::core

namespace seastate::core {
namespace {

// A calm building to a gale: the spectrum's w axis spans what the sea holds (the gale's band and
// the calm's components that have not died yet), so a gale's peak is not squeezed into the left
// fifth of the chart by the whole of the calm's band once its components are gone.
TEST(SessionRecord, TheSpectrumsAxisSpansWhatTheLiveSeaHolds) {
    Scenario scenario;
    scenario.wind = {{0.0, 3.0, 0.0, WindChange::Step}, {1.0, 20.0, 0.0, WindChange::Step}};
    SeaSession session(scenario);
    SessionRecord record(session);
    const double calmTop = simulatedBand(scenario.seaParams(3.0, 0.0)).wMax;
    const double galeTop = simulatedBand(scenario.seaParams(20.0, 0.0)).wMax;
    ASSERT_GT(calmTop, 2.0 * galeTop);
    const auto highestCell = [](const SpectrumCurves& c) {
        double top = 0.0;
        for (const EffectiveSpectrumPoint& p : c.live) {
            top = std::max(top, p.w + 0.5 * p.dw);
        }
        return top;
    };
    record.advance(session, 1.5); // the calm's components still live: the axis holds them
    SpectrumCurves curves = record.spectrum(session);
    EXPECT_GE(curves.w.back(), highestCell(curves));
    EXPECT_GT(curves.w.back(), calmTop);
    for (double t = 2.0; t <= 600.0 && highestCell(record.spectrum(session)) > galeTop; t += 2.0) {
        record.advance(session, t);
    }
    curves = record.spectrum(session);
    ASSERT_LE(highestCell(curves), galeTop) << "the calm's components never died";
    EXPECT_NEAR(curves.w.back(), 1.15 * galeTop, 1e-12);
    EXPECT_LT(curves.w.back(), calmTop);
}

} // namespace
} // namespace seastate::core
