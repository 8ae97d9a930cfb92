// POSIX implementation of the growing CSV table.
#include "export/CsvAppender.h"

#include "export/OutputFolder.h"

#include <seastate/vis/export/WriteError.h>

#include <cerrno>
#include <fcntl.h>
#include <unistd.h>
#include <utility>

namespace seastate::vis::detail {

CsvAppender::CsvAppender(const OutputFolder& folder, std::string name, const std::string& header)
    : m_folder(folder), m_name(std::move(name)) {
    m_fd = m_folder.createTemporary(m_name, m_temporary);
    try {
        append(header + "\n");
    } catch (...) {
        ::close(m_fd);
        m_fd = -1;
        m_folder.removeQuietly(m_temporary);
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
        throw WriteError("cannot write " + m_folder.describe(m_name) +
                         ": the table is already closed");
    }
    const int error = writeAll(m_fd, chunk.data(), chunk.size());
    if (error != 0) {
        // Cut a partial frame so the table stays a whole number of frames.
        truncate(m_size);
        throw WriteError(describeError("cannot write", m_folder.describe(m_name), error));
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
    int error = 0;
    if (durable && ::fsync(m_fd) != 0) {
        error = errno;
    }
    if (::close(m_fd) != 0 && error == 0) {
        error = errno;
    }
    m_fd = -1;
    if (error != 0) {
        m_folder.removeQuietly(m_temporary);
        throw WriteError(describeError("cannot write", m_folder.describe(m_name), error));
    }
    m_folder.rename(m_temporary, m_name);
}

} // namespace seastate::vis::detail
