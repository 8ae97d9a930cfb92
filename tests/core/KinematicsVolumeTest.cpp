// The kinematics volume frame: the grid's layout (x fastest, then up the column, then z), each
// column from -depth to the linear elevation, the values those of Kinematics::atPoint, and bad
// grids.
#include <seastate/core/evaluation/KinematicsVolume.h>
#include <seastate/core/spectra/ComponentSet.h>

#include <gtest/gtest.h>

#include <cmath>
#include <gmock/gmock.h>
#include <stdexcept>

using namespace seastate::core;

namespace {

Kinematics seaOn(double depth, bool wheeler = false) {
    SeaParams p;
    p.windSpeed = 8.0;
    p.directions = 6;
    p.depth = depth;
    KinematicsParams k;
    k.depth = depth;
    k.wheeler = wheeler;
    return Kinematics(buildComponents(p).components, k);
}

VolumeGrid smallGrid() {
    VolumeGrid g;
    g.x0 = -10.0;
    g.z0 = 5.0;
    g.lengthX = 40.0;
    g.lengthZ = 30.0;
    g.depth = 12.0;
    g.cellsX = 4;
    g.cellsY = 5;
    g.cellsZ = 3;
    return g;
}

} // namespace

TEST(KinematicsVolume, ColumnsRunFromTheDepthToTheElevationWithAtPointsValues) {
    for (const bool wheeler : {false, true}) {
        const Kinematics sea = seaOn(15.0, wheeler);
        const VolumeGrid g = smallGrid();
        const double t = 37.5;
        const VolumeFrame f = sampleVolume(sea, g, t);
        ASSERT_EQ(f.pointsX, 5);
        ASSERT_EQ(f.pointsY, 6);
        ASSERT_EQ(f.pointsZ, 4);
        ASSERT_EQ(f.positions.size(), 3U * 120U);
        for (int k = 0; k < f.pointsZ; ++k) {
            for (int i = 0; i < f.pointsX; ++i) {
                const double x = -10.0 + 10.0 * i;
                const double z = 5.0 + 10.0 * k;
                const double eta = sea.atPoint(x, 0.0, z, t).elevation;
                EXPECT_EQ(f.elevation[static_cast<std::size_t>(k * 5 + i)], eta);
                for (int j = 0; j < f.pointsY; ++j) {
                    const std::size_t p = static_cast<std::size_t>((k * 6 + j) * 5 + i);
                    const double y = -12.0 + (eta + 12.0) * j / 5.0;
                    EXPECT_NEAR(f.positions[3 * p], x, 1e-12);
                    EXPECT_NEAR(f.positions[3 * p + 1], y, 1e-12);
                    EXPECT_NEAR(f.positions[3 * p + 2], z, 1e-12);
                    if (j == 5) {
                        EXPECT_EQ(f.positions[3 * p + 1], eta) << "the top is the surface";
                    }
                    if (j == 0) {
                        EXPECT_EQ(f.positions[3 * p + 1], -12.0);
                    }
                    const KinematicsSample s = sea.atPoint(x, f.positions[3 * p + 1], z, t);
                    EXPECT_TRUE(s.wet);
                    for (int c = 0; c < 3; ++c) {
                        EXPECT_EQ(f.velocity[3 * p + c], s.velocity[c]);
                        EXPECT_EQ(f.acceleration[3 * p + c], s.acceleration[c]);
                    }
                    EXPECT_EQ(f.pressure[p], s.dynamicPressure);
                }
            }
        }
    }
}

TEST(KinematicsVolume, RefusesBadGrids) {
    const Kinematics sea = seaOn(15.0);
    const auto refuses = [&](auto change, const char* what) {
        VolumeGrid g = smallGrid();
        change(g);
        EXPECT_THAT([&] { (void)sampleVolume(sea, g, 0.0); },
                    testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr(what)));
    };
    refuses([](VolumeGrid& g) { g.depth = 16.0; }, "depth");
    refuses([](VolumeGrid& g) { g.depth = 0.0; }, "depth");
    refuses([](VolumeGrid& g) { g.lengthX = -1.0; }, "lengths");
    refuses([](VolumeGrid& g) { g.x0 = std::nan(""); }, "corner");
    refuses([](VolumeGrid& g) { g.cellsY = 0; }, "cells");
    refuses([](VolumeGrid& g) { g.cellsX = g.cellsZ = 1000; }, "points");
    EXPECT_THROW((void)sampleVolume(sea, smallGrid(), INFINITY), std::invalid_argument);
}

// The section: points along the line through the centre, columns as the volume's.
TEST(KinematicsVolume, SectionRunsAlongItsLine) {
    const Kinematics sea = seaOn(kDeepWater);
    SectionLine line;
    line.centreX = 30.0;
    line.centreZ = -20.0;
    line.direction = 0.5;
    line.length = 80.0;
    line.depth = 25.0;
    line.cellsAlong = 8;
    line.cellsDown = 4;
    const double t = 12.0;
    const VolumeFrame f = sampleSection(sea, line, t);
    ASSERT_EQ(f.pointsX, 9);
    ASSERT_EQ(f.pointsY, 5);
    ASSERT_EQ(f.pointsZ, 1);
    for (int i = 0; i < 9; ++i) {
        const double s = -40.0 + 10.0 * i;
        const double x = 30.0 + s * std::cos(0.5);
        const double z = -20.0 + s * std::sin(0.5);
        const double eta = sea.atPoint(x, 0.0, z, t).elevation;
        EXPECT_NEAR(f.elevation[static_cast<std::size_t>(i)], eta, 1e-12);
        for (int j = 0; j < 5; ++j) {
            const std::size_t p = static_cast<std::size_t>(j * 9 + i);
            EXPECT_NEAR(f.positions[3 * p], x, 1e-9);
            EXPECT_NEAR(f.positions[3 * p + 2], z, 1e-9);
            EXPECT_NEAR(f.positions[3 * p + 1], -25.0 + (eta + 25.0) * j / 4.0, 1e-9);
            const KinematicsSample k =
                sea.atPoint(f.positions[3 * p], f.positions[3 * p + 1], f.positions[3 * p + 2], t);
            EXPECT_EQ(f.velocity[3 * p + 1], k.velocity[1]);
            EXPECT_EQ(f.pressure[p], k.dynamicPressure);
        }
    }
    line.direction = std::nan("");
    EXPECT_THROW((void)sampleSection(sea, line, t), std::invalid_argument);
    line.direction = 0.0;
    line.cellsDown = 0;
    EXPECT_THROW((void)sampleSection(sea, line, t), std::invalid_argument);
}
