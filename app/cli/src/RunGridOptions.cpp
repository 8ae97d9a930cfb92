// `seastate run`'s grid options, checked by core::Scenario::validate like a scenario file's grid.
#include <seastate/app/cli/RunGridOptions.h>
#include <seastate/app/cli/UsageError.h>
#include <seastate/core/common/Limits.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <string>

namespace seastate::app {
namespace {

/// The option that set a scenario key path of the grid.
std::string optionFor(const std::string& keyPath) {
    if (keyPath == "grid.cells") {
        return "--cells";
    }
    if (keyPath == "grid.levels") {
        return "--levels";
    }
    if (keyPath == "grid.spacing") {
        return "--spacing";
    }
    return "--cells/--levels";
}

} // namespace

void addRunGridOptions(CLI::App& command, RunGridOptions& options) {
    command.add_option("--cells", options.cells,
                       "Cells along each side of a grid level (even, in " +
                           core::limits::toString(core::limits::kGridCells) +
                           "); default: the scenario's grid.cells");
    command.add_option("--levels", options.levels,
                       "Grid levels, each twice as coarse as the one inside it (in " +
                           core::limits::toString(core::limits::kGridLevels) +
                           "); default: the scenario's grid.levels");
    command.add_option("--spacing", options.spacing,
                       "Finest grid spacing (m), 0 = automatic; default: the scenario's "
                       "grid.spacing");
    command.add_flag("--fixed-grid", options.fixedGrid,
                     "Keep the grid where the scenario's viewpoint starts instead of following "
                     "its path, and keep one automatic spacing (fine enough for every wind) "
                     "instead of following the sea, so that probes of the series stay in place");
    command.add_option("--threads", options.threads,
                       "Threads per process (>= 1): 1 = one thread that evaluates, compresses "
                       "and writes each frame in turn (one MPI rank per core); N >= 2 = N "
                       "evaluator threads and 2 writer threads; default: one evaluator thread "
                       "per core and two writers");
    command
        .add_option("--split", options.split,
                    "Under mpirun: how the ranks share the run: time (each rank writes whole "
                    "frames, default) or space (each rank writes a row tile of every frame, "
                    "surface_NNNNNN.pvtp; needs --fixed-grid)")
        ->check(CLI::IsMember({"time", "space"}));
}

core::Scenario applyRunGridOptions(const RunGridOptions& options, core::Scenario scenario) {
    if (!options.cells && !options.levels && !options.spacing) {
        return scenario;
    }
    scenario.grid.cells = options.cells.value_or(scenario.grid.cells);
    scenario.grid.levels = options.levels.value_or(scenario.grid.levels);
    scenario.grid.spacing = options.spacing.value_or(scenario.grid.spacing);
    try {
        scenario.validate();
    } catch (const core::ScenarioValueError& error) {
        if (error.keyPath().rfind("grid", 0) != 0) {
            throw; // not the grid: the scenario file's own error
        }
        throw UsageError(optionFor(error.keyPath()) + ": expected " + error.expected() +
                         ", found " + error.found());
    }
    return scenario;
}

core::SessionParams runSessionParams(const RunGridOptions& options) {
    core::SessionParams params;
    // A grid held in place keeps its vertices too: one spacing for the whole run.
    params.gridFollowsSea = !options.fixedGrid;
    if (options.threads) {
        const int threads = *options.threads;
        if (threads < 1 || !core::limits::kEvaluatorThreads.contains(threads)) {
            throw UsageError("--threads must be an integer in [1, " +
                             std::to_string(core::limits::kEvaluatorThreads.hi) + "] (got " +
                             std::to_string(threads) + ")");
        }
        params.evaluator.threads = threads;
    }
    return params;
}

int runWriterThreads(const RunGridOptions& options, int most) {
    if (!options.threads) {
        return most;
    }
    return *options.threads == 1 ? 0 : std::min(*options.threads, most);
}

bool spaceSplit(const RunGridOptions& options, int ranks) {
    if (options.split != "space") {
        return false;
    }
    if (!options.fixedGrid) {
        throw UsageError("--split space needs --fixed-grid (the tiles of a grid that follows the "
                         "viewpoint would move)");
    }
    if (ranks < 2) {
        throw UsageError("--split space needs 2 or more MPI ranks (mpirun -np N seastate run ...)");
    }
    return true;
}

core::ViewpointSettings::Position fixedGridCentre(const core::Scenario& scenario) {
    return {scenario.viewpoint.startX, scenario.viewpoint.startZ};
}

} // namespace seastate::app
