// The cost of an export before it starts (`seastate run --dry-run`, the GUI's export dialog):
// frames, size on disk and time from figures measured on this writer's files, and the grid's
// coverage of the longest waves of the run (core::gridCoverage; docs/export.md, "Estimates").
#pragma once

#include <seastate/core/common/ResourceEstimate.h>
#include <seastate/core/grid/GridCoverage.h>
#include <seastate/core/session/Scenario.h>
#include <seastate/vis/export/Compression.h>

#include <string>
#include <vector>

namespace seastate::vis {

/// What an export writes: how many frames over which simulated times, which point arrays, which
/// compression. The compression's default is the scenario default (OutputSettings).
struct ExportPlan {
    long long frames = 0;   ///< frames to write, >= 0
    double firstTime = 0.0; ///< simulated time of the first frame (s), >= 0
    double lastTime = 0.0;  ///< simulated time of the last frame (s), >= firstTime
    std::vector<std::string> arrays = core::defaultOutputArrays(); ///< core::knownOutputArrays()
    Compression compression = core::OutputSettings{}.compression;
    /// Whether an automatic spacing follows the sea (core::SessionParams::gridFollowsSea): the grid
    /// is then judged at each wind with the spacing chosen for it.
    bool gridFollowsSea = true;
};

/// The cost of an export before it starts (`seastate run --dry-run`, the GUI's export dialog) and
/// whether its grid is large enough for the sea it will show.
struct ExportEstimate {
    core::ResourceEstimate resources; ///< memory and per-frame work (core::estimateResources)
    long long frames = 0;
    double bytesPerFrame = 0.0;   ///< on disk: the surface file, the component file and table rows
    double diskBytes = 0.0;       ///< the whole folder (bytes)
    double secondsPerFrame = 0.0; ///< wall-clock time per frame on the reference machine (s)
    double seconds = 0.0;         ///< of the whole export (s)
    /// The grid's side against the longest peak wavelength from t = 0 to the last frame.
    core::GridCoverage coverage;
};

/// On-disk bytes per grid vertex of a surface file (inline binary: base64 of the compressed
/// blocks), measured per compression (docs/export.md, "Estimates"): its geometry (a Float32
/// position and two triangles of Int32 connectivity and offsets, 44 raw bytes) and each value of a
/// point array (a Float32, 4 raw bytes; Displacement has 3 values, Height 1, ...).
struct SurfaceDiskBytes {
    double geometry = 0.0; ///< (bytes per vertex)
    double perValue = 0.0; ///< (bytes per vertex and array value)
};
SurfaceDiskBytes surfaceDiskBytes(Compression compression);
/// Measured bytes per live component per frame: its row of the component file (compressed as the
/// surface) and of components.csv (plain text).
double componentBytesPerFrame(Compression compression);
/// Bytes per frame of the two .pvd indexes, and per frequency of spectrum.csv (text rows).
inline constexpr double kIndexBytesPerFrame = 200.0;
inline constexpr double kSpectrumBytesPerFrequency = 40.0;

/// Wall-clock seconds per grid vertex and frame of writing a surface file with this compression
/// (measured, docs/export.md "Estimates"). This and the times below are machine-dependent: they
/// were measured on 2 cores (x86-64-v3 build) that other builds kept busy, so an idle machine of
/// the kind is faster.
double writeSecondsPerPoint(Compression compression);
/// Seconds per grid vertex and component of evaluating a frame (all fields, 2 threads).
inline constexpr double kEvaluateSecondsPerPointComponent = 5.0e-10;
/// Seconds per frame whatever the grid: the component file, the tables, the indexes.
inline constexpr double kFrameSeconds = 0.025;
/// Seconds of a run's start (scenario, session, folder, threads).
inline constexpr double kRunStartSeconds = 0.4;

/// Estimates an export of `scenario` on the grid `grid` (which replaces the scenario's own, so
/// that a caller can try other grid settings) for `plan`. Values must be in range (after the
/// scenario's validation); throws std::invalid_argument for a negative frame count or times out
/// of order.
ExportEstimate estimateExport(const core::Scenario& scenario, const core::GridSettings& grid,
                              const ExportPlan& plan);

} // namespace seastate::vis
