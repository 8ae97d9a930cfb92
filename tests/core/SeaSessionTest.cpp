// The session every view steps: schedule and edits through the wind model, the grid around the
// viewpoint, replay, and runs of wind edits as one change.
#include <seastate/core/common/Angles.h>
#include <seastate/core/session/SeaSession.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace seastate::core;

namespace {

SessionParams stepOf(double maxStep) {
    SessionParams params;
    params.maxStep = maxStep;
    params.evaluator.threads = 1;
    return params;
}

Scenario steady(double speed, double directionDeg = 0.0) {
    Scenario scenario;
    scenario.wind = {{0.0, speed, directionDeg, WindChange::Step}};
    return scenario;
}

/// Expects the same components (ids) with amplitudes within `tolerance` (m).
void expectSamePool(const WindModel& a, const WindModel& b, double tolerance) {
    ASSERT_EQ(a.components().size(), b.components().size());
    for (std::size_t n = 0; n < a.components().size(); ++n) {
        EXPECT_EQ(a.components()[n].id, b.components()[n].id);
        EXPECT_NEAR(a.components()[n].wave.amplitude, b.components()[n].wave.amplitude, tolerance);
        EXPECT_NEAR(a.components()[n].target, b.components()[n].target, tolerance);
    }
}

/// The surface heights and horizontal displacements of a session's grid at its time.
std::vector<float> surface(SeaSession& session) {
    const std::size_t n = session.grid().vertexCount();
    std::vector<float> values(3 * n);
    SurfaceOutput out;
    out.dx = values.data();
    out.dy = values.data() + n;
    out.dz = values.data() + 2 * n;
    session.evaluate(kDisplacement, out);
    return values;
}

} // namespace

TEST(SeaSession, ChangesHappenAtTheirTimeWhateverTheStep) {
    // The step at 10.05 s falls between 0.1 s steps; splitting there makes both runs identical to
    // rounding (amplitudes move linearly between changes).
    Scenario scenario;
    scenario.wind = {{0.0, 8.0, 0.0, WindChange::Step}, {10.05, 14.0, 20.0, WindChange::Step}};
    SeaSession fine(scenario, stepOf(0.01));
    SeaSession coarse(scenario, stepOf(0.1));
    fine.advanceTo(40.0);
    coarse.advanceTo(40.0);
    EXPECT_EQ(fine.time(), 40.0);
    expectSamePool(fine.model(), coarse.model(), 1e-9);
}

TEST(SeaSession, StateDoesNotDependOnTheTimesItIsAdvancedTo) {
    // Steps end on the fixed grid (multiples of maxStep, breakpoints), and a time between grid
    // points is shown by a copy: irregular frames give the very same state as one jump.
    Scenario scenario;
    scenario.wind = {{0.0, 8.0, 0.0, WindChange::Step},
                     {10.05, 14.0, 20.0, WindChange::Step},
                     {25.0, 11.0, 40.0, WindChange::Ramp}};
    SeaSession frames(scenario, stepOf(0.05));
    SeaSession jump(scenario, stepOf(0.05));
    for (double t = 0.0; t < 30.0; t += 0.0137 + 0.05 * std::abs(std::sin(t))) {
        frames.advanceTo(t);
    }
    frames.advanceTo(30.0123);
    jump.advanceTo(30.0123);
    expectSamePool(frames.model(), jump.model(), 0.0);
}

TEST(SeaSession, RampsDependOnTheStepOnlyThroughTheTargetLag) {
    // During a ramp the targets are sampled at step ends. A component following a moving target
    // lags by at most one step's target change, and the class change at 11.5 m/s creates the new
    // cells at most one coarse step apart (at most rate x 0.1 s of growth): the runs differ by at
    // most the sum of the two.
    Scenario scenario;
    scenario.sea.directions = 8; // keeps the 3000 retargets of the fine run quick
    scenario.wind = {{0.0, 9.0, 0.0, WindChange::Step}, {30.0, 13.0, 0.0, WindChange::Ramp}};
    SeaSession fine(scenario, stepOf(0.01));
    SeaSession coarse(scenario, stepOf(0.1));
    double largestTargetStep = 0.0;
    for (int s = 1; s <= 600; ++s) {
        std::map<std::uint64_t, double> before;
        for (const auto& c : coarse.model().components()) {
            before[c.id] = c.target;
        }
        coarse.advanceTo(0.1 * s);
        fine.advanceTo(0.1 * s);
        for (const auto& c : coarse.model().components()) {
            if (before.count(c.id) != 0) {
                largestTargetStep = std::max(largestTargetStep, std::abs(c.target - before[c.id]));
            }
        }
    }
    const double rate = 4.0 * scenario.transition.rate; // |u2 - u1| da0 of the ramp
    EXPECT_EQ(coarse.model().windSpeed(), 13.0);
    ASSERT_EQ(fine.model().components().size(), coarse.model().components().size());
    for (std::size_t n = 0; n < fine.model().components().size(); ++n) {
        EXPECT_EQ(fine.model().components()[n].id, coarse.model().components()[n].id);
        EXPECT_NEAR(fine.model().components()[n].wave.amplitude,
                    coarse.model().components()[n].wave.amplitude,
                    largestTargetStep + rate * 0.1 + 1e-12);
    }
}

