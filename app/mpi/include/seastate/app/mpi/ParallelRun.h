// `seastate run` over MPI. Time-parallel: every rank steps its own session from t = 0 and writes
// the frame files of its share of the frames (frame i belongs to rank i mod N); rank 0 lists
// every frame in the indexes and writes the tables, so the folder is the very series a serial
// run writes, with its promises. Space-parallel: every rank writes its row piece of every frame
// and rank 0 lists the frames' .pvtp files (docs/export.md, "Parallel runs with MPI").
#pragma once

#include <seastate/app/mpi/MpiWorld.h>
#include <seastate/app/run/SeaRun.h>
#include <seastate/core/session/Scenario.h>
#include <seastate/core/session/SeaSession.h>
#include <seastate/vis/export/ExportWriter.h>
#include <seastate/vis/export/ParallelExport.h>

#include <functional>
#include <memory>
#include <optional>

namespace seastate::app::mpi {

/// How the ranks share the work.
enum class Split {
    Time,  ///< frame i is rank i mod N's, whole
    Space, ///< every rank writes row piece `rank` of every frame (a fixed grid; a .pvtp each)
};

/// Everything a run needs, checked on every rank before the folder is touched.
struct ParallelJob {
    Split split = Split::Time; ///< with Space, options.surfacePieces is the number of ranks
    core::Scenario scenario;
    FrameClock clock;
    long long frames = 0;
    unsigned arrays = 0;
    vis::ExportOptions options;
    core::SessionParams params;
    /// Where --fixed-grid holds the viewpoint (m); none = the grid follows the scenario's path.
    std::optional<core::ViewpointSettings::Position> fixedViewpoint;
};

/// What rank 0 saw of a parallel run, for its closing lines.
struct ParallelOutcome {
    vis::ExportResult result;
    const vis::ExportWriter* writer = nullptr; ///< rank 0's series
    double simulated = 0.0;                    ///< time of the last listed frame (s)
    int stopSignal = 0;                        ///< the signal that stopped a rank, or 0
};

/// Hooks of the command line into a parallel run.
struct ParallelHooks {
    /// This rank's stop request (a signal), and the signal.
    std::function<bool()> stopRequested;
    std::function<int()> stopSignal;
    /// Rank 0's progress.
    vis::ParallelExport::ProgressCallback progress;
    /// Rank 0 reports the outcome (summary, error) and returns the exit status every rank ends
    /// with.
    std::function<int(const ParallelOutcome&)> report;
};

/// Frames a rank may have written that rank 0 has not yet listed: the back-pressure that keeps
/// the indexes within a few frames of the files on disk, as in a serial run.
inline constexpr int kFramesAhead = 2;

/// The rank that writes frame `index` of a run on `ranks` ranks.
inline int frameOwner(long long index, int ranks) {
    return static_cast<int>(index % ranks);
}

/// Runs `job` on every rank of `world` (every rank calls it with the same job); rank 0 passes
/// the export it opened (the folder prepared), the others null. Returns the exit status of the
/// run, the same on every rank; a rank that cannot open the folder prints why and every rank
/// returns 1. A rank that meets an unexpected error ends every rank (World::abort).
int runParallel(const World& world, const ParallelJob& job, vis::ParallelExport* exporter,
                const ParallelHooks& hooks);

} // namespace seastate::app::mpi
