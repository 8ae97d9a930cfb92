// The ranks of a time-parallel run: rank 0 lists frames in order and waits for each other rank's
// frame files; the others write their frames at most kFramesAhead ahead of the listing.
#include <seastate/app/mpi/ParallelRun.h>
#include <seastate/vis/export/FrameFiles.h>
#include <seastate/vis/export/ParallelExport.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <iostream>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace seastate::app::mpi {
namespace {

/// How long a rank sleeps between looks at its messages and its stop request while it waits:
/// short against a frame's time (tens of ms), long enough that waiting costs no CPU time.
/// (OpenMPI's blocking receive spins on a core, taking it from the ranks that work.)
void pause() {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

/// Waits for a message from `from` without spinning.
void receive(const World& world, int from, Message& m) {
    while (!world.poll(from, m)) {
        pause();
    }
}

std::unique_ptr<SeaRun> makeSea(const ParallelJob& job, const ParallelHooks& hooks) {
    auto sea = std::make_unique<SeaRun>(job.scenario, job.clock, job.params);
    sea->setStopRequest(hooks.stopRequested);
    if (job.fixedViewpoint) {
        sea->holdViewpoint(job.fixedViewpoint->x, job.fixedViewpoint->z);
    }
    return sea;
}

Message message(Message::Kind kind, long long index, const std::string& text = {}) {
    Message m;
    m.kind = kind;
    m.index = index;
    m.setText(text);
    return m;
}

/// Rank 0's side of the other ranks: waits for their frames, acknowledges them, stops them and
/// collects how far each got.
class Peers {
public:
    Peers(const World& world, const std::function<bool()>& stopRequested)
        : m_world(world), m_stopRequested(stopRequested),
          m_end(static_cast<std::size_t>(world.size()), -1) {}

    /// Waits until frame `index`'s owner reports it complete. Throws vis::StopExport when the
    /// owner or this rank was stopped, std::runtime_error with the owner's message when it failed.
    void awaitFrame(long long index, int owner) {
        Message m;
        for (;;) {
            if (m_world.poll(owner, m)) {
                switch (m.kind) {
                case Message::Done:
                    if (m.index == index) {
                        m_world.send(owner, message(Message::Ack, index));
                        return;
                    }
                    throw std::logic_error("rank " + std::to_string(owner) + " wrote frame " +
                                           std::to_string(m.index) + " before frame " +
                                           std::to_string(index));
                case Message::Failed:
                    throw std::runtime_error(m.textString());
                case Message::Stopped:
                    m_signal = static_cast<int>(m.index);
                    throw vis::StopExport();
                case Message::Final:
                    m_end[static_cast<std::size_t>(owner)] = m.index;
                    throw vis::StopExport();
                default:
                    break;
                }
            }
            if (m_stopRequested()) {
                throw vis::StopExport();
            }
            pause();
        }
    }

    /// Tells every rank to stop and waits for each one's last message. Later failures and stops
    /// (after the run has already ended) change nothing.
    void stopAll() {
        for (int rank = 1; rank < m_world.size(); ++rank) {
            m_world.send(rank, message(Message::Stop, 0));
        }
        Message m;
        for (int rank = 1; rank < m_world.size(); ++rank) {
            while (m_end[static_cast<std::size_t>(rank)] < 0) {
                receive(m_world, rank, m);
                if (m.kind == Message::Final) {
                    m_end[static_cast<std::size_t>(rank)] = m.index;
                } else if (m.kind == Message::Stopped && m_signal == 0) {
                    m_signal = static_cast<int>(m.index);
                }
            }
        }
    }

    /// One past the last frame any other rank wrote (after stopAll).
    long long writtenEnd() const {
        long long end = 0;
        for (std::size_t rank = 1; rank < m_end.size(); ++rank) {
            end = std::max(end, m_end[rank]);
        }
        return end;
    }
    /// The signal that stopped another rank, or 0.
    int signal() const { return m_signal; }

private:
    const World& m_world;
    const std::function<bool()>& m_stopRequested;
    std::vector<long long> m_end; ///< each rank's Final, -1 before it arrived
    int m_signal = 0;
};

/// Syncs a rank's frame files on a thread of its own while the next frame is made (as
/// ExportWriter's syncer does on rank 0); the rank's thread reports the synced frames. A frame
/// whose sync fails is removed, and no later frame is synced.
class FrameSyncer {
public:
    explicit FrameSyncer(const vis::FrameFilesWriter& files)
        : m_files(files), m_thread([this] { work(); }) {}
    ~FrameSyncer() {
        {
            std::lock_guard lock(m_mutex);
            m_closing = true;
        }
        m_changed.notify_all();
        m_thread.join();
    }
    FrameSyncer(const FrameSyncer&) = delete;
    FrameSyncer& operator=(const FrameSyncer&) = delete;

    void push(long long index) {
        {
            std::lock_guard lock(m_mutex);
            m_queue.push_back(index);
        }
        m_changed.notify_all();
    }
    /// Moves the frames synced so far into `synced` (in order); returns the first failure's
    /// message (frame in `failedIndex`), empty if none.
    std::string take(std::vector<long long>& synced, long long& failedIndex) {
        std::lock_guard lock(m_mutex);
        synced.swap(m_synced);
        m_synced.clear();
        failedIndex = m_failedIndex;
        return m_failure;
    }
    /// Waits until every pushed frame is synced or has failed.
    void drain() {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return m_queue.empty() && !m_busy; });
    }

private:
    void work() {
        std::unique_lock lock(m_mutex);
        for (;;) {
            m_changed.wait(lock, [&] { return m_closing || !m_queue.empty(); });
            if (m_queue.empty()) {
                return;
            }
            const long long index = m_queue.front();
            m_queue.pop_front();
            if (!m_failure.empty()) {
                continue; // after a failure nothing more is reported
            }
            m_busy = true;
            lock.unlock();
            std::string failure;
            try {
                m_files.sync(static_cast<std::size_t>(index));
            } catch (...) {
                failure = vis::describeFailure(std::current_exception());
                m_files.discard(static_cast<std::size_t>(index));
            }
            lock.lock();
            m_busy = false;
            if (failure.empty()) {
                m_synced.push_back(index);
            } else {
                m_failure = failure;
                m_failedIndex = index;
            }
            m_changed.notify_all();
        }
    }

