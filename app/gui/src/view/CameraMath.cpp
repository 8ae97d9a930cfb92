// The viewpoint moves, framing, presets and limits of the GUI's camera.
#include <seastate/app/gui/view/CameraMath.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/grid/ViewGrid.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace seastate::app {
namespace {

using core::kPi;

double radians(double degrees) {
    return degrees * kPi / 180.0;
}

double outerSize(const core::ViewGrid& grid) {
    return grid.detailSize();
}

} // namespace

PlaneStep viewpointMove(const double position[3], const double focal[3], double forward,
                        double right, double step) {
    double fx = focal[0] - position[0];
    double fz = focal[2] - position[2];
    const double length = std::hypot(fx, fz);
    if (length < 1e-9) {
        fx = 1.0;
        fz = 0.0;
    } else {
        fx /= length;
        fz /= length;
    }
    return {step * (forward * fx - right * fz), step * (forward * fz + right * fx)};
}

double viewpointStep(const core::ViewGrid& grid) {
    return 8.0 * grid.spacing();
}

CameraLimits cameraLimits(const core::ViewGrid& grid, double hs) {
    CameraLimits limits;
    limits.minDistance = 4.0 * grid.spacing();
    limits.maxDistance = std::max(outerSize(grid), 2.0 * limits.minDistance);
    const double crests = std::isfinite(hs) ? std::max(hs, 0.0) : 0.0;
    limits.minHeight = std::max({crests, 2.0 * grid.spacing(), 1.0});
    return limits;
}

CameraPose clampPose(const CameraPose& pose, const CameraLimits& limits) {
    const double v[3] = {pose.position[0] - pose.focal[0], pose.position[1] - pose.focal[1],
                         pose.position[2] - pose.focal[2]};
    const double original = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double horizontal = std::hypot(v[0], v[2]);
    double hx = 1.0;
    double hz = 0.0;
    if (horizontal > 1e-12 * std::max(original, 1.0)) {
        hx = v[0] / horizontal;
        hz = v[2] / horizontal;
    }
    double distance = std::clamp(original, limits.minDistance, limits.maxDistance);
    // The camera's rise above the focal point, scaled with the distance; at least minHeight.
    double rise = original > 0.0 ? v[1] * distance / original : distance;
    if (rise < limits.minHeight) {
        rise = limits.minHeight;
        distance = std::max(distance, rise);
    }
    const double across = std::sqrt(std::max(distance * distance - rise * rise, 0.0));
    CameraPose out = pose;
    out.focal[1] = 0.0; // on the mean surface: a pan moves over the sea, never into it
    out.position = {pose.focal[0] + across * hx, rise, pose.focal[2] + across * hz};
    return out;
}

bool insideLimits(const CameraPose& pose, const CameraLimits& limits) {
    const double dx = pose.position[0] - pose.focal[0];
    const double dy = pose.position[1] - pose.focal[1];
    const double dz = pose.position[2] - pose.focal[2];
    const double distance = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double tolerance = 1e-9 * std::max(distance, 1.0);
    return std::abs(pose.focal[1]) <= tolerance && distance >= limits.minDistance - tolerance &&
           distance <= std::max(limits.maxDistance, limits.minHeight) + tolerance &&
           dy >= limits.minHeight - tolerance;
}

double framingDistance(double wavelength, const core::ViewGrid& grid, const CameraLimits& limits) {
    const double distance =
        wavelength > 0.0 && std::isfinite(wavelength)
            ? kFramedWavelengths * wavelength / (2.0 * std::tan(0.5 * radians(kViewAngleDeg)))
            : 0.25 * outerSize(grid);
    return std::clamp(distance, limits.minDistance, limits.maxDistance);
}

bool needsReframe(double framed, double current) {
    const bool framedCalm = !(framed > 0.0);
    const bool currentCalm = !(current > 0.0);
    if (framedCalm || currentCalm) {
        return framedCalm != currentCalm;
    }
    return std::max(framed, current) / std::min(framed, current) > kReframeRatio;
}

double elevationDeg(const CameraPose& pose) {
    const double dx = pose.position[0] - pose.focal[0];
    const double dy = pose.position[1] - pose.focal[1];
    const double dz = pose.position[2] - pose.focal[2];
    return std::atan2(dy, std::hypot(dx, dz)) * 180.0 / kPi;
}

