// Reading measured spectra from files: NDBC buoy files (plain or gzip, with their directional
// companions found beside them) and CSV tables, into core::MeasuredSpectrum records. The file
// I/O and gunzip live here; the text is parsed by core (SpectrumText.h).
#pragma once

#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/measured/SpectrumText.h>

#include <memory>
#include <string>
#include <vector>

namespace seastate::app {

/// A measured source: the density file and the directional companions found for it, parsed.
class MeasuredSource {
public:
    /// Opens `path`: a `.csv` table (one record), or an NDBC spectral density file, real-time
    /// (`.data_spec`; companions `.swdir`, `.swdir2`, `.swr1`, `.swr2` beside it) or historical
    /// (`SSSSSw...`, e.g. `41010w2019.txt.gz`; companions with d, i, j, k in place of the w),
    /// each plain or gzip-compressed (by content). Companions are used when all four exist.
    /// Throws core::SpectrumFileError naming the file (and line) when a file is missing,
    /// unreadable, larger than 64 MiB uncompressed, truncated or malformed.
    explicit MeasuredSource(const std::string& path);

    /// The record at `time` ("YYYY-MM-DD hh:mm"; empty: the file's first record), an NDBC
    /// record's bins with `edges` (a CSV table keeps its midpoints). Throws
    /// core::SpectrumFileError when there is no such record or it is malformed, and
    /// std::invalid_argument for a time that cannot be read or NDBC bandwidths that overlap.
    std::shared_ptr<const core::MeasuredSpectrum>
    record(const std::string& time, core::BinEdges edges = core::BinEdges::Midpoint) const;

    /// The files in use (density first, then the companions if found).
    const std::vector<std::string>& files() const { return m_files; }
    /// Record times of the density file, in file order (one empty time for a CSV table).
    std::vector<std::string> times() const;
    /// The text read from the files, after decompression (bytes): what reading them costs
    /// (core::kBytesPerMeasuredTextByte per byte at the peak) however small the files are.
    double textBytes() const { return m_textBytes; }

private:
    bool m_csv = false;
    core::MeasuredSpectrum m_table;      ///< the CSV record
    std::vector<core::NdbcTable> m_ndbc; ///< density, then alpha1, alpha2, r1, r2 if found
    std::vector<std::string> m_files;
    double m_textBytes = 0.0;
};

/// The whole content of a file, gunzipped when it starts with the gzip magic bytes. Throws
/// core::SpectrumFileError(path, 0, ...) when the file is missing, a directory, unreadable, a
/// truncated or corrupt gzip stream, or more than maxBytes long (after decompression).
std::string readTextFile(const std::string& path, std::size_t maxBytes = 64U << 20U);

} // namespace seastate::app