    const vis::FrameFilesWriter& m_files;
    std::mutex m_mutex;
    std::condition_variable m_changed;
    std::deque<long long> m_queue;
    std::vector<long long> m_synced;
    std::string m_failure;
    long long m_failedIndex = -1;
    bool m_busy = false;
    bool m_closing = false;
    std::thread m_thread; // last: starts after the members it uses
};

int runRoot(const World& world, const ParallelJob& job, vis::ParallelExport& exporter,
            const ParallelHooks& hooks) {
    const std::vector<int> opened = world.gather(0);
    for (const int status : opened) {
        if (status != 0) {
            return 1; // that rank said why; the series stays valid and empty
        }
    }
    const std::unique_ptr<SeaRun> sea = makeSea(job, hooks);
    Peers peers(world, hooks.stopRequested);
    FrameData data;
    const bool space = job.split == Split::Space;
    const auto source = [&](long long index, vis::ExportFrame& frame) {
        if (space) {
            sea->frame(index, frame.surface, data); // piece 0; the others are the ranks'
            for (int rank = 1; rank < world.size(); ++rank) {
                peers.awaitFrame(index, rank);
            }
            frame.external = false;
        } else if (frameOwner(index, world.size()) == 0) {
            sea->frame(index, frame.surface, data);
            frame.external = false;
        } else {
            sea->frameData(index, data); // the tables' rows; the surface is the owner's
            peers.awaitFrame(index, frameOwner(index, world.size()));
            frame.external = true;
        }
        std::swap(frame.info, data.info);
        frame.components.swap(data.components);
        frame.spectrum.swap(data.spectrum);
    };
    ParallelOutcome outcome;
    outcome.result = exporter.run(job.frames, source, hooks.stopRequested, hooks.progress);
    peers.stopAll();
    // Frames the other ranks wrote that will never be listed (after a stop or a failure).
    const vis::ExportWriter& writer = exporter.writer();
    for (auto index = static_cast<long long>(writer.nextFrameIndex()); index < peers.writtenEnd();
         ++index) {
        if (space || frameOwner(index, world.size()) != 0) {
            writer.discardFrameFiles(static_cast<std::size_t>(index));
        }
    }
    outcome.writer = &writer;
    outcome.simulated = writer.frameCount() > 0
                            ? sea->frameTime(static_cast<long long>(writer.frameCount()) - 1)
                            : 0.0;
    outcome.stopSignal = hooks.stopRequested() ? hooks.stopSignal() : peers.signal();
    return world.broadcast(hooks.report(outcome));
}

