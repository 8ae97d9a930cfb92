// Measured spectra from files: reading, gunzip, finding the directional companions.
#include <seastate/app/input/CappedFile.h>
#include <seastate/app/measured/MeasuredFiles.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <zlib.h>

namespace seastate::app {
namespace {

using core::SpectrumFileError;

bool isRegularFile(const std::filesystem::path& p) {
    std::error_code ec;
    return std::filesystem::is_regular_file(p, ec);
}

std::string gunzip(const std::string& data, const std::string& path, std::size_t maxBytes) {
    z_stream stream{};
    if (inflateInit2(&stream, 15 + 32) != Z_OK) { // 32: accept a gzip header
        throw SpectrumFileError(path, 0, "cannot start gzip decompression");
    }
    std::string out;
    char buffer[1 << 16];
    stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
    stream.avail_in = static_cast<uInt>(data.size());
    int status = Z_OK;
    while (status != Z_STREAM_END) {
        stream.next_out = reinterpret_cast<Bytef*>(buffer);
        stream.avail_out = sizeof buffer;
        status = inflate(&stream, Z_NO_FLUSH);
        if (status != Z_OK && status != Z_STREAM_END) {
            const std::string reason = status == Z_BUF_ERROR
                                           ? "the compressed data end early (a truncated file)"
                                           : (stream.msg != nullptr ? stream.msg : "corrupt data");
            inflateEnd(&stream);
            throw SpectrumFileError(path, 0, "cannot gunzip: " + reason);
        }
        out.append(buffer, sizeof buffer - stream.avail_out);
        if (out.size() > maxBytes) {
            inflateEnd(&stream);
            throw SpectrumFileError(path, 0,
                                    "expected at most " + std::to_string(maxBytes >> 20U) +
                                        " MiB of text, found more");
        }
        if (status == Z_STREAM_END && stream.avail_in > 0) {
            // Concatenated gzip members are valid gzip: go on with the next one.
            if (inflateReset(&stream) != Z_OK) {
                break;
            }
            status = Z_OK;
        }
    }
    inflateEnd(&stream);
    return out;
}

/// The companions of a density file, in the order alpha1, alpha2, r1, r2; empty if not all exist.
std::vector<std::string> companions(const std::string& path) {
    const std::filesystem::path p(path);
    const std::string name = p.filename().string();
    std::vector<std::string> names;
    const std::string realTime = ".data_spec";
    if (name.size() > realTime.size() &&
        name.compare(name.size() - realTime.size(), realTime.size(), realTime) == 0) {
        const std::string stem = name.substr(0, name.size() - realTime.size());
        for (const char* ext : {".swdir", ".swdir2", ".swr1", ".swr2"}) {
            names.push_back(stem + ext);
        }
    } else if (name.size() > 6 && name[5] == 'w') {
        for (const char letter : {'d', 'i', 'j', 'k'}) {
            std::string other = name;
            other[5] = letter;
            names.push_back(other);
        }
    }
    std::vector<std::string> found;
    for (const std::string& n : names) {
        const std::filesystem::path companion = p.parent_path() / n;
        if (!isRegularFile(companion)) {
            return {};
        }
        found.push_back(companion.string());
    }
    return found;
}

} // namespace

std::string readTextFile(const std::string& path, std::size_t maxBytes) {
    std::string content;
    try {
        content = readCappedFile(path, maxBytes);
    } catch (const CappedFileError& error) {
        switch (error.problem()) {
        case FileProblem::Missing:
            throw SpectrumFileError(path, 0, "expected a spectrum file, found no such file");
        case FileProblem::LinkLoop:
            throw SpectrumFileError(path, 0,
                                    "expected a spectrum file, found too many levels of symbolic "
                                    "links (a symbolic link loop)");
        case FileProblem::Unopenable:
            throw SpectrumFileError(path, 0, "cannot open the file (" + error.reason() + ")");
        case FileProblem::Directory:
            throw SpectrumFileError(path, 0, "expected a spectrum file, found a directory");
        case FileProblem::Special: // a device or pipe could block or never end
            throw SpectrumFileError(path, 0, "expected a spectrum file, found a special file");
        case FileProblem::TooLarge:
            throw SpectrumFileError(path, 0,
                                    "expected at most " + std::to_string(maxBytes >> 20U) +
                                        " MiB, found a larger file");
        case FileProblem::Unreadable:
            break;
        }
        throw SpectrumFileError(path, 0, "cannot read the file (" + error.reason() + ")");
    }
    if (content.size() >= 2 && static_cast<unsigned char>(content[0]) == 0x1f &&
        static_cast<unsigned char>(content[1]) == 0x8b) {
        content = gunzip(content, path, maxBytes);
    }
    if (content.find('\0') != std::string::npos) {
        throw SpectrumFileError(path, 0, "expected text, found binary data (a NUL byte)");
    }
    return content;
}

MeasuredSource::MeasuredSource(const std::string& path) {
    m_files.push_back(path);
    const std::string ext = std::filesystem::path(path).extension().string();
    const auto read = [this](const std::string& name) {
        std::string text = readTextFile(name);
        m_textBytes += static_cast<double>(text.size());
        return text;
    };
    if (ext == ".csv" || ext == ".CSV") {
        m_csv = true;
        m_table = core::parseSpectrumCsv(read(path), path);
        return;
    }
    m_ndbc.push_back(core::parseNdbcTable(read(path), path));
    for (const std::string& companion : companions(path)) {
        m_ndbc.push_back(core::parseNdbcTable(read(companion), companion));
        m_files.push_back(companion);
    }
}

std::shared_ptr<const core::MeasuredSpectrum> MeasuredSource::record(const std::string& time,
                                                                     core::BinEdges edges) const {
    if (m_csv) {
        if (!time.empty()) {
            throw SpectrumFileError(m_files.front(), 0,
                                    "a CSV spectrum holds one record: give no record time");
        }
        return std::make_shared<const core::MeasuredSpectrum>(m_table);
    }
    core::NdbcFiles files;
    files.density = &m_ndbc[0];
    if (m_ndbc.size() == 5) {
        files.alpha1 = &m_ndbc[1];
        files.alpha2 = &m_ndbc[2];
        files.r1 = &m_ndbc[3];
        files.r2 = &m_ndbc[4];
    }
    return std::make_shared<const core::MeasuredSpectrum>(core::ndbcRecord(files, time, edges));
}

std::vector<std::string> MeasuredSource::times() const {
    return m_csv ? std::vector<std::string>{""} : m_ndbc.front().times;
}

} // namespace seastate::app
