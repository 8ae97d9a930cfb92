// seastate: the command line of SeaState (app/cli/include/seastate/app/cli/Cli.h holds its parsing
// and dispatch).
#include <seastate/app/cli/AddressSpace.h>
#include <seastate/app/cli/Cli.h>
#include <seastate/app/cli/UsageError.h>
#include <seastate/vis/datasets/VtkMessages.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace {

/// Flushes standard output and turns a failed write (a full disk, /dev/full, a closed pipe) into
/// exit status 1 with a message, instead of a success with truncated output.
int finishOutput(int status) {
    if (status != seastate::app::kExitOk) {
        return status; // the command has reported its failure (possibly this very one)
    }
    errno = 0;
    std::cout.flush();
    const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
    if (!failed) {
        return status;
    }
    const int error = errno;
    std::cerr << "seastate: error: cannot write standard output: "
              << (error != 0 ? std::strerror(error) : "a write failed") << '\n';
    return seastate::app::kExitFailure;
}

} // namespace

int main(int argc, char** argv) {
    seastate::app::keepMallocToOneArenaUnderLimit();
    seastate::app::holdMemoryReserveUnderLimit();
    seastate::vis::discardVtkMessages();
    return finishOutput(seastate::app::runCli(argc, argv, std::cout, std::cerr));
}
