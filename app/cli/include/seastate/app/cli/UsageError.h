// The error the command line reports as bad input (exit status 2, one line on stderr).
#pragma once

#include <stdexcept>
#include <string>

namespace seastate::app {

/// Bad input from the user: an option out of range, an unknown model, an unreadable file.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Ends the program with `status` after the command has reported what happened itself (for
/// example 130 after SIGINT, or 1 after a write error it has explained).
class ExitStatus : public std::exception {
public:
    explicit ExitStatus(int status) : m_status(status) {}
    int status() const { return m_status; }
    const char* what() const noexcept override { return "exit status"; }

private:
    int m_status;
};

/// Exit statuses of the seastate command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1; ///< the work failed (for example a write error)
inline constexpr int kExitUsage = 2;   ///< bad input; nothing was written

} // namespace seastate::app
