// The grid and thread options of `seastate run` (--cells, --levels, --spacing, --fixed-grid,
// --threads, --split): the scenario's grid overridden and checked through the scenario's own
// limits.
#pragma once

#include <seastate/core/session/Scenario.h>
#include <seastate/core/session/SeaSession.h>

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace seastate::app {

struct RunGridOptions {
    std::optional<int> cells;      ///< M; none = the scenario's grid.cells
    std::optional<int> levels;     ///< L; none = the scenario's grid.levels
    std::optional<double> spacing; ///< (m), 0 = automatic; none = the scenario's grid.spacing
    bool fixedGrid = false;        ///< the grid stays at the initial viewpoint
    std::optional<int> threads;    ///< threads per process; none = the defaults
    std::string split = "time";    ///< how MPI ranks share a run: "time" or "space"
};

/// Adds the options to `command`, storing into `options` (which must outlive it).
void addRunGridOptions(CLI::App& command, RunGridOptions& options);

/// The scenario with the grid options applied, validated again. Throws UsageError naming the
/// option (--cells, --levels, --spacing) whose value the scenario's limits refuse.
core::Scenario applyRunGridOptions(const RunGridOptions& options, core::Scenario scenario);

/// Session parameters for --threads (evaluator threads; the default when none) and --fixed-grid
/// (the automatic spacing does not follow the sea). Throws
/// UsageError for a count outside core::limits::kEvaluatorThreads or 0.
core::SessionParams runSessionParams(const RunGridOptions& options);

/// Writer threads of the export for --threads: none for 1 (each frame is compressed and written
/// on the thread that evaluated it, so the process uses one core), min(N, `most`) for N >= 2,
/// `most` without --threads. Expects a count runSessionParams accepts.
int runWriterThreads(const RunGridOptions& options, int most);

/// Whether --split space asks for a space-parallel run. Throws UsageError when it does without
/// --fixed-grid, or when `ranks` (the MPI world's size) is below 2.
bool spaceSplit(const RunGridOptions& options, int ranks);

/// Where --fixed-grid holds the viewpoint: the scenario's initial viewpoint (m).
core::ViewpointSettings::Position fixedGridCentre(const core::Scenario& scenario);

} // namespace seastate::app
