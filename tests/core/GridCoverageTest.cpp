// The grid's coverage of the longest waves of a run: the outermost level's side against the
// longest peak wavelength of the winds up to a time (docs/export.md).
#include <seastate/core/grid/GridCoverage.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/session/Scenario.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace seastate::core;

namespace {

/// Deep-water PM peak wavelength 2 pi g / w_p^2, w_p = (4 beta / 5)^(1/4) g / u (DESIGN.md 2.1).
double pmPeakWavelengthWithG(double u, double g = 9.8) {
    const double wp = std::pow(4.0 * 0.74 / 5.0, 0.25) * g / u;
    return 2.0 * M_PI * g / (wp * wp);
}

} // namespace

TEST(GridCoverage, GridSideAgainstThePeakWavelengthsOfTheRun) {
    Scenario s; // steady 10 m/s: class 3, w_max 2.5 rad/s
    double until = 0.9;
    bool followsSea = true;
    GridCoverage e = gridCoverage(s, s.grid, until, followsSea);
    // M d 2^(L-1) with d = (2 pi g / w_max^2) / 8.
    EXPECT_NEAR(e.gridSide, 128.0 * (2.0 * M_PI * 9.8 / 6.25 / 8.0) * 4.0, 1e-9);
    EXPECT_NEAR(e.peakWavelength, pmPeakWavelengthWithG(10.0), 1e-6 * pmPeakWavelengthWithG(10.0));
    EXPECT_FALSE(e.tooSmall());
    GridSettings fixed{64, 2, 0.5}; // 64 cells of 0.5 m, 2 levels: 64 m
    e = gridCoverage(s, fixed, until, followsSea);
    EXPECT_DOUBLE_EQ(e.gridSide, 64.0);
    EXPECT_TRUE(e.tooSmall()); // 64 m < 2 x 83 m
    // Calm to gale: 3 m/s to 10 s, then a ramp to 20 m/s at 70 s.
    s.wind = {{0.0, 3.0, 0.0, WindChange::Step},
              {10.0, 3.0, 0.0, WindChange::Step},
              {70.0, 20.0, 0.0, WindChange::Ramp}};
    until = 40.0; // half way up the ramp: 11.5 m/s
    e = gridCoverage(s, s.grid, until, followsSea);
    EXPECT_NEAR(e.peakWavelength, pmPeakWavelengthWithG(11.5), 1e-6 * pmPeakWavelengthWithG(11.5));
    EXPECT_EQ(e.peakWavelengthTime, 40.0);
    until = 180.0;
    e = gridCoverage(s, s.grid, until, followsSea);
    EXPECT_NEAR(e.peakWavelength, pmPeakWavelengthWithG(20.0), 1e-6 * pmPeakWavelengthWithG(20.0));
    EXPECT_EQ(e.peakWavelengthTime, 70.0);
    // A grid that follows the sea takes the gale's band spacing (w_max 1.2 rad/s, the eighth of
    // its 42.8 m shortest wave, which covers more than 4 of its 333 m peak wavelength).
    EXPECT_NEAR(e.gridSide, 128.0 * (2.0 * M_PI * 9.8 / 1.44 / 8.0) * 4.0, 1e-9);
    EXPECT_FALSE(e.tooSmall());
    // A fixed grid is made for the 3 m/s band (w_max 6 rad/s): 109.5 m < 2 x 333 m.
    followsSea = false;
    e = gridCoverage(s, s.grid, until, followsSea);
    EXPECT_NEAR(e.gridSide, 128.0 * (2.0 * M_PI * 9.8 / 36.0 / 8.0) * 4.0, 1e-9);
    EXPECT_TRUE(e.tooSmall());
    // A small grid that follows the sea covers 4 peak wavelengths: 4 x 333 m over 32 cells.
    followsSea = true;
    e = gridCoverage(s, GridSettings{16, 2, 0.0}, until, followsSea);
    EXPECT_NEAR(e.gridSide, kAutoSpacingMax * 32.0, 1e-9); // 41.7 m, clamped at 10 m
    EXPECT_TRUE(e.tooSmall());
    e = gridCoverage(s, GridSettings{48, 3, 0.0}, until, followsSea); // 6.9 m > the band's 5.3 m
    EXPECT_NEAR(e.gridSide, 4.0 * pmPeakWavelengthWithG(20.0), 1e-6 * pmPeakWavelengthWithG(20.0));
    EXPECT_FALSE(e.tooSmall());
}
