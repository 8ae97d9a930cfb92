// The Beaufort force shown beside the wind speed (beaufortForce, no display): force n from the
// upper bound of force n - 1 (m/s, inclusive) to its own (exclusive); hurricane force from 32.6
// m/s.
#include <seastate/app/gui/docks/Beaufort.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>

using seastate::app::beaufortForce;

TEST(Beaufort, eachForceStartsAtTheUpperBoundOfTheOneBelow) {
    // WMO-No. 8's upper bounds of forces 0 to 11 (m/s), as the header's table has them.
    const std::array<double, 12> upper{0.5,  1.5,  3.3,  5.5,  7.9,  10.7,
                                       13.8, 17.1, 20.7, 24.4, 28.4, 32.6};
    EXPECT_EQ(beaufortForce(0.0).number, 0);
    for (std::size_t n = 0; n < upper.size(); ++n) {
        const int force = static_cast<int>(n);
        EXPECT_EQ(beaufortForce(std::nextafter(upper[n], 0.0)).number, force) << upper[n];
        EXPECT_EQ(beaufortForce(upper[n]).number, force + 1) << upper[n];
    }
}

TEST(Beaufort, namesAndTheEnds) {
    EXPECT_EQ(std::string(beaufortForce(0.2).name), "calm");
    EXPECT_EQ(std::string(beaufortForce(10.0).name), "fresh breeze"); // force 5
    EXPECT_EQ(std::string(beaufortForce(18.0).name), "gale");         // force 8
    EXPECT_EQ(beaufortForce(100.0).number, 12);
    EXPECT_EQ(std::string(beaufortForce(100.0).name), "hurricane force");
    EXPECT_EQ(beaufortForce(-3.0).number, 0);
    EXPECT_EQ(beaufortForce(std::numeric_limits<double>::quiet_NaN()).number, 0);
}
