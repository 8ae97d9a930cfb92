// The viewpoint moves and camera distances of the GUI.
#include "CameraMath.h"

#include <seastate/core/ViewGrid.h>

#include <algorithm>
#include <cmath>

namespace seastate::app {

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

double resetDistance(const core::ViewGrid& grid) {
    const double distance =
        0.5 * (grid.maxX() - grid.minX()) / std::pow(2.0, grid.params().levels - 1);
    return std::max(distance, 10.0);
}

double viewpointStep(const core::ViewGrid& grid) {
    return 8.0 * grid.spacing();
}

} // namespace seastate::app
