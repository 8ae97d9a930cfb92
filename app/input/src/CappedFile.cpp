// Whole input files read under a size cap (CappedFile.h).
#include <seastate/app/input/CappedFile.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace seastate::app {
namespace {

/// A file descriptor closed when it goes out of scope.
class FileDescriptor {
public:
    explicit FileDescriptor(int fd) : m_fd(fd) {}
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    ~FileDescriptor() {
        if (m_fd >= 0) {
            ::close(m_fd);
        }
    }
    int get() const { return m_fd; }

private:
    int m_fd;
};

/// What a file that is not a regular file is, for "found ...".
std::string kindOf(mode_t mode) {
    if (S_ISDIR(mode)) {
        return "a directory";
    }
    if (S_ISFIFO(mode)) {
        return "a FIFO (named pipe), not a regular file";
    }
    if (S_ISCHR(mode)) {
        return "a character device, not a regular file";
    }
    if (S_ISBLK(mode)) {
        return "a block device, not a regular file";
    }
    if (S_ISSOCK(mode)) {
        return "a socket, not a regular file";
    }
    return "something that is not a regular file";
}

[[noreturn]] void failToOpen(int error) {
    if (error == ENOENT) {
        throw CappedFileError(FileProblem::Missing, "", "");
    }
    if (error == ELOOP) {
        throw CappedFileError(FileProblem::LinkLoop, "", "");
    }
    throw CappedFileError(FileProblem::Unopenable, "", std::strerror(error));
}

} // namespace

CappedFileError::CappedFileError(FileProblem problem, std::string kind, std::string reason)
    : std::runtime_error("cannot read the file"), m_problem(problem), m_kind(std::move(kind)),
      m_reason(std::move(reason)) {}

std::string readCappedFile(const std::string& path, std::size_t maxBytes) {
    // O_NONBLOCK: opening a FIFO must not wait for a writer; O_NOCTTY: a terminal stays ours.
    const FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
    if (fd.get() < 0) {
        failToOpen(errno);
    }
    struct stat status {};
    if (::fstat(fd.get(), &status) != 0) {
        failToOpen(errno);
    }
    if (!S_ISREG(status.st_mode)) {
        throw CappedFileError(S_ISDIR(status.st_mode) ? FileProblem::Directory
                                                      : FileProblem::Special,
                              kindOf(status.st_mode), "");
    }
    if (static_cast<std::uintmax_t>(status.st_size) > maxBytes) {
        throw CappedFileError(FileProblem::TooLarge, "", "");
    }
    // Read at most one byte past the cap: the file may grow while it is read.
    std::string content(static_cast<std::size_t>(status.st_size) + 1, '\0');
    std::size_t got = 0;
    while (got <= maxBytes) {
        if (got == content.size()) {
            content.resize(std::min(2 * content.size(), maxBytes + 1));
        }
        const ssize_t n = ::read(fd.get(), content.data() + got, content.size() - got);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n < 0) {
            throw CappedFileError(FileProblem::Unreadable, "", std::strerror(errno));
        }
        if (n == 0) {
            break;
        }
        got += static_cast<std::size_t>(n);
    }
    if (got > maxBytes) {
        throw CappedFileError(FileProblem::TooLarge, "", "");
    }
    content.resize(got);
    return content;
}

} // namespace seastate::app
