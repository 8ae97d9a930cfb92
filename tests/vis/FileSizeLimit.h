// A child process whose files may not grow past a limit: writes past it fail with EFBIG, like a
// full disk, and the limit does not touch the test runner.
#pragma once

#include <csignal>
#include <cstdlib>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace seastate::vis::test {

/// Runs `body` (returning the child's exit status, 0-255) in a child process whose files may not
/// grow past `bytes` (SIGXFSZ ignored, so a write past it fails with EFBIG). Returns that status,
/// or -1 when the child could not start or did not exit.
template <typename Body>
int exitStatusUnderFileSizeLimit(rlim_t bytes, Body body) {
    const pid_t child = ::fork();
    if (child < 0) {
        return -1;
    }
    if (child == 0) {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{bytes, bytes};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        std::_Exit(body());
    }
    int status = 0;
    if (::waitpid(child, &status, 0) != child || !WIFEXITED(status)) {
        return -1;
    }
    return WEXITSTATUS(status);
}

} // namespace seastate::vis::test
