// Parsing measured spectra from the text of their files: NDBC buoy spectral files (real-time and
// historical formats) and plain CSV tables. The caller reads (and gunzips) the files; every
// function here works on text it is handed and names the file and line in its errors.
#pragma once

#include <seastate/core/common/Names.h>
#include <seastate/core/measured/MeasuredSpectrum.h>

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace seastate::core {

/// A measured-spectrum file that cannot be used. what() reads "FILE line N: WHAT" (or
/// "FILE: WHAT" for errors about the whole file).
class SpectrumFileError : public std::invalid_argument {
public:
    SpectrumFileError(const std::string& source, int line, const std::string& message);
    const std::string& source() const { return m_source; }
    /// 1-based line, 0 for the whole file.
    int line() const { return m_line; }

private:
    std::string m_source;
    int m_line;
};

/// SeaState direction theta (rad, toward, from +x toward +z, in [-pi, pi)) of waves coming from
/// the compass bearing `fromDeg` (deg, clockwise from true north). SeaState's axes for measured
/// seas: +x = east, +z = south, y up (right-handed), so theta = fromDeg + 90 deg.
double thetaFromNautical(double fromDeg);
/// The inverse: the compass bearing the waves come from (deg, in [0, 360)).
double nauticalFromTheta(double theta);

/// "YYYY-MM-DD hh:mm" from a time written with any separators ("2020-06-08 03:50",
/// "2020 06 08 03 50", "2020-06-08T03:50"); minutes may be left out. Throws
/// std::invalid_argument naming the text when it is not such a time.
std::string normaliseRecordTime(const std::string& text);

/// One NDBC spectral file: one row of values per record, with each record's frequencies.
struct NdbcTable {
    std::string source;                           ///< file name, for messages
    bool realTime = false;                        ///< `value (freq)` pairs (else historical)
    std::vector<std::string> times;               ///< "YYYY-MM-DD hh:mm" per record
    std::vector<int> lines;                       ///< 1-based line of each record
    std::vector<std::vector<double>> frequencies; ///< (Hz) per record, increasing
    std::vector<std::vector<double>> values;      ///< as written in the file, per record

    /// Index of the record at `time` (normalised), or of the first record when time is empty.
    /// Throws SpectrumFileError naming the file and its first and last record times.
    std::size_t find(const std::string& time) const;
};

/// Parses an NDBC spectral file's text: real-time (`.data_spec`, `.swdir`, `.swdir2`, `.swr1`,
/// `.swr2`: date, for `.data_spec` a separation frequency, then `value (freq)` pairs) or
/// historical (`w`, `d`, `i`, `j`, `k` files: a header of frequencies, then one row per record;
/// date `YY MM DD hh mm`, `YYYY MM DD hh` or with a two-digit year, which means 19YY).
/// Throws SpectrumFileError naming the line for a missing header, a bad number or date, a
/// short (truncated) or long row, or frequencies that do not increase.
NdbcTable parseNdbcTable(std::string_view text, const std::string& source);

/// The NDBC files of one station and period. Only `density` is required; the directional files
/// come as the four together or not at all.
struct NdbcFiles {
    const NdbcTable* density = nullptr; ///< spectral density S(f) (m^2/Hz)
    const NdbcTable* alpha1 = nullptr;  ///< mean direction (deg, coming from, clockwise from N)
    const NdbcTable* alpha2 = nullptr;  ///< principal direction (deg, coming from)
    const NdbcTable* r1 = nullptr;      ///< r1 (real-time 0..1, historical x100)
    const NdbcTable* r2 = nullptr;      ///< r2 (as r1)
};

/// How an NDBC record's bins get their widths.
enum class BinEdges {
    Midpoint, ///< edges at the midpoints between neighbouring frequencies (end bins mirrored)
    Ndbc,     ///< NDBC's published bandwidths (0.005, 0.01, 0.02 Hz) centred on each frequency
};

template <>
struct NameTable<BinEdges> {
    static constexpr const char* kWhat = "bin edges";
    static constexpr std::array<NamedValue<BinEdges>, 2> kTable{{
        {BinEdges::Midpoint, "midpoint", "midpoints between frequencies"},
        {BinEdges::Ndbc, "ndbc", "NDBC's published bandwidths"},
    }};
};

/// NDBC's published bandwidth (Hz) of the band centred at f (Hz), as NDBC's description of its
/// wave spectra tabulates it: 0.01 Hz for its lowest band (0.0201 Hz), 0.005 Hz up to 0.0925 Hz,
/// 0.01 Hz from 0.1 to 0.35 Hz and 0.02 Hz from 0.365 Hz on.
double ndbcBandwidth(double fHz);

/// Bins' widths from ndbcBandwidth (w in rad/s), each centred on its frequency unless that
/// overlaps the bin below, which NDBC's rounded real-time frequencies do by 0.0005 Hz (0.093
/// and 0.100 Hz): then it starts where that bin ends. Bins keep their frequency, density and
/// published width. Throws std::invalid_argument when a bin could not hold its frequency.
void setNdbcBandwidths(std::vector<MeasuredBin>& bins);

/// The record at `time` (empty: the density file's first record) as a measured spectrum:
/// w = 2 pi f, S(w) = S(f) / (2 pi), each bin from the midpoints between neighbouring
/// frequencies (the end bins mirror their inner half) or NDBC's bandwidths (`edges`),
/// directions mapped by thetaFromNautical.
/// A bin whose coefficients are missing (999) gets r1 = r2 = 0 (isotropic). Throws
/// SpectrumFileError when the record is missing from a file, when the files' frequencies differ
/// at that record (naming the file and line), or for a missing density (999) or a coefficient
/// outside [0, 1].
MeasuredSpectrum ndbcRecord(const NdbcFiles& files, const std::string& time,
                            BinEdges edges = BinEdges::Midpoint);

/// Parses a plain CSV spectrum. '#' lines are comments; the header is `f,S` (f in Hz, S in
/// m^2/Hz) or `w,S` (w in rad/s, S in m^2 s/rad), optionally followed by `direction_deg,
/// spread_deg` (SeaState's direction the waves travel toward, from +x toward +z) or
/// `dir_from_deg,spread_deg` (compass bearing they come from) (deg). Bins as for NDBC (midpoints),
/// at least two rows, frequencies increasing. Throws SpectrumFileError naming the line.
MeasuredSpectrum parseSpectrumCsv(std::string_view text, const std::string& source);

/// Bins' edges at the midpoints between neighbouring frequencies; the first and last bins are
/// symmetric about their frequency (a single bin is left unchanged). Frequencies must increase.
void setMidpointEdges(std::vector<MeasuredBin>& bins);

} // namespace seastate::core