TEST(SeaSession, SlowTurnEndsInTheNewSteadyState) {
    // A direction ramp retargets every step and creates cells wherever the grid has moved to;
    // cells created next to kept ones represent only their uncovered directions, so the turn
    // counts no direction twice and ends within the 2 % of any finished transition.
    Scenario scenario;
    scenario.wind = {{0.0, 8.0, 0.0, WindChange::Step},
                     {10.0, 14.0, 0.0, WindChange::Step},
                     {70.0, 14.0, 45.0, WindChange::Ramp}};
    SeaSession sim(scenario, stepOf(0.1));
    sim.advanceTo(1000.0);
    ASSERT_TRUE(sim.diagnostics().settled);
    const ComponentSet steadySet = buildComponents(scenario.seaParams(14.0, degToRad(45.0)));
    const double hsSteady = significantHeight(componentVariance(steadySet.components));
    EXPECT_NEAR(sim.diagnostics().hs, hsSteady, 0.02 * hsSteady);
    // Free intervals at the leading edge widen their neighbour instead of adding a sliver per
    // step (600 steps x 22 frequencies): the pool stays below the size of the steady grid.
    EXPECT_LE(sim.model().components().size(), steadySet.components.size());
}

// Tolerance of the coalescing tests: the runs differ only in where steps end (edit times split a
// few steps), and each step rounds an amplitude below 0.3 m to 1 ulp (6e-17 m); 1600 steps to
// t = 80 s stay below 1e-13 m. Without coalescing the difference is millimetres (checked below).
constexpr double kCoalescedTolerance = 1e-12;

TEST(SeaSession, SixtySmallSpeedEditsAreOneChange) {
    // A slider drag from 8 to 14 m/s: sixty 0.1 m/s edits, 10 ms apart.
    const auto drag = [](double window) {
        SessionParams params = stepOf(0.05);
        params.editRunWindow = window;
        SeaSession s(steady(8.0), params);
        for (int i = 1; i <= 60; ++i) {
            s.advanceTo(10.0 + 0.01 * (i - 1));
            s.setWind(i == 60 ? 14.0 : 8.0 + 0.1 * i, 0.0);
        }
        return s;
    };
    SeaSession dragged = drag(kEditRunWindow);
    SeaSession typed(steady(8.0), stepOf(0.05));
    typed.advanceTo(10.0);
    typed.setWind(14.0, 0.0);
    for (double t = 12.0; t <= 80.0; t += 0.5) { // the window closed at 10.59 + 1 s
        dragged.advanceTo(t);
        typed.advanceTo(t);
        expectSamePool(dragged.model(), typed.model(), kCoalescedTolerance);
    }
    EXPECT_TRUE(typed.diagnostics().settled); // 45 s after the change (docs/wind-model.md)

    // Edits that each start a change of their own move at the 1 m/s floor: far behind.
    SeaSession separate = drag(0.0);
    separate.advanceTo(30.0);
    SeaSession once(steady(8.0), stepOf(0.05));
    once.advanceTo(10.0);
    once.setWind(14.0, 0.0);
    once.advanceTo(30.0);
    EXPECT_LT(separate.diagnostics().hs, once.diagnostics().hs - 0.5);
}

