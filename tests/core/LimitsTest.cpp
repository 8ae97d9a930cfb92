// The limits' range texts read as people write them, and as the messages always showed them.
#include <seastate/core/common/Limits.h>

#include <gtest/gtest.h>

#include <cmath>

namespace seastate::core::limits {
namespace {

TEST(Limits, RangesReadAsWritten) {
    EXPECT_EQ(toString(kWindSpeed), "[0, 100]");
    EXPECT_EQ(toString(kGravity), "[1e-6, 100]");
    EXPECT_EQ(toString(kFetch), "[1, 1e8]");
    EXPECT_EQ(toString(kDepth), "[0.01, 1e5]");
    EXPECT_EQ(toString(kSpreadingS), "[1e-9, 1000]");
    EXPECT_EQ(toString(kGridSpacing), "[1e-3, 1e4]");
    EXPECT_EQ(toString(kTransitionSpeedup), "[1e-12, 1e9]");
    EXPECT_EQ(toString(kWindDirectionDeg), "[-1e6, 1e6]");
    EXPECT_EQ(toString(kViewpoint), "[-1e9, 1e9]");
    EXPECT_EQ(toString(kFps), "[1e-6, 1000]");
    EXPECT_EQ(toString(kDirections), "[1, 1024]");
    EXPECT_EQ(toString(kGridCells), "[8, 4096]");
}

TEST(Limits, ContainsIsClosedAndRejectsNan) {
    EXPECT_TRUE(kWindSpeed.contains(0.0));
    EXPECT_TRUE(kWindSpeed.contains(100.0));
    EXPECT_FALSE(kWindSpeed.contains(std::nextafter(100.0, 200.0)));
    EXPECT_FALSE(kWindSpeed.contains(std::nan("")));
    EXPECT_FALSE(kGravity.contains(0.0));
    EXPECT_TRUE(kDirections.contains(1024));
    EXPECT_FALSE(kDirections.contains(0));
}

} // namespace
} // namespace seastate::core::limits
