// Wind schedules (steps and ramps) and the scenario loop that drives the wind model with them.
#include <seastate/core/Angles.h>
#include <seastate/core/ComponentSet.h>
#include <seastate/core/Diagnostics.h>
#include <seastate/core/WindSchedule.h>
#include <seastate/core/WindSimulation.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace seastate::core;

namespace {
std::vector<WindPoint> schedule() {
    return {{0.0, 8.0, 0.0, WindChange::Step},
            {10.0, 14.0, 0.0, WindChange::Step},
            {20.0, 14.0, 0.0, WindChange::Step},
            {30.0, 10.0, 90.0, WindChange::Ramp}};
}
} // namespace

TEST(WindSchedule, StepsAndRamps) {
    const WindSchedule s(schedule());
    EXPECT_EQ(s.at(-1.0).speed, 8.0);
    EXPECT_EQ(s.at(9.999).speed, 8.0);
    EXPECT_EQ(s.at(10.0).speed, 14.0);
    EXPECT_EQ(s.at(20.0).speed, 14.0);
    EXPECT_NEAR(s.at(25.0).speed, 12.0, 1e-12);
    EXPECT_NEAR(s.at(25.0).direction, degToRad(45.0), 1e-12);
    EXPECT_EQ(s.at(30.0).speed, 10.0);
    EXPECT_EQ(s.at(1e6).speed, 10.0);
    EXPECT_EQ(s.speedChangeAt(5.0), 0.0);
    EXPECT_EQ(s.speedChangeAt(15.0), 6.0);
    EXPECT_EQ(s.speedChangeAt(20.0), 0.0); // the step into point 2 changed nothing
    EXPECT_EQ(s.speedChangeAt(25.0), 4.0);
    EXPECT_EQ(s.breakpoints(), (std::vector<double>{10.0, 20.0, 30.0}));
}

TEST(WindSchedule, BisectionFindsTheSegmentALinearScanWould) {
    // Steps and ramps alternating; at, speedChangeAt must match a scan from the first point.
    std::vector<WindPoint> points;
    points.reserve(200);
    for (int i = 0; i < 200; ++i) {
        points.push_back({1.5 * i, 5.0 + (i % 7), 10.0 * (i % 5),
                          i % 3 == 1 ? WindChange::Ramp : WindChange::Step});
    }
    const WindSchedule s(points);
    const auto scan = [&](double t) { // the reference: the wind of the last point at or before t
        std::size_t last = 0;
        while (last + 1 < points.size() && points[last + 1].time <= t) {
            ++last;
        }
        return last;
    };
    for (double t = -1.0; t < 302.0; t += 0.25) {
        const std::size_t last = scan(t);
        const bool inRamp = last + 1 < points.size() &&
                            points[last + 1].change == WindChange::Ramp && t > points[last].time;
        const std::size_t i = inRamp ? last + 1 : last;
        const double change = i == 0 ? 0.0 : std::abs(points[i].speed - points[i - 1].speed);
        EXPECT_EQ(s.speedChangeAt(t), change) << "t = " << t;
        if (!inRamp) {
            EXPECT_EQ(s.at(t).speed, points[i].speed) << "t = " << t;
        }
    }
    EXPECT_EQ(s.at(std::nan("")).speed, points[0].speed);
}

TEST(WindSchedule, RampDirectionFollowsTheNumbersGiven) {
    const WindSchedule s(
        {{0.0, 10.0, 350.0, WindChange::Step}, {10.0, 10.0, 370.0, WindChange::Ramp}});
    EXPECT_NEAR(wrapAngle(s.at(5.0).direction), 0.0, 1e-12); // through 0, not through 180
}

TEST(WindSchedule, RejectsBadSchedules) {
    EXPECT_THROW(WindSchedule({}), std::invalid_argument);
    EXPECT_THROW(WindSchedule({{0.0, 10.0, 0.0, WindChange::Ramp}}), ScenarioValueError);
    EXPECT_THROW(
        WindSchedule({{5.0, 10.0, 0.0, WindChange::Step}, {5.0, 11.0, 0.0, WindChange::Step}}),
        ScenarioValueError);
    std::vector<WindPoint> tooMany(kMaxWindPoints + 1);
    for (std::size_t i = 0; i < tooMany.size(); ++i) {
        tooMany[i].time = static_cast<double>(i);
    }
    EXPECT_THROW(WindSchedule{tooMany}, ScenarioValueError);
}

TEST(WindSimulation, ChangesHappenAtTheirTimeWhateverTheStep) {
    // The step at 10.05 s falls between 0.1 s steps; splitting there makes both runs identical to
    // rounding (amplitudes move linearly between changes).
    Scenario scenario;
    scenario.wind = {{0.0, 8.0, 0.0, WindChange::Step}, {10.05, 14.0, 20.0, WindChange::Step}};
    WindSimulation fine(scenario);
    WindSimulation coarse(scenario);
    fine.advanceTo(40.0, 0.01);
    coarse.advanceTo(40.0, 0.1);
    EXPECT_EQ(fine.time(), 40.0);
    ASSERT_EQ(fine.model().components().size(), coarse.model().components().size());
    for (std::size_t n = 0; n < fine.model().components().size(); ++n) {
        EXPECT_NEAR(fine.model().components()[n].wave.amplitude,
                    coarse.model().components()[n].wave.amplitude, 1e-9);
    }
}

TEST(WindSimulation, RampsDependOnTheStepOnlyThroughTheTargetLag) {
    // During a ramp the targets are sampled at step ends. A component following a moving target
    // lags by at most one step's target change, and the class change at 11.5 m/s creates the new
    // cells at most one coarse step apart (at most rate x 0.1 s of growth): the runs differ by at
    // most the sum of the two.
    Scenario scenario;
    scenario.sea.directions = 8; // keeps the 3000 retargets of the fine run quick
    scenario.wind = {{0.0, 9.0, 0.0, WindChange::Step}, {30.0, 13.0, 0.0, WindChange::Ramp}};
    WindSimulation fine(scenario);
    WindSimulation coarse(scenario);
    double largestTargetStep = 0.0;
    for (int s = 1; s <= 600; ++s) {
        std::map<std::uint64_t, double> before;
        for (const auto& c : coarse.model().components()) {
            before[c.id] = c.target;
        }
        coarse.advanceTo(0.1 * s, 0.1);
        fine.advanceTo(0.1 * s, 0.01);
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

TEST(WindSimulation, SlowTurnEndsInTheNewSteadyState) {
    // A direction ramp retargets every step and creates cells wherever the grid has moved to;
    // cells created next to kept ones represent only their uncovered directions, so the turn
    // counts no direction twice and ends within the 2 % of any finished transition.
    Scenario scenario;
    scenario.wind = {{0.0, 8.0, 0.0, WindChange::Step},
                     {10.0, 14.0, 0.0, WindChange::Step},
                     {70.0, 14.0, 45.0, WindChange::Ramp}};
    WindSimulation sim(scenario);
    sim.advanceTo(1000.0, 0.1);
    ASSERT_TRUE(sim.model().diagnostics().settled);
    const ComponentSet steady = buildComponents(scenario.seaParams(14.0, degToRad(45.0)));
    const double hsSteady = significantHeight(componentVariance(steady.components));
    EXPECT_NEAR(sim.model().diagnostics().hs, hsSteady, 0.02 * hsSteady);
    // Free intervals at the leading edge widen their neighbour instead of adding a sliver per
    // step (600 steps x 22 frequencies): the pool stays below the size of the steady grid.
    EXPECT_LE(sim.model().components().size(), steady.components.size());
}