TEST(SeaSession, ATurnInManySmallStepsIsOneChange) {
    // Thirty 2 degree key presses, 20 ms apart, against one turn by 60 degrees.
    SeaSession keys(steady(12.0), stepOf(0.05));
    keys.advanceTo(10.0);
    for (int i = 1; i <= 30; ++i) {
        keys.advanceTo(10.0 + 0.02 * (i - 1));
        keys.setWind(12.0, degToRad(2.0 * i));
    }
    SeaSession once(steady(12.0), stepOf(0.05));
    once.advanceTo(10.0);
    once.setWind(12.0, degToRad(60.0));
    for (double t = 12.0; t <= 200.0; t += 2.0) {
        keys.advanceTo(t);
        once.advanceTo(t);
        expectSamePool(keys.model(), once.model(), kCoalescedTolerance);
    }
}

TEST(SeaSession, AReplayShowsTheSameSurfaceBitForBit) {
    Scenario scenario;
    scenario.grid.cells = 16;
    scenario.grid.levels = 2;
    scenario.wind = {{0.0, 8.0, 0.0, WindChange::Step}, {5.0, 10.0, 30.0, WindChange::Ramp}};
    scenario.viewpoint.path = {{20.0, 40.0, -10.0}};
    SeaSession live(scenario, stepOf(0.05));
    std::vector<double> times;
    std::vector<std::vector<float>> shown;
    std::vector<WindModelDiagnostics> states;
    const auto record = [&] {
        times.push_back(live.time());
        shown.push_back(surface(live));
        states.push_back(live.diagnostics());
    };
    const auto edit = [&](double speed, double directionDeg) {
        live.setWind(speed, degToRad(directionDeg));
        record(); // the state after the edit, at the same time
    };
    for (double t = 0.0; t < 30.0; t += 0.0173 + 0.04 * std::abs(std::cos(3.0 * t))) {
        live.advanceTo(t);
        record();
        if (t > 7.0 && t < 7.4) {
            edit(10.0 + 10.0 * (t - 7.0), 30.0); // a drag during the ramp
        }
        if (t > 15.0 && t < 15.05) {
            edit(6.0, -20.0); // a later change of its own
        }
    }
    ASSERT_GT(live.edits().size(), 5U);
    SeaSession replayed = live.replay();
    EXPECT_EQ(replayed.edits().size(), live.edits().size());
    // Every third frame, and every frame at an edit (where the replay shows the state after it).
    for (std::size_t n = 0; n < times.size(); ++n) {
        const bool beforeEdit = n + 1 < times.size() && times[n + 1] == times[n];
        const bool afterEdit = n > 0 && times[n - 1] == times[n];
        if (beforeEdit || (n % 3 != 0 && !afterEdit)) {
            continue;
        }
        replayed.advanceTo(times[n]);
        EXPECT_EQ(replayed.diagnostics().hs, states[n].hs) << "t = " << times[n];
        EXPECT_EQ(surface(replayed), shown[n]) << "t = " << times[n];
    }
    EXPECT_EQ(replayed.viewX(), live.viewX());
}

TEST(SeaSession, WindEditsStopTheScheduleButNotTheViewpointPath) {
    Scenario scenario;
    scenario.wind = {{0.0, 8.0, 0.0, WindChange::Step}, {20.0, 14.0, 0.0, WindChange::Step}};
    scenario.viewpoint.path = {{40.0, 400.0, 0.0}};
    SeaSession session(scenario, stepOf(0.05));
    EXPECT_TRUE(session.followingSchedule());
    session.advanceTo(10.0);
    session.setWind(10.0, 0.5);
    EXPECT_FALSE(session.followingSchedule());
    session.advanceTo(30.0);
    EXPECT_EQ(session.model().windSpeed(), 10.0);
    EXPECT_EQ(session.viewX(), scenario.viewpoint.at(30.0).x);
    session.setViewpoint(-5.0, 3.0);
    session.advanceTo(35.0);
    EXPECT_EQ(session.viewX(), -5.0);
    EXPECT_EQ(session.viewZ(), 3.0);
}

TEST(SeaSession, TheGridIsRebuiltOnlyWhenItIsNoLongerCurrent) {
    SeaSession session(steady(10.0), stepOf(0.05));
    const unsigned long long built = session.gridGeneration();
    const double d = session.grid().spacing();
    session.advanceTo(5.0);
    session.setViewpoint(0.1 * d, -0.1 * d); // inside the same snapped position
    EXPECT_EQ(session.gridGeneration(), built);
    EXPECT_TRUE(session.grid().isCurrentFor(0.1 * d, -0.1 * d));
    session.setViewpoint(1000.0 * d, 0.0);
    EXPECT_EQ(session.gridGeneration(), built + 1);
    EXPECT_TRUE(session.grid().isCurrentFor(1000.0 * d, 0.0));
    session.setWind(9.0, 0.0); // a band no wider than before keeps the spacing
    session.advanceTo(6.0);
    EXPECT_EQ(session.gridGeneration(), built + 1);
}

