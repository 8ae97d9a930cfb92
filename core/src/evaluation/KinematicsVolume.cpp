// The kinematics volume frame: Kinematics::atPoint on columns that end at the linear elevation.
#include <seastate/core/common/Limits.h>
#include <seastate/core/evaluation/KinematicsVolume.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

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

namespace {

/// The frame of columns at `horizontal(i, k)` (x, z), `cellsY` cells from -depth to eta.
template <typename Horizontal>
VolumeFrame sampleColumns(const Kinematics& kinematics, int pointsX, int pointsZ, int cellsY,
                          double depth, double t, Horizontal horizontal) {
    if (!std::isfinite(t)) {
        throw std::invalid_argument("volume time t must be finite (s)");
    }
    VolumeFrame f;
    f.pointsX = pointsX;
    f.pointsY = cellsY + 1;
    f.pointsZ = pointsZ;
    const auto n = static_cast<std::size_t>(pointsX) * f.pointsY * pointsZ;
    f.positions.resize(3 * n);
    f.velocity.resize(3 * n);
    f.acceleration.resize(3 * n);
    f.pressure.resize(n);
    f.elevation.resize(static_cast<std::size_t>(f.pointsX) * f.pointsZ);
    for (int k = 0; k < f.pointsZ; ++k) {
        for (int i = 0; i < f.pointsX; ++i) {
            const auto [x, z] = horizontal(i, k);
            const double eta = kinematics.atPoint(x, -depth, z, t).elevation;
            f.elevation[static_cast<std::size_t>(k) * f.pointsX + i] = eta;
            const double top = std::max(eta, -depth);
            for (int j = 0; j < f.pointsY; ++j) {
                // The top point is eta exactly (wet), not a rounded sum.
                const double y = j == cellsY ? top : -depth + (top + depth) * j / cellsY;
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

} // namespace

VolumeFrame sampleVolume(const Kinematics& kinematics, const VolumeGrid& grid, double t) {
    grid.validate(kinematics.params().depth);
    return sampleColumns(kinematics, grid.cellsX + 1, grid.cellsZ + 1, grid.cellsY, grid.depth, t,
                         [&grid](int i, int k) {
                             return std::pair<double, double>{
                                 grid.x0 + grid.lengthX * i / grid.cellsX,
                                 grid.z0 + grid.lengthZ * k / grid.cellsZ};
                         });
}

VolumeFrame sampleSection(const Kinematics& kinematics, const SectionLine& line, double t) {
    if (!std::isfinite(line.direction)) {
        throw std::invalid_argument("section direction must be finite (rad)");
    }
    // The section's checks are a volume's with one column across.
    VolumeGrid grid;
    grid.x0 = line.centreX;
    grid.z0 = line.centreZ;
    grid.lengthX = line.length;
    grid.lengthZ = line.length;
    grid.depth = line.depth;
    grid.cellsX = line.cellsAlong;
    grid.cellsY = line.cellsDown;
    grid.cellsZ = 1;
    grid.validate(kinematics.params().depth);
    const double cx = std::cos(line.direction);
    const double cz = std::sin(line.direction);
    return sampleColumns(
        kinematics, line.cellsAlong + 1, 1, line.cellsDown, line.depth, t, [&](int i, int /*k*/) {
            const double s = line.length * (static_cast<double>(i) / line.cellsAlong - 0.5);
            return std::pair<double, double>{line.centreX + s * cx, line.centreZ + s * cz};
        });
}

} // namespace seastate::core
