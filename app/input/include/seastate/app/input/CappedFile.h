// The one reader of whole input files (scenario files, measured spectra, stats records): a
// regular file of at most a given size, opened once and checked on the open descriptor, so that
// nothing can swap the file between a check and the read.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace seastate::app {

/// Why a file could not be read; each reader words its own message from it.
enum class FileProblem {
    Missing,    ///< no such file (or a dangling link)
    LinkLoop,   ///< too many levels of symbolic links
    Unopenable, ///< open(2) failed otherwise (permissions, ...): `reason` says why
    Directory,  ///< a directory
    Special,    ///< a FIFO, device or socket: `kind` says which
    TooLarge,   ///< more than the cap
    Unreadable, ///< read(2) failed: `reason` says why
};

class CappedFileError : public std::runtime_error {
public:
    CappedFileError(FileProblem problem, std::string kind, std::string reason);
    FileProblem problem() const { return m_problem; }
    /// What the file is, for "found ...": "a directory", "a FIFO (named pipe), not a regular
    /// file", ...; empty unless problem() is Directory or Special.
    const std::string& kind() const { return m_kind; }
    /// strerror's text for Unopenable and Unreadable; empty otherwise.
    const std::string& reason() const { return m_reason; }

private:
    FileProblem m_problem;
    std::string m_kind;
    std::string m_reason;
};

/// The whole content of the regular file `path`, of at most maxBytes (bytes). Opened without
/// blocking (a FIFO never waits for a writer) and without becoming a controlling terminal; the
/// size is checked before and while reading, so a file that grows cannot exceed the cap in
/// memory. Throws CappedFileError.
std::string readCappedFile(const std::string& path, std::size_t maxBytes);

} // namespace seastate::app
