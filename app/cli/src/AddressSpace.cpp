#include <seastate/app/cli/AddressSpace.h>

#include <cstdio>
#include <malloc.h>
#include <new>
#include <stdexcept>
#include <string>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

namespace seastate::app {
namespace {

/// Address space held besides the estimated memory: VTK's and the C++ runtime's first-touch
/// allocations, zlib's state per compressing thread, and fragmentation; and a share of the run's
/// own memory, whose estimate is good to about 20 % (tests/cli/MemoryEstimateTest.cpp). Measured
/// (docs/limits.md): a 256-cell, 4-level run with every array and zlib runs from 241 MB and is
/// asked for 257 MB; a 512-cell, 3-level one with lz4 failed from 463 MB down and is asked for
/// 489 MB.
constexpr double kMarginBytes = 24.0e6;
constexpr double kMarginShare = 0.15;

/// The mapped size of this process (bytes), from /proc/self/statm; 0 if it cannot be read.
double mappedBytes() {
    std::FILE* file = std::fopen("/proc/self/statm", "re");
    if (file == nullptr) {
        return 0.0;
    }
    unsigned long pages = 0;
    const bool read = std::fscanf(file, "%lu", &pages) == 1;
    std::fclose(file);
    return read ? static_cast<double>(pages) * static_cast<double>(::sysconf(_SC_PAGESIZE)) : 0.0;
}

/// The stack size of a new thread (bytes): glibc takes RLIMIT_STACK, or 8 MiB when unlimited.
double threadStackBytes() {
    rlimit stack{};
    constexpr double kDefault = 8.0 * 1024.0 * 1024.0;
    if (::getrlimit(RLIMIT_STACK, &stack) != 0 || stack.rlim_cur == RLIM_INFINITY) {
        return kDefault;
    }
    return static_cast<double>(stack.rlim_cur);
}

/// The reserve of holdMemoryReserveUnderLimit(): up to 16 MiB of address space (less when the
/// limit leaves no room for that), mapped and never touched, so that it costs no memory, only room
/// under the limit.
constexpr std::size_t kReserveBytes = std::size_t{16} << 20U;
constexpr std::size_t kLeastReserveBytes = std::size_t{1} << 20U;
void* g_reserve = nullptr;
std::size_t g_reserveBytes = 0;

void releaseReserve() noexcept {
    if (g_reserve != nullptr) {
        ::munmap(g_reserve, g_reserveBytes);
        g_reserve = nullptr;
    }
}

/// The new_handler: the first failed allocation gives the reserve back and fails (rather than
/// retry, which could use the reserve up before the unwinding that needs it).
void onAllocationFailure() {
    std::set_new_handler(nullptr);
    releaseReserve();
    throw std::bad_alloc();
}

std::string megabytes(double bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0f MB", bytes / 1.0e6);
    return text;
}

} // namespace

std::optional<double> addressSpaceLimit() {
    rlimit limit{};
    if (::getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) {
        return std::nullopt;
    }
    return static_cast<double>(limit.rlim_cur);
}

void keepMallocToOneArenaUnderLimit() {
    if (addressSpaceLimit()) {
        (void)::mallopt(M_ARENA_MAX, 1);
    }
}

void holdMemoryReserveUnderLimit() {
    if (!addressSpaceLimit() || g_reserve != nullptr) {
        return;
    }
    for (std::size_t bytes = kReserveBytes; bytes >= kLeastReserveBytes; bytes /= 2) {
        void* reserve =
            ::mmap(nullptr, bytes, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
        if (reserve != MAP_FAILED) {
            g_reserve = reserve;
            g_reserveBytes = bytes;
            std::set_new_handler(onAllocationFailure);
            return;
        }
    }
}

void checkAddressSpace(double runBytes, int threads) {
    std::set_new_handler(nullptr);
    releaseReserve();
    const std::optional<double> limit = addressSpaceLimit();
    if (!limit) {
        return;
    }
    const double needed = mappedBytes() + (1.0 + kMarginShare) * runBytes +
                          static_cast<double>(threads) * threadStackBytes() + kMarginBytes;
    if (needed > *limit) {
        throw std::runtime_error("this run needs about " + megabytes(needed) +
                                 " of virtual memory and the address-space limit (ulimit -v) is " +
                                 megabytes(*limit) + "; nothing was written");
    }
}

} // namespace seastate::app
