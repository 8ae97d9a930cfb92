// The MPI processes of a parallel `seastate run` (docs/export.md, "Parallel runs with MPI"): one
// place that starts and ends MPI and carries the few messages the ranks exchange. Compiled
// without MPI (SEASTATE_MPI off) it knows one process only.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace seastate::app::mpi {

/// Whether this process was started by an MPI launcher (mpirun, srun) as one of several: its
/// environment names a world size above 1. A run started without a launcher, or with one process,
/// stays a plain serial run and never starts MPI. False in a build without MPI.
bool launchedInParallel();
/// Whether the launcher announces this process as rank 0 (true without a launcher), known before
/// MPI starts: for a refusal that only the first rank should print.
bool announcedFirstRank();

/// What ranks say to each other: one small fixed-size message.
struct Message {
    enum Kind : std::int64_t {
        Done = 1,    ///< to rank 0: frame `index`'s files are complete, renamed and synced
        Failed = 2,  ///< to rank 0: frame `index` could not be made; `text` says why
        Stopped = 3, ///< to rank 0: a signal (`index`) stopped this rank
        Final = 4,   ///< to rank 0, last: this rank wrote no frame at or after `index`
        Ack = 5,     ///< from rank 0: a frame of this rank was listed (one more may be written)
        Stop = 6,    ///< from rank 0: write no more frames
    };
    std::int64_t kind = 0;
    std::int64_t index = 0;
    char text[496] = {};
    void setText(const std::string& value);
    std::string textString() const;
};

/// MPI started for the lifetime of the object (MPI_Init_thread, funneled: only the thread that
/// made it calls MPI) and finalised by its destructor.
///
/// No call spins in MPI's progress loop while it waits for another rank: sends return at once
/// (their completion is checked on later calls), and the collectives and the end wait by testing
/// a non-blocking operation between sleeps of 50 us growing to 1 ms (docs/export.md, "Waiting
/// ranks"). OpenMPI's blocking calls poll shared memory on a full core until the other rank
/// takes part, which a rank busy with a frame may not do for tens of milliseconds.
class World {
public:
    /// Throws std::runtime_error when MPI cannot start.
    World();
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    int rank() const { return m_rank; }
    int size() const { return m_size; }

    /// Every rank's `value`, in rank order (a collective: every rank calls it).
    std::vector<int> gather(int value) const;
    /// Rank 0's `value` on every rank (a collective).
    int broadcast(int value) const;
    /// Sends `message` to `to` without waiting for the receiver: the message is copied and the
    /// send completes in the background (messages to one rank arrive in the order sent).
    void send(int to, const Message& message) const;
    /// Takes a message from `from` (or any rank when -1) if one has arrived; returns whether one
    /// did, and who sent it in `sender`.
    bool poll(int from, Message& message, int* sender = nullptr) const;
    /// Ends every rank at once with `status` (for an error that leaves the ranks out of step).
    [[noreturn]] void abort(int status) const;

private:
    struct Pending; // sends in flight: their messages and requests
    int m_rank = 0;
    int m_size = 1;
    std::unique_ptr<Pending> m_pending;
};

} // namespace seastate::app::mpi
