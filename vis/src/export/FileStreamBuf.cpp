// POSIX implementation of the error-recording file stream buffer.
#include "export/FileStreamBuf.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace seastate::vis::detail {

FileStreamBuf::FileStreamBuf(std::size_t capacity) : m_buffer(capacity) {
    setp(m_buffer.data(), m_buffer.data() + m_buffer.size());
}

FileStreamBuf::~FileStreamBuf() {
    if (m_fd >= 0) {
        ::close(m_fd);
    }
}

void FileStreamBuf::open(int fd) {
    if (m_fd >= 0) {
        ::close(m_fd);
    }
    m_error = 0;
    m_position = 0;
    m_end = 0;
    setp(m_buffer.data(), m_buffer.data() + m_buffer.size());
    m_fd = fd;
}

int FileStreamBuf::close(bool durable) {
    flushBuffer();
    if (m_fd < 0) {
        return m_error != 0 ? m_error : EBADF;
    }
    if (m_error == 0 && durable && ::fsync(m_fd) != 0) {
        m_error = errno;
    }
    if (::close(m_fd) != 0 && m_error == 0) {
        m_error = errno;
    }
    m_fd = -1;
    return m_error;
}

void FileStreamBuf::writeAll(const char* data, std::size_t count) {
    std::size_t offset = m_position;
    m_position += count;
    m_end = std::max(m_end, m_position);
    while (count > 0 && m_error == 0 && m_fd >= 0) {
        const ssize_t written = ::pwrite(m_fd, data, count, static_cast<off_t>(offset));
        if (written < 0) {
            if (errno != EINTR) {
                m_error = errno;
            }
            continue;
        }
        data += written;
        offset += static_cast<std::size_t>(written);
        count -= static_cast<std::size_t>(written);
    }
}

void FileStreamBuf::flushBuffer() {
    const auto pending = static_cast<std::size_t>(pptr() - pbase());
    if (pending > 0) {
        writeAll(pbase(), pending);
    }
    setp(m_buffer.data(), m_buffer.data() + m_buffer.size());
}

FileStreamBuf::int_type FileStreamBuf::overflow(int_type ch) {
    flushBuffer();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
        *pptr() = traits_type::to_char_type(ch);
        pbump(1);
    }
    return traits_type::not_eof(ch);
}

std::streamsize FileStreamBuf::xsputn(const char* data, std::streamsize count) {
    const auto n = static_cast<std::size_t>(count);
    if (n >= m_buffer.size() / 4) {
        // Large blocks (the base64 text) go straight to the file, without a copy.
        flushBuffer();
        writeAll(data, n);
        return count;
    }
    if (n > static_cast<std::size_t>(epptr() - pptr())) {
        flushBuffer();
    }
    std::memcpy(pptr(), data, n);
    pbump(static_cast<int>(n));
    return count;
}

int FileStreamBuf::sync() {
    flushBuffer();
    return 0;
}

FileStreamBuf::pos_type FileStreamBuf::seekoff(off_type offset, std::ios_base::seekdir dir,
                                               std::ios_base::openmode /*which*/) {
    const auto here =
        static_cast<off_type>(m_position + static_cast<std::size_t>(pptr() - pbase()));
    if (dir == std::ios_base::cur && offset == 0) {
        return {here}; // tellp()
    }
    flushBuffer();
    off_type target = offset;
    if (dir == std::ios_base::cur) {
        target += here;
    } else if (dir == std::ios_base::end) {
        target += static_cast<off_type>(m_end);
    }
    if (target < 0) {
        return {off_type(-1)};
    }
    m_position = static_cast<std::size_t>(target);
    return {target};
}

FileStreamBuf::pos_type FileStreamBuf::seekpos(pos_type position, std::ios_base::openmode which) {
    return seekoff(off_type(position), std::ios_base::beg, which);
}

} // namespace seastate::vis::detail
