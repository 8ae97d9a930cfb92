// What a scenario will cost before it runs: memory and per-frame work estimated from the grid size
// and an upper bound of the component count, and the caps (docs/limits.md) that refuse a scenario
// up front instead of letting it exhaust memory or stall for minutes per frame.
#pragma once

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

} // namespace seastate::core
