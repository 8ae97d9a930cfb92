// MPI start, end and messages of a parallel run; without MPI a world of one process.
#include <seastate/app/mpi/MpiWorld.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <stdexcept>
#include <thread>

#ifdef SEASTATE_WITH_MPI
#include <mpi.h>
#endif

namespace seastate::app::mpi {
namespace {

/// The world size an MPI launcher announces in the environment (OpenMPI, then PMI/Slurm), or 1.
long long announcedWorldSize() {
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
        if (const char* value = std::getenv(name)) {
            char* end = nullptr;
            const long long size = std::strtoll(value, &end, 10);
            if (end != value && *end == '\0') {
                return size;
            }
        }
    }
    return 1;
}

/// This process's rank as the launcher announces it, or 0.
long long announcedRank() {
    for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"}) {
        if (const char* value = std::getenv(name)) {
            char* end = nullptr;
            const long long rank = std::strtoll(value, &end, 10);
            if (end != value && *end == '\0') {
                return rank;
            }
        }
    }
    return 0;
}

#ifdef SEASTATE_WITH_MPI
constexpr int kTag = 17; // all messages: MPI keeps their order between two ranks

/// Waits until `request` completes without spinning: MPI_Test (which also progresses the other
/// operations), then a sleep of 50 us doubling up to 1 ms. Most operations are done at the first
/// test; a rank that waits for long costs about 1000 wake-ups a second, well under 1 % of a core.
void waitSleeping(MPI_Request& request) {
    auto pause = std::chrono::microseconds(50);
    for (;;) {
        int done = 0;
        MPI_Test(&request, &done, MPI_STATUS_IGNORE);
        if (done != 0) {
            return;
        }
        std::this_thread::sleep_for(pause);
        pause = std::min(pause * 2, std::chrono::microseconds(1000));
    }
}
#endif

} // namespace

#ifdef SEASTATE_WITH_MPI
struct World::Pending {
    struct Send {
        Message message;
        MPI_Request request = MPI_REQUEST_NULL;
    };
    // In the order posted. A deque keeps each message where it is while others are added or
    // taken from the front (MPI reads it until the send completes); nothing is erased elsewhere.
    std::deque<Send> sends;

    /// Tests every send (a completed one's request becomes MPI_REQUEST_NULL, which tests done
    /// again) and drops the completed ones at the front.
    void collect() {
        for (Send& send : sends) {
            int done = 0;
            MPI_Test(&send.request, &done, MPI_STATUS_IGNORE);
        }
        while (!sends.empty() && sends.front().request == MPI_REQUEST_NULL) {
            sends.pop_front();
        }
    }
    void waitAll() {
        for (Send& send : sends) {
            waitSleeping(send.request);
        }
        sends.clear();
    }
};
#else
struct World::Pending {};
#endif

void Message::setText(const std::string& value) {
    const std::size_t n = std::min(value.size(), sizeof text - 1);
    std::memcpy(text, value.data(), n);
    text[n] = '\0';
}

std::string Message::textString() const {
    return {text, strnlen(text, sizeof text)};
}

#ifdef SEASTATE_WITH_MPI

bool launchedInParallel() {
    return announcedWorldSize() > 1;
}

bool announcedFirstRank() {
    return announcedRank() == 0;
}

World::World() : m_pending(std::make_unique<Pending>()) {
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
        throw std::runtime_error("cannot start MPI");
    }
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_ARE_FATAL);
    MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &m_size);
}

World::~World() {
    // The sends in flight, then every rank at the end, before MPI_Finalize (whose own barrier
    // would spin while the last rank finishes).
    m_pending->waitAll();
    MPI_Request request = MPI_REQUEST_NULL;
    MPI_Ibarrier(MPI_COMM_WORLD, &request);
    waitSleeping(request);
    MPI_Finalize();
}

std::vector<int> World::gather(int value) const {
    std::vector<int> values(static_cast<std::size_t>(m_size));
    MPI_Request request = MPI_REQUEST_NULL;
    MPI_Iallgather(&value, 1, MPI_INT, values.data(), 1, MPI_INT, MPI_COMM_WORLD, &request);
    waitSleeping(request);
    return values;
}

int World::broadcast(int value) const {
    MPI_Request request = MPI_REQUEST_NULL;
    MPI_Ibcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD, &request);
    waitSleeping(request);
    return value;
}

void World::send(int to, const Message& message) const {
    m_pending->collect();
    Pending::Send& send = m_pending->sends.emplace_back();
    send.message = message;
    MPI_Isend(&send.message, sizeof send.message, MPI_BYTE, to, kTag, MPI_COMM_WORLD,
              &send.request);
}

bool World::poll(int from, Message& message, int* sender) const {
    m_pending->collect();
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(from < 0 ? MPI_ANY_SOURCE : from, kTag, MPI_COMM_WORLD, &arrived, &status);
    if (arrived == 0) {
        return false;
    }
    MPI_Recv(&message, sizeof message, MPI_BYTE, status.MPI_SOURCE, kTag, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (sender != nullptr) {
        *sender = status.MPI_SOURCE;
    }
    return true;
}

void World::abort(int status) const {
    MPI_Abort(MPI_COMM_WORLD, status);
    std::_Exit(status); // MPI_Abort does not return; if it did, end this rank anyway
}

#else // a world of one process

bool launchedInParallel() {
    (void)announcedWorldSize;
    return false;
}

bool announcedFirstRank() {
    (void)announcedRank;
    return true;
}

World::World() : m_pending(std::make_unique<Pending>()) {}
World::~World() = default;
std::vector<int> World::gather(int value) const {
    return {value};
}
int World::broadcast(int value) const {
    return value;
}
void World::send(int /*to*/, const Message& /*message*/) const {}
bool World::poll(int /*from*/, Message& /*message*/, int* /*sender*/) const {
    return false;
}
void World::abort(int status) const {
    std::_Exit(status);
}

#endif

} // namespace seastate::app::mpi
