// The water column under a fixed horizontal grid, sampled with core::Kinematics: the frames of the
// kinematics volume series for ParaView (docs/export.md, "The kinematics volume series").
#pragma once

#include <seastate/core/evaluation/Kinematics.h>

#include <vector>

namespace seastate::core {

/// A fixed horizontal rectangle and the column of water under it: plain values, checked by
/// validate().
struct VolumeGrid {
    double x0 = -50.0;      ///< corner x (m)
    double z0 = -50.0;      ///< corner z (m)
    double lengthX = 100.0; ///< along x (m), > 0
    double lengthZ = 100.0; ///< along z (m), > 0
    /// How far below the mean level the column reaches (m), > 0 and at most the sea's depth.
    double depth = 20.0;
    int cellsX = 20; ///< cells along x, in limits::kVolumeCells
    int cellsY = 10; ///< cells up the column, in limits::kVolumeCells
    int cellsZ = 20; ///< cells along z, in limits::kVolumeCells

    /// (cellsX + 1) (cellsY + 1) (cellsZ + 1).
    long long points() const;
    /// Throws std::invalid_argument naming the first field out of range: a non-finite corner or
    /// one beyond 1e9 m, a length not in (0, 1e9], depth not in (0, seaDepth] (finite), cells
    /// outside limits::kVolumeCells, more than limits::kMaxVolumePoints points.
    void validate(double seaDepth) const;
};

/// One frame: the points of a structured grid, x fastest, then y (up the column), then z, each
/// column from -depth up to the local linear elevation eta(x, z, t) (the Eulerian surface),
/// evenly spaced, its top point at eta exactly; and the fields there.
struct VolumeFrame {
    int pointsX = 0, pointsY = 0, pointsZ = 0;
    std::vector<double> positions;    ///< 3 per point (m)
    std::vector<double> velocity;     ///< 3 per point (m/s)
    std::vector<double> acceleration; ///< 3 per point (m/s^2)
    std::vector<double> pressure;     ///< dynamic pressure per point (Pa)
    std::vector<double> elevation;    ///< eta per column, x fastest (m)
};

/// A vertical section: a horizontal line through a centre and the water under it.
struct SectionLine {
    double centreX = 0.0;   ///< (m)
    double centreZ = 0.0;   ///< (m)
    double direction = 0.0; ///< of the line, from +x toward +z (rad), finite
    double length = 200.0;  ///< (m), in (0, 1e9]
    double depth = 30.0;    ///< below the mean level (m), > 0 and at most the sea's depth
    int cellsAlong = 60;    ///< in limits::kVolumeCells
    int cellsDown = 15;     ///< in limits::kVolumeCells
};

/// The section as a frame with pointsZ = 1: point (i, j) at s_i = -length/2 + length i / cellsAlong
/// along the line from the centre, y_j from -depth up to the linear elevation there as in
/// sampleVolume. Throws std::invalid_argument naming the field out of range, or for a non-finite
/// t.
VolumeFrame sampleSection(const Kinematics& kinematics, const SectionLine& line, double t);

/// Samples `kinematics` (Eulerian: atPoint, with its Wheeler option) on `grid` at time t (s). A
/// column whose trough reaches below -depth is held at -depth (its points then dry, values 0).
/// Throws std::invalid_argument as VolumeGrid::validate (against the kinematics' depth) and for a
/// non-finite t.
VolumeFrame sampleVolume(const Kinematics& kinematics, const VolumeGrid& grid, double t);

} // namespace seastate::core
