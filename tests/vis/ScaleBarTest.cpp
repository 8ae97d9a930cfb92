// The 3D view's scale bar length (roundScaleLength): the longest 1, 2 or 5 times a power of ten
// not above the room there is.
#include <seastate/vis/scene/ScaleBar.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using seastate::vis::roundScaleLength;

TEST(ScaleBar, theLengthIsTheLongestRoundOneThatFits) {
    EXPECT_EQ(roundScaleLength(73.0), 50.0);
    EXPECT_EQ(roundScaleLength(20.0), 20.0);
    EXPECT_EQ(roundScaleLength(199.0), 100.0);
    EXPECT_EQ(roundScaleLength(0.3), 0.2);
    EXPECT_EQ(roundScaleLength(0.05), 0.05); // a round length itself, below 1 m
    EXPECT_EQ(roundScaleLength(1000.0), 1000.0);
    EXPECT_EQ(roundScaleLength(9999.0), 5000.0);
}

TEST(ScaleBar, noRoomGivesNoBar) {
    EXPECT_EQ(roundScaleLength(0.0), 0.0);
    EXPECT_EQ(roundScaleLength(-5.0), 0.0);
    EXPECT_EQ(roundScaleLength(std::numeric_limits<double>::infinity()), 0.0);
    EXPECT_EQ(roundScaleLength(std::numeric_limits<double>::quiet_NaN()), 0.0);
}
