// The camera's geometry (CameraMath, no display): viewpoint moves on the sea plane, the camera's
// limits and the framing of the sea; the turntable's orbits keep up up and the elevation in range,
// zooms keep the target under the pointer, and the horizon's row follows the elevation.
#include <seastate/app/gui/view/CameraMath.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/grid/ViewGrid.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

using namespace seastate::app;

namespace {

using seastate::core::kPi;

double distanceOf(const CameraPose& pose) {
    return std::sqrt(std::pow(pose.position[0] - pose.focal[0], 2) +
                     std::pow(pose.position[1] - pose.focal[1], 2) +
                     std::pow(pose.position[2] - pose.focal[2], 2));
}

// The horizontal unit direction the camera looks along.
std::array<double, 2> lookDirection(const CameraPose& pose) {
    const double x = pose.focal[0] - pose.position[0];
    const double z = pose.focal[2] - pose.position[2];
    const double n = std::hypot(x, z);
    return {x / n, z / n};
}

double dot(const std::array<double, 3>& a, const double b[3]) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

CameraPose rolled() {
    // A camera 30 degrees up, looking along +x, its up tilted 20 degrees out of the vertical.
    CameraPose pose;
    pose.focal = {5.0, 0.0, -3.0};
    const double e = 30.0 * kPi / 180.0;
    pose.position = {5.0 - 100.0 * std::cos(e), 100.0 * std::sin(e), -3.0};
    const double r = 20.0 * kPi / 180.0;
    pose.viewUp = {std::sin(e) * std::cos(r), std::cos(e) * std::cos(r), std::sin(r)};
    return pose;
}

} // namespace

TEST(CameraMath, ViewpointMovesAlongTheViewOnTheSeaPlane) {
    // Looking from (0, 10, 0) at (3, 0, 4): forward on the sea plane is (0.6, 0.8), right is
    // forward x up = (-0.8, 0.6); exact in binary to within a few ulps.
    const double position[3] = {0.0, 10.0, 0.0};
    const double focal[3] = {3.0, 0.0, 4.0};
    const PlaneStep forward = viewpointMove(position, focal, 1.0, 0.0, 2.0);
    EXPECT_NEAR(forward.dx, 1.2, 1e-12);
    EXPECT_NEAR(forward.dz, 1.6, 1e-12);
    const PlaneStep right = viewpointMove(position, focal, 0.0, 1.0, 2.0);
    EXPECT_NEAR(right.dx, -1.6, 1e-12);
    EXPECT_NEAR(right.dz, 1.2, 1e-12);
    // Straight down there is no view direction on the plane: forward is +x.
    const double below[3] = {0.0, 0.0, 0.0};
    const PlaneStep down = viewpointMove(position, below, 1.0, 0.0, 1.0);
    EXPECT_EQ(down.dx, 1.0);
    EXPECT_EQ(down.dz, 0.0);
}

TEST(CameraMath, LimitsAndFramingFollowTheGridAndTheSea) {
    seastate::core::ViewGridParams params;
    params.spacing = 1.0;
    const seastate::core::ViewGrid grid(params, 2.0, 9.8);
    const CameraLimits limits = cameraLimits(grid, 2.0);
    EXPECT_EQ(limits.minDistance, 4.0);
    EXPECT_EQ(limits.maxDistance, 512.0); // 128 cells x 1 m x 2^2
    // Horizon levels widen the grid, not the camera's reach.
    seastate::core::ViewGridParams wide = params;
    wide.horizonLevels = kHorizonLevels;
    EXPECT_EQ(cameraLimits(seastate::core::ViewGrid(wide, 2.0, 9.8), 2.0).maxDistance, 512.0);
    EXPECT_EQ(limits.minHeight, 2.0);
    const double view = 2.0 * std::tan(0.5 * kViewAngleDeg * kPi / 180.0);
    EXPECT_GE(framingDistance(80.0, grid, limits) * view, 3.0 * 80.0);
    EXPECT_EQ(framingDistance(0.0, grid, limits), 128.0);
    EXPECT_EQ(framingDistance(1e6, grid, limits), limits.maxDistance);
    EXPECT_FALSE(needsReframe(80.0, 150.0));
    EXPECT_TRUE(needsReframe(80.0, 170.0));
    EXPECT_TRUE(needsReframe(80.0, 39.0));
    EXPECT_TRUE(needsReframe(0.0, 10.0));
    EXPECT_FALSE(needsReframe(0.0, 0.0));
}

