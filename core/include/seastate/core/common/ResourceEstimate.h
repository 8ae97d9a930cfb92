// What a scenario will cost before it runs: memory and per-frame work estimated from the grid size
// and an upper bound of the component count, and the caps (docs/limits.md) that refuse a scenario
// up front instead of letting it exhaust memory or stall for minutes per frame.
#pragma once

#include <seastate/core/common/Compression.h>
#include <seastate/core/session/Scenario.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace seastate::core {

/// Estimates of one run of a scenario (the CLI's `run` and the GUI hold the same data).
struct ResourceEstimate {
    double gridPoints = 0.0;       ///< vertices of the view grid, V = (M+1)^2 + (L-1)(3M^2/4 + M)
    double components = 0.0;       ///< upper bound of the live components during the schedule
    double bytes = 0.0;            ///< peak memory (bytes): grid, two frame buffers, evaluator
    double pointEvaluations = 0.0; ///< component-point evaluations per frame, V * components
    double measuredBytes = 0.0;    ///< of `bytes`: reading the measured records (bytes)
};

/// The caps. The defaults are what docs/limits.md documents.
struct ResourceLimits {
    double maxBytes = 2.0e9;             ///< (bytes)
    double maxPointEvaluations = 2.0e10; ///< per frame, about a second on 2 cores
};

/// An estimate above a cap. what() says the estimate, what it comes from and the cap.
class ResourceLimitError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// Memory bytes per grid vertex whatever the arrays: the grid's rest positions, fade and triangle
/// indices, the three frame buffers of `seastate run` (two being written while one is evaluated),
/// each with VTK points and cells, the evaluator's output fields, and what VTK's writers hold
/// while they serialise a frame. Fitted to measured peak RSS (docs/limits.md) and checked by
/// tests/cli/MemoryEstimateTest.cpp to within 20 %.
inline constexpr double kBytesPerGridPoint = 390.0;
/// Bytes per grid vertex per value of an exported point array (Displacement and Normals hold 3
/// values, Height 1, ...): the three frame buffers and the writers' copies.
inline constexpr double kBytesPerArrayValue = 7.5;
/// Peak bytes per byte of measured-spectrum text (decompressed) while the application reads it:
/// the text and every record of the file parsed. Measured: 60 MiB of NDBC historical text peaks
/// at 345 MB, of real-time text at 261 MB (5.5 and 4.1 per byte); 6 covers both.
inline constexpr double kBytesPerMeasuredTextByte = 6.0;
/// Bytes per component and grid row: the evaluator's cos/sin tables (2 floats) over every level.
inline constexpr double kBytesPerComponentRow = 8.0;
/// What any run holds besides the above: libraries, the component pool, tables (bytes).
inline constexpr double kBaseBytes = 40.0e6;

/// Values per vertex of the named point arrays (knownOutputArrays()): 3 for Displacement, Normals
/// and RestPosition, 1 for Height, HorizontalDisplacement and Jacobian.
int arrayValuesPerPoint(const std::vector<std::string>& arrays);

/// The estimate for a scenario whose values are in range (call after the range checks), writing
/// the scenario's output arrays.
ResourceEstimate estimateResources(const Scenario& scenario);

/// Throws ResourceLimitError when an estimate exceeds a cap, with a message like
/// "needs an estimated 6.9 GB of memory (a 4096-cell, 16-level grid: 2.1e+08 points, up to 768
/// components); the cap is 2 GB (docs/limits.md)".
void checkResourceLimits(const ResourceEstimate& estimate, const ResourceLimits& limits = {});

/// What an export writes: how many frames over which simulated times, which point arrays, which
/// compression. The compression's default is the scenario default (OutputSettings).
struct ExportPlan {
    long long frames = 0;   ///< frames to write, >= 0
    double firstTime = 0.0; ///< simulated time of the first frame (s), >= 0
    double lastTime = 0.0;  ///< simulated time of the last frame (s), >= firstTime
    std::vector<std::string> arrays = defaultOutputArrays(); ///< names from knownOutputArrays()
    Compression compression = OutputSettings{}.compression;
    /// Whether an automatic spacing follows the sea (SessionParams::gridFollowsSea): the grid is
    /// then judged at each wind with the spacing chosen for it.
    bool gridFollowsSea = true;
};

/// The cost of an export before it starts (`seastate run --dry-run`, the GUI's export dialog) and
/// whether its grid is large enough for the sea it will show.
struct ExportEstimate {
    ResourceEstimate resources; ///< memory and per-frame work (estimateResources for the grid)
    long long frames = 0;
    double bytesPerFrame = 0.0;   ///< on disk: the surface file, the component file and table rows
    double diskBytes = 0.0;       ///< the whole folder (bytes)
    double secondsPerFrame = 0.0; ///< wall-clock time per frame on the reference machine (s)
    double seconds = 0.0;         ///< of the whole export (s)
    /// Side of the grid's outermost level (m); for a grid that follows the sea, its side at the
    /// wind of peakWavelength (seaSpacing for that wind's steady sea).
    double gridSide = 0.0;
    /// The longest peak wavelength (m) of the winds from t = 0 to the last frame (0 for a calm
    /// sea throughout), and the time (s) of the wind that gives it.
    double peakWavelength = 0.0;
    double peakWavelengthTime = 0.0;
    /// Whether the grid covers less than two peak wavelengths at some time of the export.
    bool gridTooSmall() const { return gridSide < 2.0 * peakWavelength; }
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
ExportEstimate estimateExport(const Scenario& scenario, const GridSettings& grid,
                              const ExportPlan& plan);

} // namespace seastate::core
