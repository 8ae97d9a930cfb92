// The timeline's arithmetic (TimelineScale, no display): the slider's reach and ticks for a
// session, the time a tick stands for, and where steps go, against the formulas
// end = clamp(max(end, t), 0, kMaxEnd), lastTick = ceil(end / kTick - snap), tick = round(t /
// kTick).
#include <seastate/app/gui/docks/TimelineScale.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using seastate::app::TimelineScale;

namespace {

constexpr double kTick = TimelineScale::kTick;

} // namespace

TEST(TimelineScale, aZeroLengthSessionIsOneTickAtZero) {
    const TimelineScale scale(0.0, 0.0);
    EXPECT_EQ(scale.end(), 0.0);
    EXPECT_EQ(scale.lastTick(), 0);
    EXPECT_EQ(scale.tick(), 0);
}

TEST(TimelineScale, anEndBetweenTicksRoundsTheReachUpAndTheTimeToTheNearestTick) {
    // 1.01 s is 20.2 ticks: the slider reaches tick 21 (1.05 s, past the end) and the end itself
    // shows at tick 20.
    const TimelineScale atEnd(1.01, 1.01);
    EXPECT_EQ(atEnd.end(), 1.01);
    EXPECT_EQ(atEnd.lastTick(), 21);
    EXPECT_EQ(atEnd.tick(), 20);
    // 0.124 s is 2.48 ticks, 0.126 s is 2.52.
    EXPECT_EQ(TimelineScale(0.124, 1.01).tick(), 2);
    EXPECT_EQ(TimelineScale(0.126, 1.01).tick(), 3);
    // The first tick past zero: a quarter tick stays at 0, three quarters go to 1, and a reach of
    // a quarter tick still gets a tick of its own.
    EXPECT_EQ(TimelineScale(0.25 * kTick, 1.0).tick(), 0);
    EXPECT_EQ(TimelineScale(0.75 * kTick, 1.0).tick(), 1);
    EXPECT_EQ(TimelineScale(0.0, 0.25 * kTick).lastTick(), 1);
}

TEST(TimelineScale, aSessionEndingOnATickEndsTheSliderThere) {
    // k * kTick divides back to a few ulps above k for some k (3 * 0.05 / 0.05 =
    // 3.0000000000000004): the slider still ends at k and the thumb sits on it, whether the end
    // is a tick's time or k steps added up.
    ASSERT_GT(std::ceil(TimelineScale::timeOf(3) / kTick), 3.0); // the case exists
    double summed = 0.0;
    for (int k = 0; k <= 100000; ++k) {
        const double t = TimelineScale::timeOf(k);
        const TimelineScale onTick(t, t);
        ASSERT_EQ(onTick.lastTick(), k) << "t = " << t;
        ASSERT_EQ(onTick.tick(), k) << "t = " << t;
        const TimelineScale stepped(summed, summed);
        ASSERT_EQ(stepped.lastTick(), k) << "sum of " << k << " steps";
        ASSERT_EQ(stepped.tick(), k) << "sum of " << k << " steps";
        summed += TimelineScale::kStep;
    }
    // A time just past a tick, by more than the snap, still adds one.
    EXPECT_EQ(TimelineScale(0.0, TimelineScale::timeOf(40) + 1.0e-4 * kTick).lastTick(), 41);
}

TEST(TimelineScale, aTimePastTheEndExtendsTheReach) {
    const TimelineScale scale(12.34, 10.0); // 246.8 ticks
    EXPECT_EQ(scale.end(), 12.34);
    EXPECT_EQ(scale.lastTick(), 247);
    EXPECT_EQ(scale.tick(), 247);
    EXPECT_EQ(TimelineScale(3.0, 10.0).end(), 10.0); // an earlier time leaves it
}

TEST(TimelineScale, negativeAndUndefinedTimesShowAtZero) {
    const TimelineScale negative(-0.3, 2.0);
    EXPECT_EQ(negative.end(), 2.0);
    EXPECT_EQ(negative.lastTick(), 40);
    EXPECT_EQ(negative.tick(), 0);
    EXPECT_EQ(TimelineScale(-5.0, -1.0).end(), 0.0);
    EXPECT_EQ(TimelineScale(-5.0, -1.0).lastTick(), 0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(TimelineScale(nan, 2.0).end(), 2.0);
    EXPECT_EQ(TimelineScale(nan, 2.0).tick(), 0);
    EXPECT_EQ(TimelineScale(1.0, nan).end(), 1.0);
    EXPECT_EQ(TimelineScale(1.0, nan).lastTick(), 20);
}

TEST(TimelineScale, largeTimesStopAtTheFarthestReachAndFitAnInt) {
    const int farthest = static_cast<int>(TimelineScale::kMaxEnd / kTick); // 2e8
    ASSERT_EQ(farthest, 200000000);
    for (const double t : {TimelineScale::kMaxEnd, 2.0e7, 1.0e12, 1.0e300,
                           std::numeric_limits<double>::infinity()}) {
        const TimelineScale scale(t, 60.0);
        EXPECT_EQ(scale.end(), TimelineScale::kMaxEnd) << "t = " << t;
        EXPECT_EQ(scale.lastTick(), farthest) << "t = " << t;
        EXPECT_EQ(scale.tick(), farthest) << "t = " << t;
    }
    // A long session's end, far from the cap: 123456.78 s is 2469135.6 ticks.
    const TimelineScale day(100000.0, 123456.78);
    EXPECT_EQ(day.lastTick(), 2469136);
    EXPECT_EQ(day.tick(), 2000000);
    EXPECT_EQ(TimelineScale(0.0, 5.0e7).lastTick(), farthest); // an end past the cap
}

TEST(TimelineScale, aTickStandsForItsTime) {
    EXPECT_EQ(TimelineScale::timeOf(0), 0.0);
    EXPECT_DOUBLE_EQ(TimelineScale::timeOf(60), 3.0);
    EXPECT_DOUBLE_EQ(TimelineScale::timeOf(200000000), TimelineScale::kMaxEnd);
    for (int k = 0; k <= 1000; ++k) { // a tick's time shows at that tick
        EXPECT_EQ(TimelineScale(TimelineScale::timeOf(k), 60.0).tick(), k);
    }
}

TEST(TimelineScale, stepsMoveByTheirLengthAndNeverBeforeZero) {
    EXPECT_DOUBLE_EQ(TimelineScale::stepped(1.0, TimelineScale::kStep), 1.05);
    EXPECT_DOUBLE_EQ(TimelineScale::stepped(1.0, -TimelineScale::kStep), 0.95);
    EXPECT_EQ(TimelineScale::stepped(0.02, -TimelineScale::kStep), 0.0); // back past 0
    EXPECT_EQ(TimelineScale::stepped(0.0, -TimelineScale::kStep), 0.0);
    EXPECT_EQ(TimelineScale::stepped(0.0, -1.0e9), 0.0);
    // A step forward is not held to the end: it simulates ahead, and the reach follows.
    const double ahead = TimelineScale::stepped(60.0, TimelineScale::kStep);
    EXPECT_DOUBLE_EQ(ahead, 60.05);
    EXPECT_EQ(TimelineScale(ahead, 60.0).lastTick(), 1201);
    EXPECT_EQ(TimelineScale(ahead, 60.0).tick(), 1201);
}