TEST(CameraMath, PosesOutsideTheLimitsAreMovedInsideKeepingTheirHeading) {
    seastate::core::ViewGridParams params;
    params.spacing = 1.0;
    const CameraLimits limits = cameraLimits(seastate::core::ViewGrid(params, 2.0, 9.8), 2.0);
    // Under the sea, too close, too far, looking at a point above the sea: each is moved inside,
    // keeping the focal point's x and z and the horizontal direction.
    const std::array<CameraPose, 4> outside{{
        {{-100.0, -5.0, 0.0}, {0.0, 0.0, 0.0}},
        {{-1.0, 0.5, 1.0}, {0.0, 0.0, 0.0}},
        {{-900.0, 300.0, -900.0}, {0.0, 0.0, 0.0}},
        {{50.0, 11.0, 0.0}, {0.0, 10.0, 0.0}},
    }};
    for (const CameraPose& pose : outside) {
        EXPECT_FALSE(insideLimits(pose, limits));
        const CameraPose clamped = clampPose(pose, limits);
        EXPECT_TRUE(insideLimits(clamped, limits));
        EXPECT_EQ(clamped.focal, (std::array<double, 3>{pose.focal[0], 0.0, pose.focal[2]}));
        const auto before = lookDirection(pose);
        const auto after = lookDirection(clamped);
        EXPECT_LT(std::abs(before[0] * after[1] - before[1] * after[0]), 1e-9);
        EXPECT_GT(before[0] * after[0] + before[1] * after[1], 0.0);
    }
    const CameraPose inside{{-100.0, 60.0, 0.0}, {0.0, 0.0, 0.0}};
    EXPECT_TRUE(insideLimits(inside, limits));
    EXPECT_EQ(clampPose(inside, limits).position, inside.position);
}

TEST(CameraTurntable, LevelledHasNoRollAndKeepsTheView) {
    const CameraPose pose = rolled();
    EXPECT_NEAR(rollDeg(pose), 20.0, 1e-9);
    const CameraPose level = levelled(pose);
    EXPECT_NEAR(rollDeg(level), 0.0, 1e-9);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(level.position[i], pose.position[i], 1e-9);
        EXPECT_NEAR(level.focal[i], pose.focal[i], 1e-12);
    }
    // Up is perpendicular to the view and has a positive y.
    const double view[3] = {pose.focal[0] - pose.position[0], pose.focal[1] - pose.position[1],
                            pose.focal[2] - pose.position[2]};
    EXPECT_NEAR(dot(level.viewUp, view), 0.0, 1e-9);
    EXPECT_GT(level.viewUp[1], 0.0);
}

TEST(CameraTurntable, OrbitsKeepDistanceRollAndElevationRange) {
    CameraPose pose = levelled(rolled());
    const double distance = distanceOf(pose);
    const double steps[][2] = {{37.0, 0.0},   {0.0, 25.0}, {-80.0, -70.0}, {10.0, 200.0},
                               {0.0, -500.0}, {1.0, 1.0},  {-1.0, -1.0},   {181.0, 45.0}};
    for (const auto& step : steps) {
        const double before = elevationDeg(pose);
        pose = orbit(pose, step[0], step[1]);
        EXPECT_NEAR(distanceOf(pose), distance, 1e-9 * distance);
        EXPECT_NEAR(rollDeg(pose), 0.0, 1e-9);
        const double expected = std::clamp(before + step[1], kMinElevationDeg, 90.0);
        EXPECT_NEAR(elevationDeg(pose), expected, 1e-9);
        EXPECT_DOUBLE_EQ(pose.focal[0], 5.0);
        EXPECT_DOUBLE_EQ(pose.focal[2], -3.0);
    }
}

