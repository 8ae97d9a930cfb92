// `seastate run`: simulates a scenario and writes the ParaView export folder (docs/export.md).
// Evaluation of frame n+1 overlaps the writing of frame n; SIGINT, SIGTERM, SIGHUP and SIGQUIT stop
// after the frames being written (queued ones are dropped), leaving a valid series.
#include <seastate/app/cli/AddressSpace.h>
#include <seastate/app/cli/Commands.h>
#include <seastate/app/cli/FolderRefusals.h>
#include <seastate/app/cli/NameOption.h>
#include <seastate/app/cli/RunEstimate.h>
#include <seastate/app/cli/RunGridOptions.h>
#include <seastate/app/cli/TextOutput.h>
#include <seastate/app/cli/UsageError.h>
#include <seastate/app/measured/RecordSummary.h>
#include <seastate/app/mpi/MpiWorld.h>
#include <seastate/app/mpi/ParallelRun.h>
#include <seastate/app/run/SeaRun.h>
#include <seastate/app/run/SeaRunSource.h>
#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/common/Quoted.h>
#include <seastate/core/common/ResourceEstimate.h>
#include <seastate/vis/datasets/SurfaceArrays.h>
#include <seastate/vis/export/ExportWriter.h>
#include <seastate/vis/export/ParallelExport.h>
#include <seastate/vis/export/VtkThreads.h>

#include <array>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <unistd.h>

