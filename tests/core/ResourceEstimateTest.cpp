// Resource estimates of a scenario and the caps that refuse it before it runs (docs/limits.md).
#include <seastate/core/common/ResourceEstimate.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/session/Scenario.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace seastate::core;

TEST(ResourceEstimate, CountsGridPointsAndComponentsOfTheDefaultScenario) {
    const Scenario s; // 128 cells, 3 levels, 16 directions, one 10 m/s point (class 3, 21 bins)
    const ResourceEstimate e = estimateResources(s);
    // V = (M+1)^2 + (L-1)(3 M^2/4 + M) = 129^2 + 2 (12288 + 128) = 41473 (docs/grid.md)
    EXPECT_EQ(e.gridPoints, 41473.0);
    EXPECT_EQ(e.components, 21.0 * 16.0); // one class, no turn: n m
    EXPECT_EQ(e.pointEvaluations, 41473.0 * 336.0);
    EXPECT_NO_THROW(checkResourceLimits(e));
    EXPECT_NO_THROW(s.validate());
}

TEST(ResourceEstimate, ATransitionCountsEveryClassAndATurnTheWholeCircle) {
    Scenario s;
    s.wind = {{0.0, 10.0, 0.0, WindChange::Step}, {10.0, 20.0, 90.0, WindChange::Step}};
    // classes 3 (21 bins) and 6 (20 bins), over 2m directions since the wind turns
    EXPECT_EQ(estimateResources(s).components, (21.0 + 20.0) * 16.0 * 2.0);
}

TEST(ResourceEstimate, AHugeGridIsRefusedUpFrontNamingTheEstimateAndTheCap) {
    Scenario s;
    // 2049^2 + 2 (3 2048^2 / 4 + 2048) = 1.05e7 points: under the grid's own 2^25-vertex cap, but
    // 3.4 GB at kBytesPerGridPoint.
    s.grid.cells = 2048;
    s.grid.levels = 3;
    try {
        s.validate();
        FAIL() << "a 2048-cell 3-level grid (3.4 GB estimated) passed";
    } catch (const ScenarioValueError& error) {
        const std::string what = error.what();
        EXPECT_EQ(error.keyPath(), "grid");
        EXPECT_NE(what.find("GB of memory"), std::string::npos) << what;
        EXPECT_NE(what.find("the cap is 2 GB"), std::string::npos) << what;
    }
}

TEST(ResourceEstimate, TooMuchWorkPerFrameIsRefusedNamingTheEstimateAndTheCap) {
    Scenario s;
    s.grid.cells = 1024;
    s.grid.levels = 1;
    s.sea.directions = 1024;
    s.wind = {{0.0, 3.0, 0.0, WindChange::Step}, {10.0, 20.0, 90.0, WindChange::Step}};
    // 1025^2 points x (24 + 20) x 2048 components = 9.5e10 evaluations; memory 1.1 GB, under 2 GB
    const ResourceEstimate e = estimateResources(s);
    ASSERT_LT(e.bytes, ResourceLimits{}.maxBytes);
    try {
        checkResourceLimits(e);
        FAIL() << "9.5e10 evaluations per frame passed";
    } catch (const ResourceLimitError& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find("component-point evaluations per frame"), std::string::npos) << what;
        EXPECT_NE(what.find("the cap is 2e+10"), std::string::npos) << what;
    }
}

TEST(ResourceEstimate, LimitsAreParameters) {
    const Scenario s;
    ResourceLimits tight;
    tight.maxBytes = 1.0e6;
    EXPECT_THROW(checkResourceLimits(estimateResources(s), tight), ResourceLimitError);
}

namespace {

/// Deep-water PM peak wavelength 2 pi g / w_p^2, w_p = (4 beta / 5)^(1/4) g / u (DESIGN.md 2.1).
double pmPeakWavelength(double u, double g = 9.8) {
    const double wp = std::pow(4.0 * 0.74 / 5.0, 0.25) * g / u;
    return 2.0 * M_PI * g / (wp * wp);
}

} // namespace