TEST(CameraTurntable, AzimuthTurnsAboutTheVertical) {
    CameraPose pose;
    pose.focal = {0.0, 0.0, 0.0};
    pose.position = {-100.0, 100.0, 0.0}; // looking along +x, 45 degrees down
    const CameraPose turned = orbit(pose, 90.0, 0.0);
    // +90 degrees about +y (counter-clockwise from above) takes the heading +x to -z.
    EXPECT_NEAR(turned.position[0], 0.0, 1e-9);
    EXPECT_NEAR(turned.position[2], 100.0, 1e-9);
    EXPECT_NEAR(turned.position[1], 100.0, 1e-9);
}

TEST(CameraTurntable, StraightDownKeepsTheHeadingAsUp) {
    CameraPose pose;
    pose.focal = {0.0, 0.0, 0.0};
    pose.position = {0.0, 50.0, 0.0};
    pose.viewUp = {0.0, 0.0, 1.0};
    const CameraPose level = levelled(pose);
    EXPECT_NEAR(level.viewUp[2], 1.0, 1e-12);
    EXPECT_NEAR(level.position[1], 50.0, 1e-12);
    const CameraPose lowered = orbit(level, 0.0, -30.0);
    EXPECT_NEAR(elevationDeg(lowered), 60.0, 1e-9);
    // Lowered toward the old up: the camera moves to -z and looks toward +z.
    EXPECT_LT(lowered.position[2], 0.0);
}

TEST(CameraTurntable, ZoomTowardKeepsTheTargetOnTheLineOfSight) {
    CameraPose pose;
    pose.focal = {0.0, 0.0, 0.0};
    pose.position = {-60.0, 80.0, 0.0};
    const double target[3] = {30.0, 0.0, 40.0};
    const CameraPose zoomed = zoomToward(pose, target, 2.0);
    EXPECT_NEAR(distanceOf(zoomed), 50.0, 1e-9);
    EXPECT_DOUBLE_EQ(zoomed.focal[1], 0.0);
    // The direction from the camera to the target is unchanged (it stays under the pointer).
    for (int i = 0; i < 3; ++i) {
        const double before = (target[i] - pose.position[i]) / 2.0;
        EXPECT_NEAR(target[i] - zoomed.position[i], before, 1e-9);
    }
}

TEST(CameraTurntable, SeaPlaneHitOnlyBelowTheHorizon) {
    const double origin[3] = {1.0, 10.0, 2.0};
    const double down[3] = {1.0, -1.0, 0.5};
    double hit[3];
    ASSERT_TRUE(seaPlaneHit(origin, down, hit));
    EXPECT_DOUBLE_EQ(hit[0], 11.0);
    EXPECT_DOUBLE_EQ(hit[1], 0.0);
    EXPECT_DOUBLE_EQ(hit[2], 7.0);
    const double level[3] = {1.0, 0.0, 0.0};
    EXPECT_FALSE(seaPlaneHit(origin, level, hit));
    const double up[3] = {1.0, 0.1, 0.0};
    EXPECT_FALSE(seaPlaneHit(origin, up, hit));
}

TEST(CameraTurntable, HorizonRowFollowsTheElevation) {
    // Level: the horizon halves the view; looking down by half the view angle, the top row.
    EXPECT_DOUBLE_EQ(horizonRow(0.0, 40.0, 600.0), 300.0);
    EXPECT_NEAR(horizonRow(20.0, 40.0, 600.0), 0.0, 1e-9);
    EXPECT_NEAR(horizonRow(10.0, 40.0, 600.0),
                300.0 * (1.0 - std::tan(10.0 * kPi / 180.0) / std::tan(20.0 * kPi / 180.0)), 1e-9);
    EXPECT_LT(horizonRow(30.0, 40.0, 600.0), 0.0);
    EXPECT_TRUE(std::isinf(horizonRow(90.0, 40.0, 600.0)));
}
