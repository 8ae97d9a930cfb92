// The kinematics volume series for ParaView: a folder with volume.pvd and one structured grid
// (.vts, inline binary like the surface export) per frame, the water column under a fixed grid
// with its velocity, acceleration and dynamic pressure (docs/export.md, "The kinematics volume
// series").
#pragma once

#include <seastate/core/evaluation/KinematicsVolume.h>
#include <seastate/vis/export/Compression.h>

#include <cstddef>
#include <memory>
#include <string>

namespace seastate::vis {

/// Where and how to write the series.
struct VolumeSeriesOptions {
    std::string directory;                      ///< output folder; created when missing
    Compression compression = Compression::Lz4; ///< of the .vts data blocks
    int compressionLevel = 1;                   ///< 1 (fastest) to 9 (smallest)
    bool force = false;  ///< accept a non-empty folder; the volume series files in it are replaced
    bool durable = true; ///< fsync each file before renaming it
};

/// The file name of frame `index`: "volume_000012.vts".
std::string volumeFrameName(std::size_t index);

/// Checks the folder as VolumeSeriesWriter's constructor does, without touching anything: throws
/// NotAFolder, DirectoryNotEmpty (files in it and no force), ForeignFile (an entry with a series
/// name that is not a regular file) or WriteError (ExportWriter.h).
void checkVolumeFolder(const VolumeSeriesOptions& options);

/// Writes frames in order, with the folder safety of the surface export (ExportWriter): the
/// folder is opened once, every file is created in it exclusively under a temporary name and
/// renamed when complete, volume.pvd lists every complete frame after each one, and with force
/// only regular files with the series' names (volume.pvd, volume_NNNNNN.vts and their
/// temporaries) are removed, after the empty index has replaced the old one.
class VolumeSeriesWriter {
public:
    /// Prepares the folder and writes an empty index. Throws as checkVolumeFolder, and WriteError.
    explicit VolumeSeriesWriter(const VolumeSeriesOptions& options);
    ~VolumeSeriesWriter();
    VolumeSeriesWriter(const VolumeSeriesWriter&) = delete;
    VolumeSeriesWriter& operator=(const VolumeSeriesWriter&) = delete;

    /// Writes frame `frameCount()` at time t (s): its .vts (points; point arrays Velocity and
    /// Acceleration (vec3), DynamicPressure; field data Time), then the index. Throws WriteError;
    /// the series then lists what it listed before.
    void writeFrame(double time, const core::VolumeFrame& frame);
    std::size_t frameCount() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace seastate::vis
