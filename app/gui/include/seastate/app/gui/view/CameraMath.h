// Camera geometry of the GUI: viewpoint moves, the framing of the sea, view presets, the camera's
// limits and the scale bar's length. Plain functions of positions (m) and angles, no VTK or Qt.
#pragma once

#include <array>

namespace seastate::core {
class ViewGrid;
}

namespace seastate::app {

/// A horizontal move on the sea plane (m).
struct PlaneStep {
    double dx = 0.0;
    double dz = 0.0;
};

/// The viewpoint move of `forward` and `right` steps of `step` (m), forward being the camera's
/// view direction (from `position` to `focal`, (x, y, z) in m) projected on the xz plane, right =
/// forward x up = (-fz, fx) (y up). A camera looking straight down moves along +x.
PlaneStep viewpointMove(const double position[3], const double focal[3], double forward,
                        double right, double step);

/// The step of one viewpoint key press (m): 8 of the grid's finest spacings.
double viewpointStep(const core::ViewGrid& grid);

/// A camera: position and focal point (x, y, z) in m, y up, and its view-up vector.
struct CameraPose {
    std::array<double, 3> position{};
    std::array<double, 3> focal{};
    std::array<double, 3> viewUp{0.0, 1.0, 0.0};
};

/// The views of the View menu. Oblique is the default view.
enum class ViewPreset {
    Top,      ///< straight down, north (-z) up: +x (east) right, +z (south) down, as on a map
    Oblique,  ///< kObliqueElevationDeg down, from upwind: the waves run away from the viewer
    Downwind, ///< low (kDownwindElevationDeg), from upwind, looking downwind toward the horizon
    Across,   ///< kAcrossElevationDeg down, looking across the wind, which blows left to right
};

constexpr double kObliqueElevationDeg = 30.0;
constexpr double kDownwindElevationDeg = 12.0;
constexpr double kAcrossElevationDeg = 22.0;
/// Levels the view's grid has beyond the scenario's (core::SessionParams::horizonLevels): 4
/// make it 16 times as wide, so that from the farthest camera (cameraLimits) the grid's edge is
/// 8 camera distances away, where the fog (vis FarField) has turned it to the far sea's haze.
constexpr int kHorizonLevels = 4;
/// The 3D view's vertical view angle (deg).
constexpr double kViewAngleDeg = 40.0;
/// Peak wavelengths the default framing shows across the view's height at the focal point.
constexpr double kFramedWavelengths = 3.5;
/// A change of the peak wavelength by more than this factor since the last framing frames the
/// sea again.
constexpr double kReframeRatio = 2.0;

/// Where the camera may be: looking at a point of the mean surface (focal y = 0), from a distance
/// in [minDistance, maxDistance] (m), at least minHeight (m) above it.
struct CameraLimits {
    double minDistance = 1.0;
    double maxDistance = 1.0e4;
    double minHeight = 1.0;
};

/// The limits for a grid and a sea of significant wave height `hs` (m): distance from 4 finest
/// spacings to the size of the grid's detail levels (M d 2^(L-1), horizon levels left out), height
/// above the crests (hs) and at least 2 finest spacings and 1 m.
CameraLimits cameraLimits(const core::ViewGrid& grid, double hs);

/// `pose` moved into `limits`: the focal point goes down or up to the mean surface, keeping x and
/// z and the horizontal direction from it to the camera; the distance is clamped, and a camera
/// too low is raised along its circle of distance (or, when the distance is shorter than the
/// height it needs, put at that height).
CameraPose clampPose(const CameraPose& pose, const CameraLimits& limits);
/// Whether `pose` is inside `limits` (with a relative tolerance of 1e-9).
bool insideLimits(const CameraPose& pose, const CameraLimits& limits);

/// The distance (m) that frames kFramedWavelengths peak wavelengths (m) across the view's height
/// at the focal point; a calm sea (wavelength 0) is framed by a quarter of the grid's detail size.
/// Clamped to `limits`.
double framingDistance(double wavelength, const core::ViewGrid& grid, const CameraLimits& limits);

/// Whether a sea whose peak wavelength is `current` (m) needs framing again when the view was
/// framed for `framed` (m): their ratio is beyond kReframeRatio, or one of them is calm (0) and
/// the other not.
bool needsReframe(double framed, double current);

/// The lowest elevation (deg) of the camera above the sea plane, seen from the focal point: a
/// turntable orbit stops here, so the view never goes grazing.
constexpr double kMinElevationDeg = 5.0;
/// Degrees of orbit per pixel of drag.
constexpr double kOrbitDegPerPixel = 0.4;

/// The elevation (deg) of the camera above its focal point: 90 straight down, 0 level.
double elevationDeg(const CameraPose& pose);

/// `pose` with its view-up set for a turntable: in the vertical plane through the camera and the
/// focal point, perpendicular to the view (roll 0: the horizon is level). Looking straight down,
/// up is the horizontal direction of `pose`'s view-up (or +x when that is vertical).
CameraPose levelled(const CameraPose& pose);

/// A turntable orbit of `pose` about its focal point: the camera turns by dAzimuthDeg about the
/// vertical through the focal point (positive: counter-clockwise seen from above) and rises by
/// dElevationDeg, its elevation kept in [kMinElevationDeg, 90]; distance kept, roll 0.
CameraPose orbit(const CameraPose& pose, double dAzimuthDeg, double dElevationDeg);

/// Where the ray from `origin` along `direction` meets the sea plane y = 0 (m); false when it
/// does not (it rises or runs level).
bool seaPlaneHit(const double origin[3], const double direction[3], double hit[3]);

/// `pose` zoomed by `factor` (> 1 nearer) toward `target` (a point of the sea plane, m): camera
/// and focal point move along their lines to the target, so the target stays under the pointer,
/// the focal point on the sea and the view direction unchanged.
CameraPose zoomToward(const CameraPose& pose, const double target[3], double factor);

/// The camera's roll (deg): the angle of its view-up out of the vertical plane through the view
/// direction (0 for a level horizon). Looking straight down, 0.
double rollDeg(const CameraPose& pose);

/// The row (pixels from the top, a real number) of the horizon, the level direction, in a view
/// `height` pixels high with vertical view angle a = viewAngleDeg, for a level camera (roll 0)
/// looking down by e = elevationDeg: (height / 2) (1 - tan(e) / tan(a / 2)). Negative when the
/// horizon is above the view (e > a / 2); -infinity looking straight down.
double horizonRow(double elevationDeg, double viewAngleDeg, double height);

/// The camera of `preset` looking at the viewpoint (viewX, 0, viewZ) from `distance` (m), for a
/// wind blowing toward `windDirection` (rad, from +x toward +z).
CameraPose presetPose(ViewPreset preset, double viewX, double viewZ, double distance,
                      double windDirection);

} // namespace seastate::app
