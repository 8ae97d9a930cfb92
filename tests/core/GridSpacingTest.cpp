// The automatic grid spacing follows the sea: the formula (resolution and coverage), its
// hysteresis, the live peak, and a session whose grid grows with a gale and is the same on replay.
#include <seastate/core/common/Angles.h>
#include <seastate/core/grid/GridSpacing.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/session/SeaSession.h>
#include <seastate/core/spectra/EffectiveSpectrum.h>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace seastate::core;

namespace {

constexpr double kG = 9.8;

/// data/scenarios/calm-to-gale.json: 3 m/s until 10 s, a ramp to 20 m/s at 70 s.
Scenario calmToGale() {
    Scenario s;
    s.sea.seed = 1;
    s.sea.directions = 16;
    s.wind = {{0.0, 3.0, 0.0, WindChange::Step},
              {10.0, 3.0, 0.0, WindChange::Step},
              {70.0, 20.0, 0.0, WindChange::Ramp}};
    return s;
}

/// data/scenarios/gale-drops.json: 20 m/s dropping to 8 m/s at 20 s.
Scenario galeDrops() {
    Scenario s;
    s.sea.seed = 2;
    s.sea.directions = 16;
    s.wind = {{0.0, 20.0, 0.0, WindChange::Step}, {20.0, 8.0, 0.0, WindChange::Step}};
    return s;
}

SessionParams oneThread() {
    SessionParams params;
    params.evaluator.threads = 1;
    return params;
}

/// Deep-water peak wavelength (m) of a PM sea of wind speed u (m/s): w_p = (4 beta / 5)^(1/4) g /
/// u.
double pmPeakWavelength(double u) {
    const double wp = std::pow(4.0 * 0.74 / 5.0, 0.25) * kG / u;
    return 2.0 * kPi * kG / (wp * wp);
}

/// The wind speed of calm-to-gale at t (s).
double calmToGaleSpeed(double t) {
    return t <= 10.0 ? 3.0 : t >= 70.0 ? 20.0 : 3.0 + 17.0 * (t - 10.0) / 60.0;
}

/// Young's peak of the live components, from their effective spectrum (written out here).
double livePeakWavelength(const SeaSession& session) {
    double num = 0.0;
    double den = 0.0;
    double top = 0.0;
    const auto points = effectiveSpectrum(session.waves());
    for (const auto& p : points) {
        top = std::max(top, p.density);
    }
    for (const auto& p : points) {
        const double s = std::pow(p.density / top, 4.0);
        num += p.w * s;
        den += s;
    }
    const double wp = num / den;
    return 2.0 * kPi * kG / (wp * wp);
}

double side(const SeaSession& session) {
    return session.grid().maxX() - session.grid().minX();
}

} // namespace

TEST(GridSpacing, ResolvesTheShortestWaveAndCoversFourPeakWavelengths) {
    // 10 m/s (band to 2.5 rad/s): the eighth of the 9.85 m shortest wave, as before; 4 of the
    // 83 m peak wavelength need only 0.65 m on 128 x 3 (512 finest cells across).
    EXPECT_DOUBLE_EQ(seaSpacing(2.5, 83.4, kG, 128, 3), automaticSpacing(2.5, kG));
    EXPECT_NEAR(seaSpacing(2.5, 83.4, kG, 128, 3), 2.0 * kPi * kG / (2.5 * 2.5) / 8.0, 1e-12);
    // A 1 km swell on the same band: 4 km over 512 cells.
    EXPECT_DOUBLE_EQ(seaSpacing(2.5, 1000.0, kG, 128, 3), 4000.0 / 512.0);
    EXPECT_DOUBLE_EQ(seaSpacing(2.5, 1000.0, kG, 32, 2), kAutoSpacingMax); // clamped
    EXPECT_DOUBLE_EQ(seaSpacing(2.5, 0.0, kG, 128, 3), automaticSpacing(2.5, kG));
    EXPECT_THROW(seaSpacing(0.0, 10.0, kG, 128, 3), std::invalid_argument);
    EXPECT_THROW(seaSpacing(2.5, -1.0, kG, 128, 3), std::invalid_argument);
    EXPECT_THROW(seaSpacing(2.5, 10.0, kG, 0, 3), std::invalid_argument);
}

TEST(GridSpacing, IsReChosenOnlyBeyondAFactorOfTwo) {
    EXPECT_FALSE(spacingNeedsRechoice(1.0, 1.0));
    EXPECT_FALSE(spacingNeedsRechoice(1.0, 2.0));
    EXPECT_FALSE(spacingNeedsRechoice(1.0, 0.5));
    EXPECT_TRUE(spacingNeedsRechoice(1.0, 2.0001));
    EXPECT_TRUE(spacingNeedsRechoice(1.0, 0.4999));
    EXPECT_FALSE(spacingNeedsRechoice(1.0, 0.0)); // a calm sea keeps the grid
}

