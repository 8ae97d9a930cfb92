// Camera geometry of the GUI's keyboard and reset: plain functions of positions (m), no VTK or Qt.
#pragma once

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

/// The camera distance (m) after a reset: about half the finest level's width, close enough to
/// see the short waves, and at least 10 m.
double resetDistance(const core::ViewGrid& grid);

/// The step of one viewpoint key press (m): 8 of the grid's finest spacings.
double viewpointStep(const core::ViewGrid& grid);

} // namespace seastate::app
