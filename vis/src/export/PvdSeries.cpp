// Writes ParaView .pvd collections, growing them in place (PvdSeries.h).
#include "export/PvdSeries.h"

#include "export/OutputFolder.h"

#include <seastate/vis/export/WriteError.h>

#include <vtkEndian.h> // VTK_WORDS_BIGENDIAN

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>
#include <utility>

namespace seastate::vis::detail {
namespace {

#ifdef VTK_WORDS_BIGENDIAN
constexpr const char* kHead =
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
    "byte_order=\"BigEndian\">\n  <Collection>\n";
#else
constexpr const char* kHead =
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
    "byte_order=\"LittleEndian\">\n  <Collection>\n";
#endif
constexpr const char* kTail = "  </Collection>\n</VTKFile>\n";

/// `text` as an XML attribute value.
std::string escaped(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

} // namespace

PvdSeries::PvdSeries(const OutputFolder& folder, std::string name)
    : m_folder(folder), m_name(std::move(name)) {}

PvdSeries::~PvdSeries() {
    if (m_fd >= 0) {
        ::close(m_fd);
    }
}

void PvdSeries::add(double time, const std::string& file) {
    // The shortest text that reads back as the same double (std::to_chars' round-trip form).
    char timestep[32];
    const std::to_chars_result end = std::to_chars(timestep, timestep + sizeof timestep, time);
    m_pending.push_back(std::string(R"(    <DataSet timestep=")") + std::string(timestep, end.ptr) +
                        R"(" part="0" file=")" + escaped(file) + "\"/>\n");
}

void PvdSeries::removeLast() {
    if (!m_pending.empty()) {
        m_pending.pop_back();
    } else if (!m_written.empty()) {
        m_listedEnd = m_written.back(); // the next write puts the tail there
        m_written.pop_back();
    }
}

void PvdSeries::restoreTail() noexcept {
    // The old tail where it was, blanks up to the old size, and the file cut back to it: every
    // byte of this lies inside what the file held before.
    std::string tail = kTail;
    if (m_fileSize > m_listedEnd + tail.size()) {
        tail.append(static_cast<std::size_t>(m_fileSize - m_listedEnd - tail.size()), ' ');
    }
    (void)writeAllAt(m_fd, tail.data(), tail.size(), m_listedEnd);
    (void)::ftruncate(m_fd, static_cast<off_t>(m_fileSize));
}

void PvdSeries::write(bool durable) {
    if (m_fd < 0) {
        // The first time whole, via a temporary renamed over an earlier run's index.
        std::string text = kHead;
        std::vector<std::uint64_t> starts;
        for (const std::string& line : m_pending) {
            starts.push_back(text.size());
            text += line;
        }
        const std::uint64_t listedEnd = text.size();
        text += kTail;
        m_fd = m_folder.writeAtomicallyKeepOpen(m_name, text, durable);
        m_written = std::move(starts);
        m_pending.clear();
        m_listedEnd = listedEnd;
        m_fileSize = text.size();
        return;
    }
    std::string chunk;
    std::vector<std::uint64_t> starts;
    for (const std::string& line : m_pending) {
        starts.push_back(m_listedEnd + chunk.size());
        chunk += line;
    }
    const std::uint64_t listedEnd = m_listedEnd + chunk.size();
    chunk += kTail;
    const std::uint64_t end = m_listedEnd + chunk.size();
    if (end < m_fileSize) {
        // Shorter than before (a frame dropped after a failure): blanks after the root element
        // are XML whitespace, so the file stays valid without a truncation in between.
        chunk.append(static_cast<std::size_t>(m_fileSize - end), ' ');
    }
    // Checked first, so that a full disk or a file-size limit fails before a byte of the index
    // changes: the limit (a reservation beyond it succeeds, the write would stop short there),
    // then the blocks, reserved.
    int error = 0;
    rlimit limit{};
    if (end > m_fileSize && ::getrlimit(RLIMIT_FSIZE, &limit) == 0 &&
        limit.rlim_cur != RLIM_INFINITY && end > static_cast<std::uint64_t>(limit.rlim_cur)) {
        error = EFBIG;
    }
    if (error == 0 && end > m_fileSize &&
        ::fallocate(m_fd, FALLOC_FL_KEEP_SIZE, static_cast<off_t>(m_fileSize),
                    static_cast<off_t>(end - m_fileSize)) != 0 &&
        errno != EOPNOTSUPP) {
        error = errno;
    }
    if (error == 0) {
        error = writeAllAt(m_fd, chunk.data(), chunk.size(), m_listedEnd);
        if (error != 0) {
            restoreTail(); // a write stopped short: the old index back, as far as it goes
        }
    }
    if (error == 0 && durable && ::fdatasync(m_fd) != 0) {
        error = errno;
    }
    if (error != 0) {
        throw WriteError(describeError("cannot write", m_folder.describe(m_name), error));
    }
    m_written.insert(m_written.end(), starts.begin(), starts.end());
    m_pending.clear();
    m_listedEnd = listedEnd;
    m_fileSize = std::max(m_fileSize, m_listedEnd + chunk.size());
}

} // namespace seastate::vis::detail