TEST(GridSpacing, TheLivePeakIsYoungsWeightedMean) {
    // Two frequencies, densities 1 and 2 (a^2 / (2 dw)): w_p = (1 * 1 + 2 * 16) / 17.
    std::vector<WaveComponent> waves(2);
    waves[0].w = 1.0;
    waves[0].dw = 0.1;
    waves[0].amplitude = std::sqrt(2.0 * 1.0 * 0.1);
    waves[1].w = 2.0;
    waves[1].dw = 0.1;
    waves[1].amplitude = std::sqrt(2.0 * 2.0 * 0.1);
    EXPECT_NEAR(livePeakFrequency(waves), 33.0 / 17.0, 1e-12);
    // A flat top (a growing sea's equal amplitudes) gives its centre, not its first bin.
    waves[1].amplitude = waves[0].amplitude;
    EXPECT_NEAR(livePeakFrequency(waves), 1.5, 1e-12);
    EXPECT_EQ(livePeakFrequency({}), 0.0);
}

TEST(GridSpacing, CalmToGaleCoversTwoPeakWavelengthsAtEveryFrame) {
    SeaSession session(calmToGale(), oneThread());
    const double start = session.grid().spacing();
    for (int frame = 0; frame <= 1800; frame += 5) { // every half second of the 180 s
        const double t = frame / 10.0;
        session.advanceTo(t);
        const double wind = pmPeakWavelength(calmToGaleSpeed(t));
        ASSERT_GE(side(session), 2.0 * wind) << "t = " << t;
        ASSERT_GE(side(session), 2.0 * livePeakWavelength(session)) << "t = " << t;
        EXPECT_DOUBLE_EQ(session.gridSpacing(), session.grid().spacing());
    }
    // At 80 s the 333 m gale waves are on a grid of several of them, not the calm's 109 m.
    EXPECT_GT(session.grid().spacing(), 4.0 * start);
    // No flicker: a new spacing only each time the sea has doubled (3 -> 20 m/s is 44 times the
    // peak wavelength: at most 6 doublings).
    EXPECT_GE(session.gridSpacingChanges(), 2);
    EXPECT_LE(session.gridSpacingChanges(), 6);
}

TEST(GridSpacing, AGaleDroppingKeepsItsGridWhileItsWavesRemain) {
    SeaSession session(galeDrops(), oneThread());
    session.advanceTo(19.0);
    const int before = session.gridSpacingChanges();
    for (double t = 20.0; t <= 60.0; t += 0.5) {
        session.advanceTo(t);
        // The 8 m/s wind's sea is 53 m long, but the gale's 333 m waves decay for minutes: the
        // grid still covers two of them (the new wind's finer band may halve the spacing once).
        ASSERT_GE(side(session), 2.0 * livePeakWavelength(session)) << "t = " << t;
        ASSERT_GE(side(session), 2.0 * 0.9 * pmPeakWavelength(20.0)) << "t = " << t;
    }
    EXPECT_LE(session.gridSpacingChanges() - before, 1);
}

TEST(GridSpacing, AReplayHasTheSameSpacingAtEveryTime) {
    SeaSession live(calmToGale(), oneThread());
    // Irregular frame times, and wind edits both between step ends and exactly at one.
    std::vector<std::pair<double, double>> seen; // (time, spacing)
    bool edited = false;
    for (double t = 0.0; t < 100.0; t += 0.37) {
        live.advanceTo(t);
        if (t > 40.0 && !edited) {
            live.setWind(25.0, 0.0); // between step ends
            edited = true;
        }
        seen.emplace_back(t, live.grid().spacing());
    }
    live.advanceTo(100.0);
    live.setWind(2.0, 0.0); // at a step end (100 is a multiple of the 0.05 s step)
    for (double t = 100.0; t < 200.0; t += 0.37) {
        live.advanceTo(t);
        seen.emplace_back(t, live.grid().spacing());
    }
    const int changes = live.gridSpacingChanges();
    EXPECT_GE(changes, 3); // the gale, the 25 m/s edit's and the calm's spacings
    SeaSession replay = live.replay();
    for (const auto& [t, spacing] : seen) {
        replay.advanceTo(t);
        ASSERT_EQ(replay.grid().spacing(), spacing) << "t = " << t;
    }
    EXPECT_EQ(replay.gridSpacingChanges(), changes);
    EXPECT_EQ(replay.gridSpacingTime(), live.gridSpacingTime());
}

TEST(GridSpacing, AFixedGridAndAnExplicitSpacingKeepTheirSpacing) {
    SessionParams fixed = oneThread();
    fixed.gridFollowsSea = false;
    SeaSession held(calmToGale(), fixed);
    const double start = held.grid().spacing();
    // The finest band of the schedule (the 3 m/s one) sets it, as before the grid followed.
    EXPECT_DOUBLE_EQ(start, automaticSpacing(highestSimulatedFrequency(calmToGale()), kG));
    held.advanceTo(120.0);
    EXPECT_DOUBLE_EQ(held.grid().spacing(), start);
    EXPECT_EQ(held.gridSpacingChanges(), 0);

    Scenario explicitSpacing = calmToGale();
    explicitSpacing.grid.spacing = 0.5;
    SeaSession given(explicitSpacing, oneThread());
    given.advanceTo(120.0);
    EXPECT_DOUBLE_EQ(given.grid().spacing(), 0.5);
}
