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
