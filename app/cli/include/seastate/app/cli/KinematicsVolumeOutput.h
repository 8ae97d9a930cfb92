// `seastate kinematics --volume DIR`: the water column under a fixed grid as a ParaView series
// (vis::VolumeSeriesWriter), its options read and checked before anything is written.
#pragma once

#include <seastate/core/common/Compression.h>
#include <seastate/core/evaluation/Kinematics.h>
#include <seastate/core/spectra/SeaParams.h>

#include <string>

namespace seastate::app {

/// The volume options as the command line gives them.
struct VolumeCliOptions {
    std::string out;                 ///< --volume DIR
    std::string area;                ///< --area X0,Z0,LX,LZ (m); empty = -50,-50,100,100
    std::string cells;               ///< --cells NX,NY,NZ; empty = 20,10,20
    std::string depth;               ///< --volume-depth D (m); empty = the default
    std::string compression = "lz4"; ///< --compression
    bool force = false;              ///< --force
};

/// Writes the series for the sea `sea` with `kinematics` from t0 over `duration` every dt (s).
/// Throws UsageError (exit 2, nothing written) for bad options, a grid beyond the limits or a
/// folder that is not SeaState's to write; vis::WriteError when a file cannot be written.
void writeKinematicsVolume(const VolumeCliOptions& options, const core::SeaParams& sea,
                           const core::KinematicsParams& kinematics, double t0, double duration,
                           double dt);

} // namespace seastate::app