namespace seastate::app {
namespace {

struct RunOptions {
    std::string scenario;
    std::string out;
    std::optional<double> duration;  ///< (s); none = the scenario's output.duration
    std::optional<long long> frames; ///< none = from the duration
    std::optional<double> fps;       ///< (1/s); none = the scenario's output.fps
    std::optional<double> from;      ///< (s); frames from the first at or after it
    std::optional<double> to;        ///< (s); frames up to the last at or before it
    std::optional<long long> every;  ///< every n-th frame of the run's frame grid
    std::string arrays;              ///< empty = the scenario's output.arrays
    std::string compression;
    bool force = false;
    bool dryRun = false; ///< print the estimate and write nothing
    RunGridOptions grid; ///< --cells, --levels, --spacing, --fixed-grid, --threads
};

volatile std::sig_atomic_t g_stopSignal = 0; // the signal that asked the run to stop, or 0

extern "C" void requestStop(int signal) {
    g_stopSignal = signal;
}

/// The signals that stop a run cleanly, with their names for the closing message.
constexpr std::array<std::pair<int, const char*>, 4> kStopSignals{
    {{SIGINT, "SIGINT"}, {SIGTERM, "SIGTERM"}, {SIGHUP, "SIGHUP"}, {SIGQUIT, "SIGQUIT"}}};

const char* signalName(int signal) {
    for (const auto& [number, name] : kStopSignals) {
        if (number == signal) {
            return name;
        }
    }
    return "a signal";
}

/// Installs the stop handlers on the stop signals that are not ignored (and ignores SIGXFSZ, so a
/// file-size limit is a write error, not a kill) for the lifetime of the object, restoring the
/// previous ones afterwards.
class StopSignals {
public:
    StopSignals() {
        g_stopSignal = 0;
        struct sigaction action {};
        action.sa_handler = requestStop;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESTART; // interrupted writes resume instead of failing
        for (std::size_t i = 0; i < kStopSignals.size(); ++i) {
            // A signal ignored when SeaState started (nohup's SIGHUP, a shell's background
            // SIGINT) stays ignored: whoever started the run asked for that.
            sigaction(kStopSignals[i].first, nullptr, &m_old[i]);
            if (m_old[i].sa_handler != SIG_IGN) {
                sigaction(kStopSignals[i].first, &action, nullptr);
            }
        }
        struct sigaction ignore {};
        ignore.sa_handler = SIG_IGN;
        sigemptyset(&ignore.sa_mask);
        sigaction(SIGXFSZ, &ignore, &m_oldXfsz);
    }
    ~StopSignals() {
        for (std::size_t i = 0; i < kStopSignals.size(); ++i) {
            sigaction(kStopSignals[i].first, &m_old[i], nullptr);
        }
        sigaction(SIGXFSZ, &m_oldXfsz, nullptr);
    }
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

private:
    std::array<struct sigaction, kStopSignals.size()> m_old{};
    struct sigaction m_oldXfsz {};
};

bool stopRequested() {
    return g_stopSignal != 0;
}

/// "frame 12/601 [#####.....]  2% 18.3 fps ETA 0:31" on one rewritten stderr line.
class ProgressBar {
public:
    ProgressBar(long long total, bool enabled) : m_total(total), m_enabled(enabled) {}
    void show(long long done, double seconds) {
        if (!m_enabled || (seconds - m_lastShown < 0.1 && done < m_total)) {
            return;
        }
        m_lastShown = seconds;
        const double fraction = static_cast<double>(done) / static_cast<double>(m_total);
        const double rate = seconds > 0.0 ? static_cast<double>(done) / seconds : 0.0;
        const double eta = rate > 0.0 ? static_cast<double>(m_total - done) / rate : 0.0;
        constexpr int kWidth = 30;
        const int filled = static_cast<int>(fraction * kWidth);
        std::string bar(static_cast<std::size_t>(filled), '#');
        bar.resize(kWidth, '.');
        const auto etaSeconds = static_cast<long long>(std::lround(eta));
        std::fprintf(stderr, "\rframe %lld/%lld [%s] %3d%% %5.1f fps ETA %lld:%02lld ", done,
                     m_total, bar.c_str(), static_cast<int>(fraction * 100.0), rate,
                     etaSeconds / 60, etaSeconds % 60);
        std::fflush(stderr);
        m_drawn = true;
    }
    void end() {
        if (m_drawn) {
            std::fputc('\n', stderr);
            m_drawn = false;
        }
    }

private:
    long long m_total;
    bool m_enabled;
    bool m_drawn = false;
    double m_lastShown = -1.0;
};

/// Surface arrays from --arrays, else from the scenario's output.arrays.
unsigned selectArrays(const RunOptions& o, const core::Scenario& scenario) {
    try {
        if (!o.arrays.empty()) {
            return vis::parseSurfaceArrays(o.arrays);
        }
        std::string list;
        for (const std::string& name : scenario.output.arrays) {
            list += name + ",";
        }
        return list.empty() ? 0U : vis::parseSurfaceArrays(list);
    } catch (const std::invalid_argument& error) {
        throw UsageError(std::string("--arrays: ") + error.what());
    }
}

vis::Compression selectCompression(const RunOptions& o, const core::Scenario& scenario) {
    if (!o.compression.empty()) {
        return core::parseName<core::Compression>(o.compression);
    }
    return scenario.output.compression;
}

/// The frames a run writes: a clock on the grid t = n / fps and how many frames.
struct FrameWindow {
    FrameClock clock;
    long long frames = 0;
};

/// A time option (s) in the range of a wind schedule's times; throws UsageError naming it.
double requireTime(const char* option, double value) {
    if (!core::limits::kWindTime.contains(value)) {
        throw UsageError(std::string(option) + " must be a time in " +
                         core::limits::toString(core::limits::kWindTime) + " s (got " +
                         formatNumber(value) + ")");
    }
    return value;
}

/// Frame numbers of the grid from --from (the first at or after it), every --every, up to --to or
/// the duration (the last at or before it), or --frames of them (vis::exportFrameNumbers).
FrameWindow frameWindow(const RunOptions& o, double duration, double fps) {
    const std::string maxFrames =
        core::limits::bound(static_cast<double>(core::limits::kMaxRunFrames));
    FrameWindow window;
    window.clock.fps = fps;
    window.clock.every = o.every.value_or(1);
    if (window.clock.every < 1 || window.clock.every > core::limits::kMaxRunFrames) {
        throw UsageError("--every must be an integer in [1, " + maxFrames + "] (got " +
                         std::to_string(window.clock.every) + ")");
    }
    const double from = o.from.value_or(0.0);
    if (!core::limits::kRunFromTime.contains(from)) {
        throw UsageError(
            "--from must be a time in " + core::limits::toString(core::limits::kRunFromTime) +
            " s: the sea is simulated from t = 0 up to it before the first frame (got " +
            formatNumber(from) + ")");
    }
    // --frames counts from --from: no end to check then.
    const double end = o.frames ? from
                       : o.to   ? requireTime("--to", *o.to)
                                : requireTime("--duration", duration);
    const vis::FrameNumbers numbers = vis::exportFrameNumbers(from, end, fps);
    window.clock.first = static_cast<long long>(numbers.first); // at most 1e12: exact
    if (o.frames) {
        if (*o.frames < 1 || *o.frames > core::limits::kMaxRunFrames) {
            throw UsageError("--frames must be an integer in [1, " + maxFrames + "] (got " +
                             std::to_string(*o.frames) + ")");
        }
        window.frames = *o.frames;
        return window;
    }
    if (numbers.last < numbers.first) {
        throw UsageError("no frame between --from " + formatNumber(from) + " s and " +
                         (o.to ? "--to " : "the duration ") + formatNumber(end) + " s at " +
                         formatNumber(fps) + " frames/s");
    }
    const double frames =
        std::floor((numbers.last - numbers.first) / static_cast<double>(window.clock.every)) + 1.0;
    if (frames > static_cast<double>(core::limits::kMaxRunFrames)) {
        throw UsageError("the time window at --fps " + formatNumber(fps) + " gives " +
                         formatNumber(frames) + " frames; at most " + maxFrames + " are allowed");
    }
    window.frames = static_cast<long long>(frames);
    return window;
}

std::string summaryLine(const vis::ExportWriter& writer, double simulated, double seconds) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "seastate run: %zu frames (%s s simulated) in %.1f s, %.1f MB written to %s",
                  writer.frameCount(), formatNumber(simulated).c_str(), seconds,
                  static_cast<double>(writer.bytesWritten()) / 1.0e6,
                  core::quotePath(writer.directory()).c_str());
    return line;
}

