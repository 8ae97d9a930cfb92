// A seekable output stream buffer on a POSIX file descriptor (VTK seeks back to fill in the
// compression headers) that never reports failure to its ostream:
// it records the first write error instead, so VTK's writers never take their (crashing, in VTK
// 9.1 inline mode) out-of-disk-space path, and SeaState reports the error itself.
#pragma once

#include <cstddef>
#include <streambuf>
#include <string>
#include <vector>

namespace seastate::vis::detail {

class FileStreamBuf : public std::streambuf {
public:
    explicit FileStreamBuf(std::size_t capacity = std::size_t{1} << 18U);
    ~FileStreamBuf() override;
    FileStreamBuf(const FileStreamBuf&) = delete;
    FileStreamBuf& operator=(const FileStreamBuf&) = delete;

    /// Writes to the new, empty file `fd` from now on, and closes it in close().
    void open(int fd);
    /// Flushes, fsyncs when `durable`, closes. Returns the first error (errno), 0 on success.
    int close(bool durable);
    /// The first errno of a failed open or write, 0 if none.
    int error() const { return m_error; }

protected:
    int_type overflow(int_type ch) override;
    std::streamsize xsputn(const char* data, std::streamsize count) override;
    int sync() override;
    pos_type seekoff(off_type offset, std::ios_base::seekdir dir,
                     std::ios_base::openmode which) override;
    pos_type seekpos(pos_type position, std::ios_base::openmode which) override;

private:
    void flushBuffer();
    /// pwrite at m_position, advancing it; records the first error and drops data after it.
    void writeAll(const char* data, std::size_t count);

    std::vector<char> m_buffer;
    int m_fd = -1;
    int m_error = 0;
    std::size_t m_position = 0; ///< file offset of the buffer's first byte
    std::size_t m_end = 0;      ///< file size so far
};

} // namespace seastate::vis::detail