/// Another rank's frames, written until rank 0 says stop, a signal stops this rank or a frame
/// fails. Returns one past the last frame written.
long long writeShare(const World& world, const ParallelJob& job, vis::FrameFilesWriter& files,
                     const ParallelHooks& hooks, bool& stop) {
    const std::unique_ptr<SeaRun> sea = makeSea(job, hooks);
    vis::ExportFrame frame(job.arrays);
    FrameData data;
    FrameSyncer syncer(files);
    int credits = kFramesAhead;
    bool failed = false;
    const auto listen = [&] {
        Message m;
        while (world.poll(0, m)) {
            credits += m.kind == Message::Ack ? 1 : 0;
            stop = stop || m.kind == Message::Stop;
        }
        // Frames are complete for rank 0 once synced: report them, or the first failure.
        std::vector<long long> synced;
        long long failedIndex = -1;
        const std::string failure = syncer.take(synced, failedIndex);
        for (const long long index : synced) {
            world.send(0, message(Message::Done, index));
        }
        if (!failure.empty() && !failed) {
            world.send(0, message(Message::Failed, failedIndex, failure));
            failed = true;
        }
    };
    const auto finish = [&] {
        syncer.drain();
        listen();
    };
    long long end = 0;
    const bool space = job.split == Split::Space;
    const long long step = space ? 1 : world.size();
    for (long long index = space ? 0 : world.rank(); index < job.frames; index += step) {
        for (listen(); !stop && !failed && credits == 0 && !hooks.stopRequested(); listen()) {
            pause();
        }
        if (stop || failed) {
            break;
        }
        if (hooks.stopRequested()) {
            finish();
            world.send(0, message(Message::Stopped, hooks.stopSignal()));
            return end;
        }
        try {
            sea->frame(index, frame.surface, data);
            files.write(static_cast<std::size_t>(index), data.info, frame.surface, data.components);
        } catch (const vis::StopExport&) { // a signal during a long catch-up
            finish();
            world.send(0, message(Message::Stopped, hooks.stopSignal()));
            return end;
        } catch (...) {
            finish();
            if (!failed) {
                world.send(0, message(Message::Failed, index,
                                      vis::describeFailure(std::current_exception())));
            }
            return end;
        }
        end = index + 1;
        --credits;
        syncer.push(index);
    }
    finish();
    return end;
}

int runRank(const World& world, const ParallelJob& job, const ParallelHooks& hooks) {
    std::unique_ptr<vis::FrameFilesWriter> files;
    std::string failure;
    try {
        files = std::make_unique<vis::FrameFilesWriter>(
            job.options, job.split == Split::Space ? world.rank() : 0);
    } catch (...) {
        failure = vis::describeFailure(std::current_exception());
    }
    const std::vector<int> opened = world.gather(failure.empty() ? 0 : 1);
    if (!failure.empty()) {
        std::cerr << "seastate: error: rank " << world.rank() << ": " << failure << '\n';
    }
    for (const int status : opened) {
        if (status != 0) {
            return 1;
        }
    }
    bool stop = false;
    const long long end = writeShare(world, job, *files, hooks, stop);
    world.send(0, message(Message::Final, end));
    Message m;
    while (!stop) {
        receive(world, 0, m);
        stop = m.kind == Message::Stop;
    }
    return world.broadcast(0);
}

} // namespace

int runParallel(const World& world, const ParallelJob& job, vis::ParallelExport* exporter,
                const ParallelHooks& hooks) {
    try {
        if (world.rank() == 0) {
            return runRoot(world, job, *exporter, hooks);
        }
        return runRank(world, job, hooks);
    } catch (...) {
        // Out of step with the others (an error outside a frame): end every rank now rather
        // than leave them waiting.
        std::cerr << "seastate: error: rank " << world.rank() << ": "
                  << vis::describeFailure(std::current_exception()) << '\n';
        world.abort(1);
    }
}

} // namespace seastate::app::mpi