/// The scenario's memory cap checked again for the arrays --arrays chose (the scenario's own were
/// checked when it was read).
/// Returns the estimate.
core::ResourceEstimate checkMemory(const core::Scenario& scenario, unsigned arrays) {
    core::Scenario effective = scenario;
    effective.output.arrays = vis::surfaceArrayNames(arrays);
    const core::ResourceEstimate estimate = core::estimateResources(effective);
    try {
        core::checkResourceLimits(estimate);
    } catch (const core::ResourceLimitError& error) {
        throw UsageError(std::string("--arrays: a run that ") + error.what());
    }
    return estimate;
}

/// The export options of a run; throws UsageError for a bad --arrays or --compression.
vis::ExportOptions exportOptions(const RunOptions& o, const core::Scenario& scenario) {
    vis::ExportOptions options;
    options.directory = o.out;
    options.compression = selectCompression(o, scenario);
    options.force = o.force;
    return options;
}

/// The writer threads of a run (ParallelExport's default: two on the 2 cores SeaState targets,
/// while a third frame is evaluated); --threads 1 gives none, --threads N >= 2 min(N, 2).
int writerThreads(const RunOptions& o) {
    return runWriterThreads(o.grid, vis::ParallelExport::kDefaultWriterThreads);
}

/// With --threads 1 the run's one thread also runs VTK's own parallel loops, which would otherwise
/// start a thread pool (vis::runVtkLoopsOnCallingThread). Call before anything is written.
void keepVtkOnOneThread(const RunOptions& o) {
    if (o.grid.threads == 1) {
        vis::runVtkLoopsOnCallingThread();
    }
}

/// The output folder's refusals (a file, a non-empty folder without --force, a foreign entry)
/// as bad input, checked without touching anything (--dry-run).
void checkFolder(const vis::ExportOptions& options) {
    refusalsAsUsage([&options] { vis::checkExportFolder(options); });
}