TEST(ExportEstimate, SizeAndTimeGrowWithFramesArraysAndWeakerCompression) {
    const Scenario s;
    ExportPlan plan;
    plan.frames = 100;
    plan.lastTime = 9.9;
    const ExportEstimate e = estimateExport(s, s.grid, plan);
    EXPECT_EQ(e.frames, 100);
    EXPECT_EQ(e.resources.gridPoints, 41473.0);
    EXPECT_DOUBLE_EQ(e.diskBytes, 100.0 * e.bytesPerFrame);
    EXPECT_DOUBLE_EQ(e.seconds, kRunStartSeconds + 100.0 * e.secondsPerFrame);
    // Each array value adds the measured bytes per vertex.
    ExportPlan height = plan;
    height.arrays = {"Height"};
    const double fewer = estimateExport(s, s.grid, height).bytesPerFrame;
    const double perValue = surfaceDiskBytes(plan.compression).perValue;
    EXPECT_NEAR(e.bytesPerFrame - fewer, 41473.0 * 7.0 * perValue, 1e-6 * e.bytesPerFrame);
    // zlib writes the least and takes the longest.
    std::vector<ExportEstimate> by;
    for (const Compression c : {Compression::Zlib, Compression::Lz4, Compression::None}) {
        plan.compression = c;
        by.push_back(estimateExport(s, s.grid, plan));
    }
    EXPECT_LT(by[0].diskBytes, by[1].diskBytes);
    EXPECT_LT(by[1].diskBytes, by[2].diskBytes);
    EXPECT_GT(by[0].seconds, by[1].seconds);
    plan.frames = 0;
    EXPECT_EQ(estimateExport(s, s.grid, plan).diskBytes, 0.0);
    EXPECT_EQ(estimateExport(s, s.grid, plan).seconds, 0.0);
    plan.frames = -1;
    EXPECT_THROW(estimateExport(s, s.grid, plan), std::invalid_argument);
}

TEST(ExportEstimate, GridSideAgainstThePeakWavelengthsOfTheRun) {
    Scenario s; // steady 10 m/s: class 3, w_max 2.5 rad/s
    ExportPlan plan;
    plan.frames = 10;
    plan.lastTime = 0.9;
    ExportEstimate e = estimateExport(s, s.grid, plan);
    // M d 2^(L-1) with d = (2 pi g / w_max^2) / 8.
    EXPECT_NEAR(e.gridSide, 128.0 * (2.0 * M_PI * 9.8 / 6.25 / 8.0) * 4.0, 1e-9);
    EXPECT_NEAR(e.peakWavelength, pmPeakWavelength(10.0), 1e-6 * pmPeakWavelength(10.0));
    EXPECT_FALSE(e.gridTooSmall());
    GridSettings fixed{64, 2, 0.5}; // 64 cells of 0.5 m, 2 levels: 64 m
    e = estimateExport(s, fixed, plan);
    EXPECT_DOUBLE_EQ(e.gridSide, 64.0);
    EXPECT_TRUE(e.gridTooSmall()); // 64 m < 2 x 83 m
    // Calm to gale: 3 m/s to 10 s, then a ramp to 20 m/s at 70 s.
    s.wind = {{0.0, 3.0, 0.0, WindChange::Step},
              {10.0, 3.0, 0.0, WindChange::Step},
              {70.0, 20.0, 0.0, WindChange::Ramp}};
    plan.lastTime = 40.0; // half way up the ramp: 11.5 m/s
    e = estimateExport(s, s.grid, plan);
    EXPECT_NEAR(e.peakWavelength, pmPeakWavelength(11.5), 1e-6 * pmPeakWavelength(11.5));
    EXPECT_EQ(e.peakWavelengthTime, 40.0);
    plan.lastTime = 180.0;
    e = estimateExport(s, s.grid, plan);
    EXPECT_NEAR(e.peakWavelength, pmPeakWavelength(20.0), 1e-6 * pmPeakWavelength(20.0));
    EXPECT_EQ(e.peakWavelengthTime, 70.0);
    // A grid that follows the sea takes the gale's band spacing (w_max 1.2 rad/s, the eighth of
    // its 42.8 m shortest wave, which covers more than 4 of its 333 m peak wavelength).
    EXPECT_NEAR(e.gridSide, 128.0 * (2.0 * M_PI * 9.8 / 1.44 / 8.0) * 4.0, 1e-9);
    EXPECT_FALSE(e.gridTooSmall());
    // A fixed grid is made for the 3 m/s band (w_max 6 rad/s): 109.5 m < 2 x 333 m.
    plan.gridFollowsSea = false;
    e = estimateExport(s, s.grid, plan);
    EXPECT_NEAR(e.gridSide, 128.0 * (2.0 * M_PI * 9.8 / 36.0 / 8.0) * 4.0, 1e-9);
    EXPECT_TRUE(e.gridTooSmall());
    // A small grid that follows the sea covers 4 peak wavelengths: 4 x 333 m over 32 cells.
    plan.gridFollowsSea = true;
    e = estimateExport(s, GridSettings{16, 2, 0.0}, plan);
    EXPECT_NEAR(e.gridSide, kAutoSpacingMax * 32.0, 1e-9); // 41.7 m, clamped at 10 m
    EXPECT_TRUE(e.gridTooSmall());
    e = estimateExport(s, GridSettings{48, 3, 0.0}, plan); // 6.9 m > the band's 5.3 m
    EXPECT_NEAR(e.gridSide, 4.0 * pmPeakWavelength(20.0), 1e-6 * pmPeakWavelength(20.0));
    EXPECT_FALSE(e.gridTooSmall());
}