namespace {

// The horizontal unit vector (x, z) from the camera toward the focal point; looking straight
// down, the horizontal part of the view-up (or +x).
std::array<double, 2> viewHeading(const CameraPose& pose) {
    double hx = pose.focal[0] - pose.position[0];
    double hz = pose.focal[2] - pose.position[2];
    double length = std::hypot(hx, hz);
    const double distance = std::hypot(length, pose.focal[1] - pose.position[1]);
    if (length <= 1e-9 * std::max(distance, 1.0)) {
        hx = pose.viewUp[0];
        hz = pose.viewUp[2];
        length = std::hypot(hx, hz);
        if (length <= 1e-12) {
            return {1.0, 0.0};
        }
    }
    return {hx / length, hz / length};
}

// The camera at `distance` from `focal` seen at elevation e (deg) along heading h: looking along
// h, down by e, with up = sin(e) h + cos(e) y (perpendicular to the view, in its vertical plane).
CameraPose poseAt(const std::array<double, 3>& focal, const std::array<double, 2>& heading,
                  double elevation, double distance) {
    const double e = radians(elevation);
    const double across = distance * std::cos(e);
    CameraPose pose;
    pose.focal = focal;
    pose.position = {focal[0] - across * heading[0], focal[1] + distance * std::sin(e),
                     focal[2] - across * heading[1]};
    pose.viewUp = {std::sin(e) * heading[0], std::cos(e), std::sin(e) * heading[1]};
    return pose;
}

double distanceOf(const CameraPose& pose) {
    const double dx = pose.position[0] - pose.focal[0];
    const double dy = pose.position[1] - pose.focal[1];
    const double dz = pose.position[2] - pose.focal[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

} // namespace

CameraPose levelled(const CameraPose& pose) {
    return poseAt(pose.focal, viewHeading(pose), elevationDeg(pose), distanceOf(pose));
}

CameraPose orbit(const CameraPose& pose, double dAzimuthDeg, double dElevationDeg) {
    const std::array<double, 2> h = viewHeading(pose);
    // A rotation by +a about +y (counter-clockwise seen from above, right-handed with y up) maps
    // (x, z) to (x cos a + z sin a, -x sin a + z cos a).
    const double a = radians(dAzimuthDeg);
    const std::array<double, 2> turned{h[0] * std::cos(a) + h[1] * std::sin(a),
                                       -h[0] * std::sin(a) + h[1] * std::cos(a)};
    const double elevation = std::clamp(elevationDeg(pose) + dElevationDeg, kMinElevationDeg, 90.0);
    return poseAt(pose.focal, turned, elevation, distanceOf(pose));
}

bool seaPlaneHit(const double origin[3], const double direction[3], double hit[3]) {
    if (!(direction[1] < 0.0) || !(origin[1] > 0.0)) {
        return false;
    }
    const double t = -origin[1] / direction[1];
    hit[0] = origin[0] + t * direction[0];
    hit[1] = 0.0;
    hit[2] = origin[2] + t * direction[2];
    return std::isfinite(hit[0]) && std::isfinite(hit[2]);
}

CameraPose zoomToward(const CameraPose& pose, const double target[3], double factor) {
    CameraPose out = pose;
    if (!(factor > 0.0) || !std::isfinite(factor)) {
        return out;
    }
    for (int i = 0; i < 3; ++i) {
        out.position[i] = target[i] + (pose.position[i] - target[i]) / factor;
        out.focal[i] = target[i] + (pose.focal[i] - target[i]) / factor;
    }
    return out;
}

double rollDeg(const CameraPose& pose) {
    const double d[3] = {pose.focal[0] - pose.position[0], pose.focal[1] - pose.position[1],
                         pose.focal[2] - pose.position[2]};
    // The normal of the vertical plane through the view: d x y = (-dz, 0, dx).
    const double n[3] = {-d[2], 0.0, d[0]};
    const double nLength = std::hypot(n[0], n[2]);
    const double upLength =
        std::sqrt(pose.viewUp[0] * pose.viewUp[0] + pose.viewUp[1] * pose.viewUp[1] +
                  pose.viewUp[2] * pose.viewUp[2]);
    if (nLength <= 1e-9 * std::max(distanceOf(pose), 1.0) || upLength <= 0.0) {
        return 0.0;
    }
    const double out = (n[0] * pose.viewUp[0] + n[2] * pose.viewUp[2]) / (nLength * upLength);
    return std::asin(std::clamp(out, -1.0, 1.0)) * 180.0 / kPi;
}

double horizonRow(double elevationDeg, double viewAngleDeg, double height) {
    if (elevationDeg >= 90.0) {
        return -std::numeric_limits<double>::infinity();
    }
    return 0.5 * height *
           (1.0 - std::tan(radians(elevationDeg)) / std::tan(0.5 * radians(viewAngleDeg)));
}

CameraPose presetPose(ViewPreset preset, double viewX, double viewZ, double distance,
                      double windDirection) {
    const double wx = std::cos(windDirection);
    const double wz = std::sin(windDirection);
    // The horizontal direction the camera looks along, and its elevation.
    double fx = wx;
    double fz = wz;
    double elevation = kObliqueElevationDeg;
    switch (preset) {
    case ViewPreset::Top:
        elevation = 90.0;
        break;
    case ViewPreset::Oblique:
        break;
    case ViewPreset::Downwind:
        elevation = kDownwindElevationDeg;
        break;
    case ViewPreset::Across:
        // right = (-fz, fx) is the wind: the wind blows from the left of the view to its right.
        fx = wz;
        fz = -wx;
        elevation = kAcrossElevationDeg;
        break;
    }
    CameraPose pose;
    pose.focal = {viewX, 0.0, viewZ};
    if (preset == ViewPreset::Top) {
        // North (-z) up, like a map: +x (east) right, +z (south) down, so directions turn
        // clockwise on screen as on the dial and the Directions chart (docs/directions.md).
        pose.position = {viewX, distance, viewZ};
        pose.viewUp = {0.0, 0.0, -1.0};
        return pose;
    }
    const double across = distance * std::cos(radians(elevation));
    pose.position = {viewX - across * fx, distance * std::sin(radians(elevation)),
                     viewZ - across * fz};
    return pose;
}

} // namespace seastate::app