/// Opens the output folder; its refusals are bad input (exit 2, nothing changed).
std::unique_ptr<vis::ParallelExport> openExport(const vis::ExportOptions& options, unsigned arrays,
                                                int writers) {
    return refusalsAsUsage(
        [&] { return std::make_unique<vis::ParallelExport>(options, arrays, writers); });
}

/// The export estimate of a run (vis::estimateExport), and in `plan` what it estimates.
vis::ExportEstimate estimateRun(const core::Scenario& scenario, const FrameClock& clock,
                                long long frames, unsigned arrays, core::Compression compression,
                                vis::ExportPlan& plan) {
    plan.frames = frames;
    plan.firstTime = clock.time(0);
    plan.lastTime = clock.time(frames - 1);
    plan.arrays = vis::surfaceArrayNames(arrays);
    plan.compression = compression;
    return vis::estimateExport(scenario, scenario.grid, plan);
}

/// A run checked in full before the folder is touched.
struct PreparedRun {
    core::Scenario scenario;
    FrameWindow window;
    unsigned arrays = 0;
    core::ResourceEstimate estimate;
    vis::ExportPlan plan;
    vis::ExportEstimate cost; ///< frames, size on disk and time (--dry-run; the grid warning)
    vis::ExportOptions options;
    core::SessionParams params;
    int writers = vis::ParallelExport::kDefaultWriterThreads;
};

/// Everything is checked before the folder is touched: exit 2 means nothing changed.
PreparedRun prepareRun(const RunOptions& o) {
    PreparedRun p;
    p.scenario = applyRunGridOptions(o.grid, loadScenarioFile(o.scenario));
    const double fps = o.fps.value_or(p.scenario.output.fps);
    if (!core::limits::kFps.contains(fps)) {
        throw UsageError("--fps must be a number in " + core::limits::toString(core::limits::kFps) +
                         " (got " + formatNumber(fps) + ")");
    }
    const double duration = o.duration.value_or(p.scenario.output.duration);
    p.window = frameWindow(o, duration, fps);
    p.arrays = selectArrays(o, p.scenario);
    p.estimate = checkMemory(p.scenario, p.arrays);
    p.options = exportOptions(o, p.scenario);
    p.params = runSessionParams(o.grid);
    p.writers = writerThreads(o);
    p.plan.gridFollowsSea = p.params.gridFollowsSea;
    p.cost = estimateRun(p.scenario, p.window.clock, p.window.frames, p.arrays,
                         p.options.compression, p.plan);
    return p;
}

/// A session run of the prepared scenario, its grid held in place for --fixed-grid.
std::unique_ptr<SeaRun> makeSeaRun(const RunOptions& o, const PreparedRun& p) {
    auto sea = std::make_unique<SeaRun>(p.scenario, p.window.clock, p.params);
    sea->setStopRequest(stopRequested);
    if (o.grid.fixedGrid) {
        const auto centre = fixedGridCentre(p.scenario);
        sea->holdViewpoint(centre.x, centre.z);
    }
    return sea;
}

/// The closing lines of a run (summary on stdout, then the failure or the stop on stderr).
/// Returns the exit status.
int reportRun(const RunOptions& o, const vis::ExportWriter& writer, const std::string& failure,
              double simulated, double seconds, int signal) {
    writeStdout(summaryLine(writer, simulated, seconds) + "\n");
    if (!failure.empty()) {
        std::cerr << "seastate: error: " << failure << " (" << core::quotePath(o.out)
                  << " holds the " << writer.frameCount() << " complete frames written before)\n";
        return kExitFailure;
    }
    if (signal != 0) {
        std::cerr << "seastate: stopped by " << signalName(signal) << " after "
                  << writer.frameCount() << " complete frames\n";
        return 128 + signal;
    }
    return kExitOk;
}

