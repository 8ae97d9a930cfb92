// `seastate run`: simulates a scenario and writes the ParaView export folder (docs/export.md).
// Evaluation of frame n+1 overlaps the writing of frame n; SIGINT, SIGTERM, SIGHUP and SIGQUIT stop
// after the frames being written (queued ones are dropped), leaving a valid series.
#include "AddressSpace.h"
#include "Commands.h"
#include "NameOption.h"
#include "TextOutput.h"
#include "UsageError.h"
#include "run/SeaRun.h"

#include <seastate/core/Limits.h>
#include <seastate/core/Quoted.h>
#include <seastate/core/ResourceEstimate.h>
#include <seastate/vis/ExportWriter.h>
#include <seastate/vis/SurfaceArrays.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <deque>
#include <exception>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <scenario/ScenarioJson.h>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace seastate::app {
namespace {

struct RunOptions {
    std::string scenario;
    std::string out;
    std::optional<double> duration;  ///< (s); none = the scenario's output.duration
    std::optional<long long> frames; ///< none = from the duration
    std::optional<double> fps;       ///< (1/s); none = the scenario's output.fps
    std::string arrays;              ///< empty = the scenario's output.arrays
    std::string compression;
    bool force = false;
};

constexpr long long kMaxFrames = core::limits::kMaxRunFrames;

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

/// Installs the stop handlers (and ignores SIGXFSZ, so a file-size limit is a write error, not a
/// kill) for the lifetime of the object, restoring the previous ones afterwards.
class StopSignals {
public:
    StopSignals() {
        g_stopSignal = 0;
        struct sigaction action {};
        action.sa_handler = requestStop;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESTART; // interrupted writes resume instead of failing
        for (std::size_t i = 0; i < kStopSignals.size(); ++i) {
            sigaction(kStopSignals[i].first, &action, &m_old[i]);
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

long long frameCount(const RunOptions& o, double duration, double fps) {
    if (o.frames) {
        if (*o.frames < 1 || *o.frames > kMaxFrames) {
            throw UsageError("--frames must be an integer in [1, " +
                             core::limits::bound(static_cast<double>(kMaxFrames)) + "] (got " +
                             std::to_string(*o.frames) + ")");
        }
        return *o.frames;
    }
    if (!std::isfinite(duration) || duration < 0.0) {
        throw UsageError("--duration must be a finite number >= 0 s (got " +
                         formatNumber(duration) + ")");
    }
    // Frames at t = 0, 1/fps, ... up to and including the duration (as `seastate transition`).
    const double frames = std::floor(duration * fps * (1.0 + 1e-12)) + 1.0;
    if (frames > static_cast<double>(kMaxFrames)) {
        throw UsageError("--duration * --fps gives " + formatNumber(frames) + " frames; at most " +
                         core::limits::bound(static_cast<double>(kMaxFrames)) + " are allowed");
    }
    return static_cast<long long>(frames);
}

/// A frame being evaluated, waiting to be written, or being written.
struct Slot {
    explicit Slot(unsigned arrays) : surface(arrays) {}
    vis::SurfacePolyData surface;
    FrameData data;
    std::size_t index = 0;
};

/// Writes frames on worker threads, several at once (VTK's compression runs on one thread per
/// file), while the next frame is evaluated; frames are listed in order. The first write error
/// stops the workers; frames after it are discarded and the error is rethrown by waitFor/finish.
class FrameWriter {
public:
    /// Throws std::system_error or std::bad_alloc when not one writer thread can be started.
    FrameWriter(vis::ExportWriter& writer, const vis::ExportOptions& options, int threads)
        : m_writer(writer) {
        for (int i = 0; i < threads; ++i) {
            m_workers.push_back(std::make_unique<vis::FrameFileWriter>(options.compression,
                                                                       options.compressionLevel));
        }
        m_active.reserve(static_cast<std::size_t>(threads)); // the workers never allocate
        // Under a thread or memory limit, write with the threads that could be started.
        for (int i = 0; i < threads; ++i) {
            try {
                m_threads.emplace_back(
                    [this, i] { work(*m_workers[static_cast<std::size_t>(i)]); });
            } catch (...) {
                if (m_threads.empty()) {
                    throw;
                }
                break;
            }
        }
    }
    ~FrameWriter() { close(); }
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;

    /// Blocks until `slot` is neither queued nor being written, or a stop is requested (then it
    /// returns false). Rethrows a write error.
    bool waitFor(const Slot* slot) {
        std::unique_lock lock(m_mutex);
        // The stop flag is set by a signal handler, which cannot notify: look at it every 20 ms.
        while (!m_changed.wait_for(lock, std::chrono::milliseconds(20),
                                   [&] { return m_error || !busy(slot); })) {
            if (stopRequested()) {
                return false;
            }
        }
        if (m_error) {
            std::rethrow_exception(m_error);
        }
        return true;
    }
    /// Drops the frames not yet being written (after a stop request: only the ones in progress
    /// are finished, so a run stops within about one frame's time).
    void dropQueued() {
        std::lock_guard lock(m_mutex);
        m_queue.clear();
    }
    void push(Slot* slot) {
        {
            std::lock_guard lock(m_mutex);
            m_queue.push_back(slot);
        }
        m_changed.notify_all();
    }
    /// Writes what is queued, stops the workers, rethrows a write error.
    void finish() {
        close();
        if (m_error) {
            std::rethrow_exception(m_error);
        }
    }

private:
    bool busy(const Slot* slot) const {
        return std::find(m_active.begin(), m_active.end(), slot) != m_active.end() ||
               std::find(m_queue.begin(), m_queue.end(), slot) != m_queue.end();
    }
    void close() {
        {
            std::lock_guard lock(m_mutex);
            m_closing = true;
        }
        m_changed.notify_all();
        for (std::thread& thread : m_threads) {
            if (thread.joinable()) {
                thread.join();
            }
        }
    }
    void work(vis::FrameFileWriter& worker) {
        std::unique_lock lock(m_mutex);
        for (;;) {
            m_changed.wait(lock, [&] { return m_closing || m_error || !m_queue.empty(); });
            if (m_queue.empty() || m_error) {
                return;
            }
            Slot* slot = m_queue.front();
            m_queue.pop_front();
            m_active.push_back(slot);
            lock.unlock();
            std::exception_ptr error;
            try {
                m_writer.writeFrameFiles(worker, slot->index, slot->data.info, slot->surface,
                                         slot->data.components);
            } catch (...) {
                error = std::current_exception();
            }
            lock.lock();
            // Frames are listed in order: wait for the earlier ones (or for their failure), also
            // before reporting this one's failure, so that every frame before it is kept.
            m_changed.wait(lock, [&] { return m_error || m_nextCommit == slot->index; });
            if (!error && !m_error) {
                try {
                    m_writer.commitFrame(slot->index, slot->data.info, slot->data.components,
                                         slot->data.spectrum);
                    ++m_nextCommit;
                } catch (...) {
                    error = std::current_exception();
                }
            } else if (!error) {
                m_writer.discardFrameFiles(slot->index); // after a failure of an earlier frame
            }
            if (error && !m_error) {
                m_error = error;
            }
            if (m_error) {
                m_queue.clear();
            }
            m_active.erase(std::find(m_active.begin(), m_active.end(), slot));
            m_changed.notify_all();
        }
    }

    vis::ExportWriter& m_writer;
    std::vector<std::unique_ptr<vis::FrameFileWriter>> m_workers;
    std::mutex m_mutex;
    std::condition_variable m_changed;
    std::deque<Slot*> m_queue;
    std::vector<const Slot*> m_active;
    std::size_t m_nextCommit = 0;
    bool m_closing = false;
    std::exception_ptr m_error;
    std::vector<std::thread> m_threads; // last: they start after the members they use
};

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

/// Opens the output folder; its refusals are bad input (exit 2, nothing changed).
std::unique_ptr<vis::ExportWriter> openExport(const vis::ExportOptions& options) {
    try {
        return std::make_unique<vis::ExportWriter>(options);
    } catch (const vis::DirectoryNotEmpty& error) {
        throw UsageError(std::string(error.what()) + "; use --force to write there anyway");
    } catch (const vis::NotAFolder& error) {
        throw UsageError(error.what());
    } catch (const vis::ForeignFile& error) {
        throw UsageError(error.what());
    }
}

/// Two writer threads compress two frames at once on the 2 cores SeaState targets; a third slot is
/// evaluated meanwhile. Commits stay in frame order.
constexpr int kWriterThreads = 2;

/// Evaluates and writes the frames until done, stopped or failed; returns the failure message
/// (empty if none). Every error here is a failure of the work (exit 1): the input was checked.
std::string writeFrames(SeaRun& sea, vis::ExportWriter& writer, const vis::ExportOptions& options,
                        unsigned arrays, long long frames, ProgressBar& progress,
                        const std::function<double()>& elapsed) {
    std::array<std::unique_ptr<Slot>, kWriterThreads + 1> slots;
    for (auto& slot : slots) {
        slot = std::make_unique<Slot>(arrays);
    }
    std::string failure;
    try {
        FrameWriter frameWriter(writer, options, kWriterThreads);
        try {
            for (long long i = 0; i < frames && !stopRequested(); ++i) {
                Slot& slot = *slots[static_cast<std::size_t>(i) % slots.size()];
                if (!frameWriter.waitFor(&slot)) {
                    break;
                }
                sea.frame(i, slot.surface, slot.data);
                slot.index = static_cast<std::size_t>(i);
                frameWriter.push(&slot);
                progress.show(static_cast<long long>(writer.frameCount()), elapsed());
            }
            if (stopRequested()) {
                frameWriter.dropQueued();
            }
            frameWriter.finish();
        } catch (...) {
            frameWriter.dropQueued(); // the destructor joins the workers
            throw;
        }
    } catch (const std::bad_alloc&) {
        failure = "out of memory";
    } catch (const std::exception& error) {
        failure = error.what();
    }
    return failure;
}

void run(const RunOptions& o) {
    // Everything is checked before the folder is touched: exit 2 means nothing changed.
    const core::Scenario scenario = loadScenarioFile(o.scenario);
    const double fps = o.fps.value_or(scenario.output.fps);
    if (!core::limits::kFps.contains(fps)) {
        throw UsageError("--fps must be a number in " + core::limits::toString(core::limits::kFps) +
                         " (got " + formatNumber(fps) + ")");
    }
    const double duration = o.duration.value_or(scenario.output.duration);
    const long long frames = frameCount(o, duration, fps);
    const unsigned arrays = selectArrays(o, scenario);
    const core::ResourceEstimate estimate = checkMemory(scenario, arrays);
    const vis::ExportOptions options = exportOptions(o, scenario);
    SeaRun sea(scenario, fps);
    // The writers and the export's index syncer are still to start.
    checkAddressSpace(estimate.bytes - core::kBaseBytes, kWriterThreads + 1);

    const StopSignals signals;
    const std::unique_ptr<vis::ExportWriter> writer = openExport(options);
    const auto start = std::chrono::steady_clock::now();
    const std::function<double()> elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    ProgressBar progress(frames, ::isatty(STDERR_FILENO) == 1);
    std::string failure = writeFrames(sea, *writer, options, arrays, frames, progress, elapsed);
    try {
        writer->finish(); // lists the frames still being synced
    } catch (const std::exception& error) {
        if (failure.empty()) {
            failure = error.what();
        }
    }
    progress.show(static_cast<long long>(writer->frameCount()), elapsed());
    progress.end();
    const double simulated = writer->frameCount() > 0
                                 ? sea.frameTime(static_cast<long long>(writer->frameCount()) - 1)
                                 : 0.0;
    writeStdout(summaryLine(*writer, simulated, elapsed()) + "\n");
    if (!failure.empty()) {
        std::cerr << "seastate: error: " << failure << " (" << core::quotePath(o.out)
                  << " holds the " << writer->frameCount() << " complete frames written before)\n";
        throw ExitStatus(kExitFailure);
    }
    if (stopRequested()) {
        const int signal = g_stopSignal;
        std::cerr << "seastate: stopped by " << signalName(signal) << " after "
                  << writer->frameCount() << " complete frames\n";
        throw ExitStatus(128 + signal);
    }
}

} // namespace

void addRunCommand(CLI::App& app) {
    auto options = std::make_shared<RunOptions>();
    CLI::App* command = app.add_subcommand(
        "run", "Simulate a scenario and write a ParaView time series folder: surface.pvd with one "
               ".vtp per frame, components.pvd, spectrum.csv and components.csv");
    command->add_option("--scenario", options->scenario, "Scenario file (JSON)")->required();
    command->add_option("--out", options->out, "Output folder (created if missing)")->required();
    auto* duration = command->add_option(
        "--duration", options->duration,
        "Simulated time (s); frames at 0, 1/fps, ... up to it; default: the scenario's");
    command->add_option("--frames", options->frames, "Number of frames, >= 1")->excludes(duration);
    command->add_option("--fps", options->fps,
                        "Frames per second of simulated time (1/s); default: the scenario's");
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
    command->callback([options] { run(*options); });
}

} // namespace seastate::app
