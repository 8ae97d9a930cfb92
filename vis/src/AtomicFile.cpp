// POSIX implementation of the write-to-temporary-then-rename helpers.
#include "AtomicFile.h"

#include <seastate/vis/WriteError.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace seastate::vis::detail {

std::string temporaryPath(const std::string& path) {
    return path + ".tmp";
}

std::string describeError(const std::string& what, const std::string& path, int error) {
    return what + " " + path + ": " + (error != 0 ? std::strerror(error) : "unknown error");
}

void removeQuietly(const std::string& path) noexcept {
    (void)::unlink(path.c_str());
}

void syncFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        throw WriteError(describeError("cannot open", path, errno));
    }
    if (::fsync(fd) != 0) {
        const int error = errno;
        ::close(fd);
        throw WriteError(describeError("cannot sync", path, error));
    }
    ::close(fd);
}

void syncDirectory(const std::string& directory) {
    const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        (void)::fsync(fd);
        ::close(fd);
    }
}

void commitFile(const std::string& from, const std::string& to) {
    if (std::rename(from.c_str(), to.c_str()) != 0) {
        const int error = errno;
        removeQuietly(from);
        throw WriteError(describeError("cannot rename " + from + " to", to, error));
    }
}

void writeFileAtomically(const std::string& path, const std::string& content, bool durable) {
    const std::string temporary = temporaryPath(path);
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        throw WriteError(describeError("cannot create", temporary, errno));
    }
    const char* data = content.data();
    std::size_t left = content.size();
    int error = 0;
    while (left > 0) {
        const ssize_t written = ::write(fd, data, left);
        if (written < 0) {
            if (errno == EINTR) {
                continue;
            }
            error = errno;
            break;
        }
        data += written;
        left -= static_cast<std::size_t>(written);
    }
    if (error == 0 && durable && ::fsync(fd) != 0) {
        error = errno;
    }
    if (::close(fd) != 0 && error == 0) {
        error = errno;
    }
    if (error != 0) {
        removeQuietly(temporary);
        throw WriteError(describeError("cannot write", path, error));
    }
    commitFile(temporary, path);
}

} // namespace seastate::vis::detail
