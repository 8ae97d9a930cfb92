// Wind schedules: steps and ramps between schedule points.
#include <seastate/core/common/Angles.h>
#include <seastate/core/wind/WindSchedule.h>

#include <gtest/gtest.h>

#include <cmath>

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
