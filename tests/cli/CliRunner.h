// Runs the seastate executable in a child process and captures its exit status and output.
#pragma once

#include <string>
#include <vector>

namespace seastate::test {

struct CliResult {
    int status = -1; ///< exit status (128 + signal when killed by a signal)
    std::string out; ///< standard output
    std::string err; ///< standard error
};

/// Runs `executable args...` without a shell, stdin closed, and waits for it.
CliResult runCli(const std::string& executable, const std::vector<std::string>& args);

/// Path of the seastate executable under test (set by CMake as SEASTATE_EXECUTABLE).
std::string seastateExecutable();

} // namespace seastate::test
