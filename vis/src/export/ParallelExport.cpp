// Frames written by writer threads while the next one is produced (or, with no writer thread, on
// the thread that produced them), listed in frame order; the first failure stops the writers and
// every frame before it is kept.
#include <seastate/vis/export/ParallelExport.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <new>
#include <stdexcept>
#include <thread>

namespace seastate::vis {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

/// How often run()'s thread looks at the stop request while it waits for a writer: a signal
/// handler cannot notify a condition variable.
constexpr std::chrono::milliseconds kStopPoll{20};

/// A frame being produced, waiting to be written, or being written.
struct Slot {
    explicit Slot(unsigned arrays) : frame(arrays) {}
    ExportFrame frame;
    std::size_t index = 0;
};

void addWriterTimings(ExportTimings& sum, const ExportTimings& worker) {
    sum.surface += worker.surface;
    sum.components += worker.components;
}

/// Writes slots on worker threads, several at once (VTK's compression runs on one thread per
/// file), or inline: a pushed slot is written on the pushing thread before push returns. Frames
/// are listed in order. The first error stops the workers; frames after it are discarded and the
/// error is rethrown by waitFor/finish.
class FrameWriter {
public:
    /// With `threaded`, starts one thread per worker, or as many as a thread or memory limit
    /// allows; throws std::system_error or std::bad_alloc when not one can be started. Without,
    /// starts none and writes with the first worker on the thread that pushes.
    FrameWriter(ExportWriter& writer, std::vector<std::unique_ptr<FrameFileWriter>>& workers,
                bool threaded)
        : m_writer(writer), m_workers(workers), m_timings(workers.size()), m_inline(!threaded) {
        m_active.reserve(workers.size()); // the workers never allocate
        for (std::size_t i = 0; threaded && i < workers.size(); ++i) {
            try {
                m_threads.emplace_back([this, i] { work(i); });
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

    /// Blocks until `slot` is neither queued nor being written; returns false when `idle` (called
    /// every kStopPoll without the lock while it waits) asks to stop. Rethrows a write error.
    bool waitFor(const Slot* slot, const std::function<bool()>& idle) {
        std::unique_lock lock(m_mutex);
        while (!m_changed.wait_for(lock, kStopPoll, [&] { return m_error || !busy(slot); })) {
            lock.unlock();
            const bool stop = idle();
            lock.lock();
            if (stop) {
                return false;
            }
        }
        if (m_error) {
            std::rethrow_exception(m_error);
        }
        return true;
    }
    /// Drops the frames not yet being written: only the ones in progress are finished.
    void dropQueued() {
        std::lock_guard lock(m_mutex);
        m_queue.clear();
    }
    /// Queues `slot` for a worker thread, or (inline) writes and lists it before returning; a
    /// write error is kept for waitFor/finish either way.
    void push(Slot* slot) {
        if (m_inline) {
            std::unique_lock lock(m_mutex);
            if (!m_error) { // after a failure nothing more is written
                m_active.push_back(slot);
                write(0, slot, lock);
            }
            return;
        }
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
    /// The writing time so far: the workers' file times (as of their last frame) and the
    /// writer's table and index times.
    ExportTimings timings() {
        std::lock_guard lock(m_mutex); // commits, which time the tables, run under it
        ExportTimings sum = m_writer.timings();
        for (const ExportTimings& worker : m_timings) {
            addWriterTimings(sum, worker);
        }
        return sum;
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
    void work(std::size_t workerIndex) {
        std::unique_lock lock(m_mutex);
        for (;;) {
            m_changed.wait(lock, [&] { return m_closing || m_error || !m_queue.empty(); });
            if (m_queue.empty() || m_error) {
                return;
            }
            Slot* slot = m_queue.front();
            m_queue.pop_front();
            m_active.push_back(slot);
            write(workerIndex, slot, lock);
        }
    }
    /// Writes the active `slot` with worker `workerIndex` (`lock` held on entry and exit, released
    /// while the files are written), lists it in order, and makes it inactive.
    void write(std::size_t workerIndex, Slot* slot, std::unique_lock<std::mutex>& lock) {
        FrameFileWriter& worker = *m_workers[workerIndex];
        lock.unlock();
        const ExportFrame& frame = slot->frame;
        std::exception_ptr error;
        try {
            if (!frame.external) {
                m_writer.writeFrameFiles(worker, slot->index, frame.info, frame.surface,
                                         frame.components);
            }
        } catch (...) {
            error = std::current_exception();
        }
        const ExportTimings workerTimings = worker.timings();
        lock.lock();
        m_timings[workerIndex] = workerTimings;
        // Frames are listed in order: wait for the earlier ones (or for their failure), also
        // before reporting this one's failure, so that every frame before it is kept.
        m_changed.wait(lock, [&] { return m_error || m_nextCommit == slot->index; });
        if (!error && !m_error) {
            try {
                // An external frame's writer synced its files before it was handed over.
                m_writer.commitFrame(slot->index, frame.info, frame.components, frame.spectrum,
                                     frame.external);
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

    ExportWriter& m_writer;
    std::vector<std::unique_ptr<FrameFileWriter>>& m_workers;
    std::mutex m_mutex;
    std::condition_variable m_changed;
    std::deque<Slot*> m_queue;
    std::vector<const Slot*> m_active;
    std::vector<ExportTimings> m_timings; ///< each worker's, as of its last frame
    std::size_t m_nextCommit = 0;
    bool m_closing = false;
    bool m_inline;
    std::exception_ptr m_error;
    std::vector<std::thread> m_threads; // last: they start after the members they use
};

} // namespace

std::string describeFailure(const std::exception_ptr& error) {
    try {
        std::rethrow_exception(error);
    } catch (const std::bad_alloc&) {
        return "out of memory";
    } catch (const std::exception& e) {
        return e.what();
    } catch (...) {
        return "unknown error";
    }
}

FrameNumbers exportFrameNumbers(double from, double to, double fps) {
    return {std::ceil(from * fps * (1.0 - 1e-12)), std::floor(to * fps * (1.0 + 1e-12))};
}

double exportFrameCount(double duration, double fps) {
    return exportFrameNumbers(0.0, duration, fps).last + 1.0;
}

double ExportProgress::framesPerSecond() const {
    return seconds > 0.0 ? static_cast<double>(framesWritten) / seconds : 0.0;
}

double ExportResult::framesPerSecond() const {
    return seconds > 0.0 ? static_cast<double>(frames) / seconds : 0.0;
}

struct ParallelExport::Impl {
    Impl(const ExportOptions& o, unsigned a, int threads)
        : options(o), arrays(a), writerThreads(threads), writer(o) {}
    ExportOptions options;
    unsigned arrays;
    int writerThreads;
    ExportWriter writer;
    bool ran = false;
};

ParallelExport::ParallelExport(const ExportOptions& options, unsigned arrays, int writerThreads) {
    if (writerThreads < 0) {
        throw std::invalid_argument("writerThreads: expected at least 0 (got " +
                                    std::to_string(writerThreads) + ")");
    }
    m_impl = std::make_unique<Impl>(options, arrays, writerThreads);
}

ParallelExport::~ParallelExport() = default;

const ExportWriter& ParallelExport::writer() const {
    return m_impl->writer;
}

ExportResult ParallelExport::run(long long frames, const FrameSource& source,
                                 const StopRequest& stop, const ProgressCallback& progress) {
    Impl& d = *m_impl;
    if (frames < 0) {
        throw std::invalid_argument("frames: expected at least 0 (got " + std::to_string(frames) +
                                    ")");
    }
    if (d.ran) {
        throw std::invalid_argument("ParallelExport::run: called twice");
    }
    d.ran = true;
    const auto start = Clock::now();
    const auto stopRequested = [&] { return stop && stop(); };
    ExportResult result;
    FrameWriter* liveWriter = nullptr; // while frames are being written
    std::size_t shownFrames = 0;
    const auto report = [&](bool always) {
        const std::size_t written = d.writer.frameCount();
        if (!progress || (!always && written == shownFrames)) {
            return;
        }
        shownFrames = written;
        ExportProgress now;
        now.framesWritten = written;
        now.framesTotal = static_cast<std::size_t>(frames);
        now.seconds = secondsSince(start);
        now.produce = result.produce;
        now.writing = liveWriter != nullptr ? liveWriter->timings() : result.writing;
        progress(now);
    };

    std::exception_ptr failure;
    std::vector<std::unique_ptr<FrameFileWriter>> workers; // outlive the threads: timings
    try {
        // Allocated before any thread starts, so that a run that does not fit fails here.
        std::vector<std::unique_ptr<Slot>> slots;
        for (int i = 0; i <= d.writerThreads; ++i) {
            slots.push_back(std::make_unique<Slot>(d.arrays));
        }
        // Without writer threads one file writer compresses on this thread.
        for (int i = 0; i < std::max(d.writerThreads, 1); ++i) {
            workers.push_back(std::make_unique<FrameFileWriter>(d.options.compression,
                                                                d.options.compressionLevel));
        }
        FrameWriter frameWriter(d.writer, workers, d.writerThreads > 0);
        liveWriter = &frameWriter;
        const auto idle = [&] {
            report(false);
            return stopRequested();
        };
        try {
            // A frame the source cannot produce ends the run after the frames produced before it
            // are written.
            std::exception_ptr sourceFailure;
            bool sourceStopped = false;
            for (long long i = 0; i < frames && !stopRequested(); ++i) {
                Slot& slot = *slots[static_cast<std::size_t>(i) % slots.size()];
                if (!frameWriter.waitFor(&slot, idle)) {
                    break;
                }
                const auto produceStart = Clock::now();
                try {
                    source(i, slot.frame);
                } catch (const StopExport&) {
                    sourceStopped = true;
                    break;
                } catch (...) {
                    sourceFailure = std::current_exception();
                    break;
                }
                result.produce += secondsSince(produceStart);
                slot.index = static_cast<std::size_t>(i);
                frameWriter.push(&slot);
                report(true);
            }
            if (sourceStopped || stopRequested()) {
                frameWriter.dropQueued();
                result.stopped = true;
            }
            frameWriter.finish();
            if (sourceFailure) {
                std::rethrow_exception(sourceFailure);
            }
        } catch (...) {
            frameWriter.dropQueued(); // the destructor joins the workers
            throw;
        }
        liveWriter = nullptr;
    } catch (...) {
        liveWriter = nullptr;
        failure = std::current_exception();
    }
    try {
        d.writer.finish(); // lists the frames still being synced
    } catch (...) {
        if (!failure) {
            failure = std::current_exception();
        }
    }
    if (failure) {
        result.failure = describeFailure(failure);
    }
    result.frames = d.writer.frameCount();
    result.bytes = d.writer.bytesWritten();
    result.writing = d.writer.timings();
    for (const auto& worker : workers) {
        addWriterTimings(result.writing, worker->timings());
    }
    result.seconds = secondsSince(start);
    report(true);
    return result;
}

} // namespace seastate::vis
