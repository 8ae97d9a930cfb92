// The export estimate: size on disk and time from the writer's measured figures (docs/export.md,
// "Estimates").
#include <seastate/vis/export/ExportEstimate.h>

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

using namespace seastate;
using namespace seastate::vis;

TEST(ExportEstimate, SizeAndTimeGrowWithFramesArraysAndWeakerCompression) {
    const core::Scenario s;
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
