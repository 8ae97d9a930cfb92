// POSIX implementation of the growing CSV table.
#include "CsvAppender.h"

#include "AtomicFile.h"

#include <seastate/vis/WriteError.h>

#include <cerrno>
#include <fcntl.h>
#include <unistd.h>
#include <utility>

namespace seastate::vis::detail {

CsvAppender::CsvAppender(std::string path, const std::string& header) : m_path(std::move(path)) {
    const std::string temporary = temporaryPath(m_path);
    m_fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (m_fd < 0) {
        throw WriteError(describeError("cannot create", temporary, errno));
    }
    try {
        append(header + "\n");
    } catch (...) {
        ::close(m_fd);
        m_fd = -1;
        removeQuietly(temporary);
        throw;
    }
}

CsvAppender::~CsvAppender() {
    if (m_fd >= 0) {
        try {
            close(false);
        } catch (...) { // NOLINT(bugprone-empty-catch): a destructor must not throw
        }
    }
}

void CsvAppender::append(const std::string& chunk) {
    if (m_fd < 0) {
        throw WriteError("cannot write " + m_path + ": the table is already closed");
    }
    const char* data = chunk.data();
    std::size_t left = chunk.size();
    while (left > 0) {
        const ssize_t written = ::write(m_fd, data, left);
        if (written < 0) {
            if (errno == EINTR) {
                continue;
            }
            const int error = errno;
            // Cut a partial frame so the table stays a whole number of frames.
            truncate(m_size);
            throw WriteError(describeError("cannot write", m_path, error));
        }
        data += written;
        left -= static_cast<std::size_t>(written);
    }
    m_size += chunk.size();
}

void CsvAppender::truncate(std::uint64_t size) noexcept {
    if (m_fd >= 0 && size <= m_size && ::ftruncate(m_fd, static_cast<off_t>(size)) == 0) {
        (void)::lseek(m_fd, static_cast<off_t>(size), SEEK_SET);
        m_size = size;
    }
}

void CsvAppender::close(bool durable) {
    if (m_fd < 0) {
        return;
    }
    const std::string temporary = temporaryPath(m_path);
    int error = 0;
    if (durable && ::fsync(m_fd) != 0) {
        error = errno;
    }
    if (::close(m_fd) != 0 && error == 0) {
        error = errno;
    }
    m_fd = -1;
    if (error != 0) {
        removeQuietly(temporary);
        throw WriteError(describeError("cannot write", m_path, error));
    }
    commitFile(temporary, m_path);
}

} // namespace seastate::vis::detail
