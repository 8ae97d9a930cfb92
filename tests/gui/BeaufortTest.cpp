// The Beaufort force shown beside the wind speed (beaufortForce, no display) against the WMO's
// table of equivalent speeds in m/s (WMO-No. 306, Manual on Codes, Volume I.1): each force from
// the lowest speed of its row (inclusive) to the lowest of the next (exclusive).
#include <seastate/app/gui/docks/Beaufort.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>

using seastate::app::beaufortForce;

namespace {

/// One row of the WMO table: a force and the lowest and highest speeds (m/s) it lists.
struct WmoRow {
    int force;
    double lowest;
    double highest;
};

// Calm is 0-0.2 m/s. Hurricane force has no highest speed: 100 m/s, the most SeaState takes,
// stands for it.
constexpr std::array<WmoRow, 12> kWmoRows{{{1, 0.3, 1.5},
                                           {2, 1.6, 3.3},
                                           {3, 3.4, 5.4},
                                           {4, 5.5, 7.9},
                                           {5, 8.0, 10.7},
                                           {6, 10.8, 13.8},
                                           {7, 13.9, 17.1},
                                           {8, 17.2, 20.7},
                                           {9, 20.8, 24.4},
                                           {10, 24.5, 28.4},
                                           {11, 28.5, 32.6},
                                           {12, 32.7, 100.0}}};

} // namespace

TEST(Beaufort, everyBoundOfTheWmoTableAtBothSides) {
    EXPECT_EQ(beaufortForce(0.0).number, 0);
    EXPECT_EQ(beaufortForce(0.2).number, 0); // calm's highest listed speed
    for (const WmoRow& row : kWmoRows) {
        // The lowest speed starts the force; the largest double below it is the force before.
        EXPECT_EQ(beaufortForce(row.lowest).number, row.force) << row.lowest;
        EXPECT_EQ(beaufortForce(std::nextafter(row.lowest, 0.0)).number, row.force - 1)
            << row.lowest;
        // The highest listed speed, and speeds between it and the next row's lowest, keep it.
        EXPECT_EQ(beaufortForce(row.highest).number, row.force) << row.highest;
        EXPECT_EQ(beaufortForce(row.highest + 0.05).number, row.force) << row.highest;
    }
}

TEST(Beaufort, namesAndTheEnds) {
    EXPECT_EQ(std::string(beaufortForce(0.2).name), "calm");
    EXPECT_EQ(std::string(beaufortForce(0.4).name), "light air");     // force 1
    EXPECT_EQ(std::string(beaufortForce(10.0).name), "fresh breeze"); // force 5
    EXPECT_EQ(std::string(beaufortForce(18.0).name), "gale");         // force 8
    EXPECT_EQ(beaufortForce(100.0).number, 12);
    EXPECT_EQ(std::string(beaufortForce(100.0).name), "hurricane force");
    EXPECT_EQ(beaufortForce(-3.0).number, 0);
    EXPECT_EQ(beaufortForce(std::numeric_limits<double>::quiet_NaN()).number, 0);
}
