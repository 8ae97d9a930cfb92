// MPI start, end and messages of a parallel run; without MPI a world of one process.
#include "MpiWorld.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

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
#endif

} // namespace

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

World::World() {
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
        throw std::runtime_error("cannot start MPI");
    }
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_ARE_FATAL);
    MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &m_size);
}

World::~World() {
    MPI_Finalize();
}

std::vector<int> World::gather(int value) const {
    std::vector<int> values(static_cast<std::size_t>(m_size));
    MPI_Allgather(&value, 1, MPI_INT, values.data(), 1, MPI_INT, MPI_COMM_WORLD);
    return values;
}

int World::broadcast(int value) const {
    MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return value;
}

void World::send(int to, const Message& message) const {
    MPI_Send(&message, sizeof message, MPI_BYTE, to, kTag, MPI_COMM_WORLD);
}

bool World::poll(int from, Message& message, int* sender) const {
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

World::World() = default;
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