/// Every rank's error before the run starts, agreed on: when any rank has one, the first such
/// rank rethrows it (the command line reports it) and the others end with its exit status quietly.
void agreeOnErrors(const mpi::World& world, const std::exception_ptr& error) {
    int status = kExitOk;
    if (error) {
        try {
            std::rethrow_exception(error);
        } catch (const UsageError&) {
            status = kExitUsage;
        } catch (const ScenarioError&) {
            status = kExitUsage;
        } catch (const std::invalid_argument&) {
            status = kExitUsage; // ScenarioError and the scenario's value errors
        } catch (...) {
            status = kExitFailure;
        }
    }
    const std::vector<int> statuses = world.gather(status);
    for (std::size_t rank = 0; rank < statuses.size(); ++rank) {
        if (statuses[rank] == kExitOk) {
            continue;
        }
        if (static_cast<int>(rank) == world.rank()) {
            std::rethrow_exception(error);
        }
        throw ExitStatus(statuses[rank]);
    }
}

/// `mpirun -np N seastate run ...`: the ranks share the frames (docs/export.md, "Parallel runs
/// with MPI").
void runOverMpi(const RunOptions& o) {
    int status = kExitOk;
    {
        const mpi::World world;
        std::exception_ptr error;
        std::optional<PreparedRun> p;
        bool space = false;
        try {
            p = prepareRun(o);
            space = spaceSplit(o.grid, world.size());
            p->options.surfacePieces = space ? world.size() : 0;
            // The writers and the export's index syncer are still to start.
            checkAddressSpace(p->estimate.bytes - core::kBaseBytes, p->writers + 1);
        } catch (...) {
            error = std::current_exception();
        }
        agreeOnErrors(world, error);
        keepVtkOnOneThread(o);
        const StopSignals signals;
        std::unique_ptr<vis::ParallelExport> exporter;
        if (world.rank() == 0) {
            try {
                exporter = openExport(p->options, p->arrays, p->writers);
            } catch (...) {
                error = std::current_exception();
            }
        }
        agreeOnErrors(world, error);
        if (world.rank() == 0) {
            std::cerr << gridCoverageWarning(p->cost); // once the run is sure to start
        }
        mpi::ParallelJob job;
        job.split = space ? mpi::Split::Space : mpi::Split::Time;
        job.scenario = p->scenario;
        job.clock = p->window.clock;
        job.frames = p->window.frames;
        job.arrays = p->arrays;
        job.options = p->options;
        job.params = p->params;
        if (o.grid.fixedGrid) {
            job.fixedViewpoint = fixedGridCentre(p->scenario);
        }
        ProgressBar progress(job.frames, world.rank() == 0 && ::isatty(STDERR_FILENO) == 1);
        mpi::ParallelHooks hooks;
        hooks.stopRequested = stopRequested;
        hooks.stopSignal = [] { return static_cast<int>(g_stopSignal); };
        hooks.progress = [&](const vis::ExportProgress& now) {
            progress.show(static_cast<long long>(now.framesWritten), now.seconds);
        };
        hooks.report = [&](const mpi::ParallelOutcome& outcome) {
            progress.end();
            return reportRun(o, *outcome.writer, outcome.result.failure, outcome.simulated,
                             outcome.result.seconds, outcome.stopSignal);
        };
        status = mpi::runParallel(world, job, exporter.get(), hooks);
    }
    if (status != kExitOk) {
        throw ExitStatus(status);
    }
}

