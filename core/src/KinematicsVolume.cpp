// The kinematics volume frame: Kinematics::atPoint on columns that end at the linear elevation.
#include <seastate/core/KinematicsVolume.h>
#include <seastate/core/Limits.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace seastate::core {

long long VolumeGrid::points() const {
    return (static_cast<long long>(cellsX) + 1) * (static_cast<long long>(cellsY) + 1) *
           (static_cast<long long>(cellsZ) + 1);
}

void VolumeGrid::validate(double seaDepth) const {
    constexpr double kFar = 1.0e9;
    if (!std::isfinite(x0) || !std::isfinite(z0) || std::abs(x0) > kFar || std::abs(z0) > kFar) {
        throw std::invalid_argument("volume corner x0, z0 must be finite numbers in [-1e9, 1e9] m");
    }
    if (!(lengthX > 0.0 && lengthX <= kFar) || !(lengthZ > 0.0 && lengthZ <= kFar)) {
        throw std::invalid_argument("volume lengths must be in (0, 1e9] m");
    }
    if (!(depth > 0.0) || !std::isfinite(depth) || depth > seaDepth) {
        throw std::invalid_argument("volume depth must be a finite number > 0 m and at most the "
                                    "sea's depth");
    }
    for (const int cells : {cellsX, cellsY, cellsZ}) {
        if (!limits::kVolumeCells.contains(cells)) {
            throw std::invalid_argument("volume cells must be whole numbers in " +
                                        limits::toString(limits::kVolumeCells));
        }
    }
    if (points() > limits::kMaxVolumePoints) {
        throw std::invalid_argument("the volume grid has " + std::to_string(points()) +
                                    " points; at most " + std::to_string(limits::kMaxVolumePoints) +
                                    " are allowed");
    }
}

VolumeFrame sampleVolume(const Kinematics& kinematics, const VolumeGrid& grid, double t) {
    grid.validate(kinematics.params().depth);
    if (!std::isfinite(t)) {
        throw std::invalid_argument("volume time t must be finite (s)");
    }
    VolumeFrame f;
    f.pointsX = grid.cellsX + 1;
    f.pointsY = grid.cellsY + 1;
    f.pointsZ = grid.cellsZ + 1;
    const auto n = static_cast<std::size_t>(grid.points());
    f.positions.resize(3 * n);
    f.velocity.resize(3 * n);
    f.acceleration.resize(3 * n);
    f.pressure.resize(n);
    f.elevation.resize(static_cast<std::size_t>(f.pointsX) * f.pointsZ);
    for (int k = 0; k < f.pointsZ; ++k) {
        const double z = grid.z0 + grid.lengthZ * k / grid.cellsZ;
        for (int i = 0; i < f.pointsX; ++i) {
            const double x = grid.x0 + grid.lengthX * i / grid.cellsX;
            const double eta = kinematics.atPoint(x, -grid.depth, z, t).elevation;
            f.elevation[static_cast<std::size_t>(k) * f.pointsX + i] = eta;
            const double top = std::max(eta, -grid.depth);
            for (int j = 0; j < f.pointsY; ++j) {
                // The top point is eta exactly (wet), not a rounded sum.
                const double y =
                    j == grid.cellsY ? top : -grid.depth + (top + grid.depth) * j / grid.cellsY;
                const KinematicsSample s = kinematics.atPoint(x, y, z, t);
                const std::size_t p = (static_cast<std::size_t>(k) * f.pointsY + j) * f.pointsX + i;
                for (int c = 0; c < 3; ++c) {
                    f.positions[3 * p + c] = s.position[c];
                    f.velocity[3 * p + c] = s.velocity[c];
                    f.acceleration[3 * p + c] = s.acceleration[c];
                }
                f.pressure[p] = s.dynamicPressure;
            }
        }
    }
    return f;
}

} // namespace seastate::core