TEST(SeaSession, DiagnosticsAreThoseOfTheLiveModel) {
    SeaSession session(steady(8.0), stepOf(0.05));
    const SeaDiagnostics start = diagnose(buildComponents(steady(8.0).seaParams(8.0, 0.0)));
    const SeaDiagnostics d = session.seaDiagnostics();
    EXPECT_EQ(d.hsFull, start.hsFull);
    EXPECT_EQ(d.hsBand, start.hsBand);
    EXPECT_EQ(d.tp, start.tp);
    EXPECT_NEAR(d.hsComponents, start.hsComponents, 1e-14);
    session.setWind(14.0, 0.0);
    session.advanceTo(20.0);
    const SeaDiagnostics target = diagnose(buildComponents(steady(14.0).seaParams(14.0, 0.0)));
    EXPECT_EQ(session.seaDiagnostics().hsFull, target.hsFull); // the spectrum follows the wind
    EXPECT_EQ(session.seaDiagnostics().tp, target.tp);
    // The same sum in another order: equal to a few ulps.
    EXPECT_NEAR(session.seaDiagnostics().hsComponents, session.diagnostics().hs, 1e-14);
    EXPECT_LT(session.diagnostics().hs, target.hsComponents - 0.5);
}

Scenario withEdits(Scenario scenario, std::vector<WindEdit> winds) {
    scenario.edits.wind = std::move(winds);
    return scenario;
}

TEST(SeaSession, RejectsBadEditsAndSteps) {
    EXPECT_THROW(SeaSession(steady(8.0), stepOf(0.0)), std::invalid_argument);
    EXPECT_THROW(SeaSession(withEdits(steady(8.0), {{2.0, 9.0, 0.0}, {1.0, 9.0, 0.0}})),
                 std::invalid_argument);
    EXPECT_THROW(SeaSession(withEdits(steady(8.0), {{1.0, 120.0, 0.0}})), std::invalid_argument);
    SeaSession session(withEdits(steady(8.0), {{5.0, 9.0, 0.0}}));
    EXPECT_THROW(session.advanceTo(-1.0), std::invalid_argument);
    session.advanceTo(6.0);
    EXPECT_EQ(session.model().windSpeed(), 9.0);
}

// An edit made before a later one (after going back in time) rewrites the session from then on:
// the later edit is dropped, and the session is the one a replay of the kept edits gives.
TEST(SeaSession, AnEditBeforeALaterOneDropsIt) {
    SeaSession session(withEdits(steady(8.0), {{5.0, 9.0, 0.0}}), stepOf(0.1));
    session.advanceTo(2.0);
    EXPECT_TRUE(session.hasEditsAfterNow());
    session.setWind(12.0, 0.0);
    EXPECT_FALSE(session.hasEditsAfterNow());
    ASSERT_EQ(session.edits().size(), 1U);
    EXPECT_EQ(session.edits().front().time, 2.0);
    session.advanceTo(7.0);
    EXPECT_EQ(session.model().windSpeed(), 12.0);
    SeaSession replayed = session.replay();
    replayed.advanceTo(7.0);
    expectSamePool(replayed.model(), session.model(), 0.0);
}

// A view's horizon levels widen the session's grid beyond the scenario's levels, and no further
// than 16 levels in all; a bad count is rejected by name.
TEST(SeaSession, HorizonLevelsWidenTheGrid) {
    Scenario scenario = steady(10.0);
    SessionParams params = stepOf(0.1);
    params.horizonLevels = 4;
    const SeaSession session(scenario, params);
    EXPECT_EQ(session.grid().levelCount(), scenario.grid.levels + 4);
    EXPECT_DOUBLE_EQ(session.grid().detailSize(),
                     session.grid().levelSize(scenario.grid.levels - 1));
    scenario.grid.levels = 14;
    scenario.grid.cells = 8;
    EXPECT_EQ(SeaSession(scenario, params).grid().levelCount(), 16);
    params.horizonLevels = kMaxHorizonLevels + 1;
    EXPECT_THROW(SeaSession(scenario, params), std::invalid_argument);
}