void run(const RunOptions& o) {
    if (o.out.empty() && !o.dryRun) {
        throw UsageError("--out is required: the output folder (only --dry-run goes without it)");
    }
    if (mpi::launchedInParallel()) {
        if (o.dryRun) {
            if (!mpi::announcedFirstRank()) {
                throw ExitStatus(kExitOk); // the first rank says why, once, and exits 2
            }
            throw UsageError("--dry-run estimates a run on one machine: run it without mpirun");
        }
        runOverMpi(o);
        return;
    }
    const PreparedRun p = prepareRun(o);
    spaceSplit(o.grid, 1); // refused without MPI ranks
    const std::string assumed = assumedDirectionNote(p.scenario);
    if (!assumed.empty()) {
        std::cerr << "seastate: note: " << assumed << "\n";
    }
    if (o.dryRun) {
        // Everything the run checks before it writes: the folder too (when given), touching
        // nothing.
        if (!o.out.empty()) {
            checkFolder(p.options);
        }
        std::cerr << gridCoverageWarning(p.cost);
        writeStdout(dryRunText(p.cost, p.plan));
        return;
    }
    const std::unique_ptr<SeaRun> sea = makeSeaRun(o, p);
    // The writers and the export's index syncer are still to start.
    checkAddressSpace(p.estimate.bytes - core::kBaseBytes, p.writers + 1);
    keepVtkOnOneThread(o);

    const StopSignals signals;
    const std::unique_ptr<vis::ParallelExport> exporter =
        openExport(p.options, p.arrays, p.writers);
    std::cerr << gridCoverageWarning(p.cost); // once the run is sure to start
    ProgressBar progress(p.window.frames, ::isatty(STDERR_FILENO) == 1);
    const vis::ExportResult result = exporter->run(
        p.window.frames, SeaRunSource(*sea), stopRequested, [&](const vis::ExportProgress& now) {
            progress.show(static_cast<long long>(now.framesWritten), now.seconds);
        });
    progress.end();
    const vis::ExportWriter& writer = exporter->writer();
    const double simulated = writer.frameCount() > 0
                                 ? sea->frameTime(static_cast<long long>(writer.frameCount()) - 1)
                                 : 0.0;
    const int status = reportRun(o, writer, result.failure, simulated, result.seconds,
                                 stopRequested() ? static_cast<int>(g_stopSignal) : 0);
    if (status != kExitOk) {
        throw ExitStatus(status);
    }
}

} // namespace

void addRunCommand(CLI::App& app) {
    auto options = std::make_shared<RunOptions>();
    CLI::App* command = app.add_subcommand(
        "run", "Simulate a scenario and write a ParaView time series folder: surface.pvd with one "
               ".vtp per frame, components.pvd, spectrum.csv and components.csv; started "
               "by mpirun -np N, the ranks share the frames (--split)");
    command->add_option("--scenario", options->scenario, "Scenario file (JSON)")->required();
    command->add_option("--out", options->out,
                        "Output folder (created if missing); not needed with --dry-run");
    auto* duration = command->add_option(
        "--duration", options->duration,
        "Simulated time (s); frames at 0, 1/fps, ... up to it; default: the scenario's");
    auto* frames = command->add_option("--frames", options->frames, "Number of frames, >= 1")
                       ->excludes(duration);
    command->add_option("--fps", options->fps,
                        "Frames per second of simulated time (1/s); default: the scenario's");
    command->add_option("--from", options->from,
                        "Write frames from this time on (s): the first frame of the run at or "
                        "after it; the sea is still simulated from t = 0");
    command
        ->add_option("--to", options->to,
                     "Write frames up to this time (s): the last frame of the run at or before it")
        ->excludes(duration)
        ->excludes(frames);
    command->add_option("--every", options->every,
                        "Write every n-th frame of the run's frames (n >= 1, default 1)");
    std::string arrays;
    for (const std::string& name : core::knownOutputArrays()) {
        arrays += name + ", ";
    }
    command->add_option("--arrays", options->arrays,
                        "Comma-separated point arrays: " + arrays +
                            "all or none; default: the scenario's");
    command
        ->add_option("--compression", options->compression,
                     "Compression of the .vtp files; default: the scenario's")
        ->check(namesOf<core::Compression>());
    command->add_flag("--force", options->force,
                      "Write into a non-empty folder, replacing the series files there");
    command->add_flag("--dry-run", options->dryRun,
                      "Check everything and print the frames, the estimated size on disk and "
                      "time (key: value lines), then exit without writing anything");
    addRunGridOptions(*command, options->grid);
    command->callback([options] { run(*options); });
}

} // namespace seastate::app
