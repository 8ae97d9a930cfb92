// Runs the seastate executable as a child process with optional limits, for the run tests.
#pragma once

#include <string>
#include <sys/resource.h>
#include <sys/types.h>
#include <vector>

namespace seastate::test {

struct ProcessOptions {
    rlim_t fileSizeLimit = RLIM_INFINITY; ///< RLIMIT_FSIZE (bytes); SIGXFSZ is ignored then
    bool asNobody = false;                ///< when root: run as uid/gid 65534
    std::string stdoutPath;               ///< where stdout goes (/dev/null when empty)
    std::string stderrPath;               ///< where stderr goes (/dev/null when empty)
};

/// Starts seastate with `arguments`; returns the child's pid (-1 on failure).
pid_t startSeastate(const std::vector<std::string>& arguments, const ProcessOptions& options);

/// Waits for the child: its exit status, or 128 + the signal that killed it. With `peakKiB`, also
/// the child's peak resident set size (KiB, from wait4's rusage).
int waitExit(pid_t child, long* peakKiB = nullptr);

/// Runs seastate to completion; fills out/err with what it printed.
int runSeastate(const std::vector<std::string>& arguments, std::string& out, std::string& err,
                ProcessOptions options = {});

std::string readFile(const std::string& path);

} // namespace seastate::test
