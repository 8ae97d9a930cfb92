// The address-space limit (RLIMIT_AS, `ulimit -v`) of the process, checked before a run starts.
// Under such a limit an allocation can fail anywhere, also inside VTK, which does not check all of
// its allocations: a run that would not fit is refused before it writes anything.
#pragma once

#include <optional>

namespace seastate::app {

/// The soft address-space limit (bytes), or nothing when there is none.
std::optional<double> addressSpaceLimit();

/// Under an address-space limit, keeps glibc's malloc to one arena: each further arena reserves
/// 64 MiB of address space for itself, which makes what a run can use depend on how its threads
/// happen to meet in malloc. Call it once, before any thread starts.
void keepMallocToOneArenaUnderLimit();

/// Under an address-space limit, maps a reserve of address space that the first failed allocation
/// gives back before it throws std::bad_alloc (a new_handler): nlohmann::json's destructor
/// allocates, and without room for it a document dropped while a bad_alloc unwinds would end the
/// program (std::terminate) instead of the one-line "out of memory" and exit status 1. A scenario
/// document holds at most 500000 values (ScenarioJson), whose destruction needs under 8 MB. Call
/// it once, at the start.
void holdMemoryReserveUnderLimit();

/// Throws std::runtime_error (a line that names both figures) when `runBytes` more memory, on
/// `threads` more threads, does not fit under the address-space limit with what the process
/// already maps. `runBytes` is the growth of a run's memory (ResourceEstimate::bytes less its
/// base). Gives the reserve of holdMemoryReserveUnderLimit() back first: a run keeps no JSON
/// document, and counts every byte it maps.
void checkAddressSpace(double runBytes, int threads);

} // namespace seastate::app
