// Parsing NDBC spectral files and CSV spectra from text (see SpectrumText.h).
#include <seastate/core/common/Angles.h>
#include <seastate/core/common/CsvText.h>
#include <seastate/core/common/NumberText.h>
#include <seastate/core/common/Quoted.h>
#include <seastate/core/measured/SpectrumText.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

namespace seastate::core {
namespace {

std::string composeMessage(const std::string& source, int line, const std::string& message) {
    return line > 0 ? source + " line " + std::to_string(line) + ": " + message
                    : source + ": " + message;
}

std::vector<std::string> splitWhitespace(const std::string& line) {
    std::vector<std::string> tokens;
    std::istringstream in(line);
    std::string token;
    while (in >> token) {
        tokens.push_back(token);
    }
    return tokens;
}

/// The whole token as a finite plain decimal number (readDecimal: no hex, inf or nan), or false.
bool toNumber(const std::string& text, double& value) {
    return readDecimal(text, value);
}

double number(const std::string& text, const std::string& source, int line,
              const std::string& what) {
    double value = 0.0;
    if (!toNumber(text, value)) {
        throw SpectrumFileError(source, line,
                                "expected a number for " + what + ", found " + quoteToken(text));
    }
    return value;
}

std::string formatTime(int year, int month, int day, int hour, int minute) {
    char text[32];
    std::snprintf(text, sizeof text, "%04d-%02d-%02d %02d:%02d", year, month, day, hour, minute);
    return text;
}

/// Checks and formats a date; false when a field is out of range.
bool makeTime(const std::vector<double>& fields, std::string& out) {
    if (fields.size() < 4 || fields.size() > 5) {
        return false;
    }
    for (double f : fields) {
        if (f != std::floor(f)) {
            return false;
        }
    }
    int year = static_cast<int>(fields[0]);
    if (year >= 0 && year < 100) {
        year += 1900; // NDBC's files before 1999 give a two-digit year
    }
    const int month = static_cast<int>(fields[1]);
    const int day = static_cast<int>(fields[2]);
    const int hour = static_cast<int>(fields[3]);
    const int minute = fields.size() == 5 ? static_cast<int>(fields[4]) : 0;
    if (year < 1900 || year > 9999 || month < 1 || month > 12 || day < 1 || day > 31 || hour < 0 ||
        hour > 23 || minute < 0 || minute > 59) {
        return false;
    }
    out = formatTime(year, month, day, hour, minute);
    return true;
}

bool isDateColumn(std::string name) {
    if (!name.empty() && name[0] == '#') {
        name.erase(0, 1);
    }
    return name == "YY" || name == "YYYY" || name == "MM" || name == "DD" || name == "hh" ||
           name == "mm";
}

void requireIncreasing(const std::vector<double>& f, const std::string& source, int line) {
    for (std::size_t i = 0; i < f.size(); ++i) {
        if (!(f[i] > 0.0) || (i > 0 && !(f[i] > f[i - 1]))) {
            throw SpectrumFileError(source, line,
                                    "expected frequencies > 0 Hz in increasing order, found " +
                                        std::to_string(f[i]) + " Hz at position " +
                                        std::to_string(i + 1));
        }
    }
}

/// NDBC marks a missing value with 999 (999.0, 999.00) or more.
bool missing(double value) {
    return value >= 998.5;
}

} // namespace

SpectrumFileError::SpectrumFileError(const std::string& source, int line,
                                     const std::string& message)
    : std::invalid_argument(composeMessage(source, line, message)), m_source(source), m_line(line) {
}

double thetaFromNautical(double fromDeg) {
    return wrapAngle(degToRad(fromDeg + 90.0));
}

double nauticalFromTheta(double theta) {
    double deg = std::fmod(radToDeg(theta) - 90.0, 360.0);
    if (deg < 0.0) {
        deg += 360.0;
    }
    return deg >= 360.0 ? 0.0 : deg;
}

std::string normaliseRecordTime(const std::string& text) {
    std::vector<double> fields;
    std::string digits;
    for (std::size_t i = 0; i <= text.size(); ++i) {
        const char c = i < text.size() ? text[i] : ' ';
        if (std::isdigit(static_cast<unsigned char>(c)) != 0) {
            digits += c;
        } else {
            if (!digits.empty()) {
                // A field of more than 4 digits is no part of a date (and would overflow stod).
                double field = -1.0;
                if (digits.size() > 4 || !readDecimal(digits, field)) {
                    field = -1.0;
                }
                fields.push_back(field);
                digits.clear();
            }
            if (c != ' ' && c != '-' && c != ':' && c != 'T' && c != '/' && c != '_' && c != 'Z') {
                fields.clear();
                break;
            }
        }
    }
    std::string out;
    if (!makeTime(fields, out) || fields[0] < 1000.0) {
        throw std::invalid_argument("record time must look like \"YYYY-MM-DD hh:mm\" (got " +
                                    quoteToken(text) + ")");
    }
    return out;
}

std::size_t NdbcTable::find(const std::string& time) const {
    if (times.empty()) {
        throw SpectrumFileError(source, 0, "expected at least one record, found none");
    }
    if (time.empty()) {
        return 0;
    }
    const std::string wanted = normaliseRecordTime(time);
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (times[i] == wanted) {
            return i;
        }
    }
    throw SpectrumFileError(source, 0,
                            "no record at " + wanted + " (the file has " +
                                std::to_string(times.size()) + " records, from " + times.front() +
                                " to " + times.back() + ")");
}

namespace {

/// What an NDBC header says about the records that follow it.
struct NdbcLayout {
    std::size_t dateColumns = 0;
    bool separationColumn = false;         ///< real-time .data_spec: Sep_Freq after the date
    std::vector<double> headerFrequencies; ///< historical files: the frequencies of every record
};

/// The header line (its tokens); sets table.realTime. Throws SpectrumFileError.
NdbcLayout parseNdbcHeader(const std::vector<std::string>& tokens, const std::string& line,
                           const std::string& source, int lineNumber, NdbcTable& table) {
    NdbcLayout layout;
    for (const std::string& t : tokens) {
        if (!isDateColumn(t)) {
            break;
        }
        ++layout.dateColumns;
    }
    if (layout.dateColumns < 4 || layout.dateColumns > 5) {
        throw SpectrumFileError(source, lineNumber,
                                "expected an NDBC header starting with the date columns "
                                "(#YY MM DD hh mm or YYYY MM DD hh), found " +
                                    quoteToken(line));
    }
    table.realTime = line.find("(freq") != std::string::npos;
    if (table.realTime) {
        layout.separationColumn =
            layout.dateColumns < tokens.size() && tokens[layout.dateColumns] == "Sep_Freq";
        return layout;
    }
    for (std::size_t i = layout.dateColumns; i < tokens.size(); ++i) {
        layout.headerFrequencies.push_back(
            number(tokens[i], source, lineNumber, "a frequency (Hz) of the header"));
    }
    if (layout.headerFrequencies.size() < 2) {
        throw SpectrumFileError(source, lineNumber,
                                "expected at least two frequencies in the header");
    }
    requireIncreasing(layout.headerFrequencies, source, lineNumber);
    return layout;
}

/// The record time of a record line ("YYYY-MM-DD hh:mm"). Throws SpectrumFileError.
std::string ndbcRecordTime(const std::vector<std::string>& tokens, const std::string& line,
                           std::size_t dateColumns, const std::string& source, int lineNumber) {
    if (tokens.size() < dateColumns) {
        throw SpectrumFileError(source, lineNumber,
                                "expected a record (date and values), found a truncated line");
    }
    std::vector<double> date;
    for (std::size_t i = 0; i < dateColumns; ++i) {
        date.push_back(number(tokens[i], source, lineNumber, "the date"));
    }
    std::string time;
    if (!makeTime(date, time)) {
        throw SpectrumFileError(source, lineNumber,
                                "expected a valid date and time, found " +
                                    quoteToken(line.substr(0, 16)));
    }
    return time;
}

/// A real-time record's `value (frequency)` pairs after the date (and separation frequency).
/// Throws SpectrumFileError.
void realTimeValues(const std::vector<std::string>& tokens, const NdbcLayout& layout,
                    const std::string& source, int lineNumber, std::vector<double>& frequencies,
                    std::vector<double>& values) {
    std::size_t first = layout.dateColumns;
    if (layout.separationColumn) {
        if (tokens.size() <= first) {
            throw SpectrumFileError(source, lineNumber,
                                    "expected the separation frequency and values, found "
                                    "a truncated line");
        }
        number(tokens[first], source, lineNumber, "the separation frequency");
        ++first;
    }
    if ((tokens.size() - first) % 2 != 0) {
        throw SpectrumFileError(source, lineNumber,
                                "expected `value (frequency)` pairs, found an odd number "
                                "of fields (a truncated line?)");
    }
    for (std::size_t i = first; i < tokens.size(); i += 2) {
        values.push_back(number(tokens[i], source, lineNumber, "a value"));
        const std::string& f = tokens[i + 1];
        if (f.size() < 3 || f.front() != '(' || f.back() != ')') {
            throw SpectrumFileError(source, lineNumber,
                                    "expected a frequency in brackets, found " + quoteToken(f) +
                                        " (a truncated line?)");
        }
        frequencies.push_back(
            number(f.substr(1, f.size() - 2), source, lineNumber, "a frequency (Hz)"));
    }
    if (frequencies.size() < 2) {
        throw SpectrumFileError(source, lineNumber,
                                "expected at least two `value (frequency)` pairs");
    }
    requireIncreasing(frequencies, source, lineNumber);
}

/// A historical record's values, one per frequency of the header. Throws SpectrumFileError.
void historicalValues(const std::vector<std::string>& tokens, const NdbcLayout& layout,
                      const std::string& source, int lineNumber, std::vector<double>& frequencies,
                      std::vector<double>& values) {
    const std::size_t first = layout.dateColumns;
    const std::size_t found = tokens.size() - first;
    if (found != layout.headerFrequencies.size()) {
        throw SpectrumFileError(
            source, lineNumber,
            "expected " + std::to_string(layout.headerFrequencies.size()) +
                " values (one per frequency of the header), found " + std::to_string(found) +
                (found < layout.headerFrequencies.size() ? " (truncated)" : ""));
    }
    for (std::size_t i = first; i < tokens.size(); ++i) {
        values.push_back(number(tokens[i], source, lineNumber, "a value"));
    }
    frequencies = layout.headerFrequencies;
}

} // namespace

NdbcTable parseNdbcTable(std::string_view text, const std::string& source) {
    NdbcTable table;
    table.source = source;
    std::istringstream in{std::string(text)};
    std::string line;
    int lineNumber = 0;
    std::optional<NdbcLayout> layout; // set by the header
    while (std::getline(in, line)) {
        ++lineNumber;
        if (!line.empty() && line.back() == '\r') {
            line.pop_back();
        }
        const std::vector<std::string> tokens = splitWhitespace(line);
        if (tokens.empty()) {
            continue;
        }
        if (!layout) {
            layout = parseNdbcHeader(tokens, line, source, lineNumber, table);
            continue;
        }
        if (tokens.front()[0] == '#') {
            continue; // the real-time files' second header line (units)
        }
        std::string time = ndbcRecordTime(tokens, line, layout->dateColumns, source, lineNumber);
        std::vector<double> frequencies;
        std::vector<double> values;
        if (table.realTime) {
            realTimeValues(tokens, *layout, source, lineNumber, frequencies, values);
            // A last line without its newline that holds fewer pairs than the record before it
            // was cut at a pair boundary.
            const bool unterminated =
                in.peek() == std::char_traits<char>::eof() && !text.empty() && text.back() != '\n';
            if (unterminated && !table.frequencies.empty() &&
                frequencies.size() < table.frequencies.back().size()) {
                throw SpectrumFileError(source, lineNumber,
                                        "expected " +
                                            std::to_string(table.frequencies.back().size()) +
                                            " `value (frequency)` pairs as on the line before, "
                                            "found " +
                                            std::to_string(frequencies.size()) +
                                            " on an unterminated last line (truncated)");
            }
        } else {
            historicalValues(tokens, *layout, source, lineNumber, frequencies, values);
        }
        table.times.push_back(std::move(time));
        table.lines.push_back(lineNumber);
        table.frequencies.push_back(std::move(frequencies));
        table.values.push_back(std::move(values));
    }
    if (!layout) {
        throw SpectrumFileError(source, 0, "expected an NDBC spectral file, found an empty file");
    }
    if (table.times.empty()) {
        throw SpectrumFileError(source, 0, "expected at least one record after the header");
    }
    return table;
}

void setMidpointEdges(std::vector<MeasuredBin>& bins) {
    const std::size_t n = bins.size();
    if (n < 2) {
        return;
    }
    for (std::size_t i = 0; i < n; ++i) {
        const double below =
            i > 0 ? 0.5 * (bins[i].w - bins[i - 1].w) : 0.5 * (bins[1].w - bins[0].w);
        const double above =
            i + 1 < n ? 0.5 * (bins[i + 1].w - bins[i].w) : 0.5 * (bins[n - 1].w - bins[n - 2].w);
        bins[i].wLow = i > 0 ? bins[i - 1].wHigh : std::max(0.0, bins[i].w - below);
        bins[i].wHigh = bins[i].w + above;
    }
}

namespace {

/// The number of directional files given (0 or 4). Throws std::invalid_argument.
int requireNdbcFiles(const NdbcFiles& files) {
    if (files.density == nullptr) {
        throw std::invalid_argument("an NDBC record needs its spectral density file");
    }
    const int directionalFiles = (files.alpha1 != nullptr) + (files.alpha2 != nullptr) +
                                 (files.r1 != nullptr) + (files.r2 != nullptr);
    if (directionalFiles != 0 && directionalFiles != 4) {
        throw std::invalid_argument(
            "NDBC directional data needs all four files (alpha1, alpha2, r1, r2) or none");
    }
    return directionalFiles;
}

/// The bins of a density record, S(f) (m^2/Hz) as S(w) (m^2 s/rad), without edges.
/// Throws SpectrumFileError.
std::vector<MeasuredBin> densityBins(const NdbcTable& density, std::size_t record) {
    const std::vector<double>& f = density.frequencies[record];
    const int line = density.lines[record];
    std::vector<MeasuredBin> bins(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) {
        const double s = density.values[record][i];
        if (missing(s) || s < 0.0) {
            throw SpectrumFileError(
                density.source, line,
                "expected a spectral density >= 0 m^2/Hz at " + std::to_string(f[i]) +
                    " Hz, found " + (missing(s) ? "the missing-value mark" : std::to_string(s)));
        }
        bins[i].w = kTwoPi * f[i];
        bins[i].density = s / kTwoPi; // S(w) dw = S(f) df
    }
    return bins;
}

/// The values of a directional file's record at recordTime, checked to share the density
/// record's frequencies f (Hz). Throws SpectrumFileError.
const std::vector<double>& matchingValues(const NdbcTable& table, const NdbcTable& density,
                                          int densityLine, const std::string& recordTime,
                                          const std::vector<double>& f) {
    const std::size_t r = table.find(recordTime);
    const std::vector<double>& cf = table.frequencies[r];
    bool same = cf.size() == f.size();
    for (std::size_t i = 0; same && i < f.size(); ++i) {
        same = std::abs(cf[i] - f[i]) <= 1e-6 * f[i];
    }
    if (!same) {
        throw SpectrumFileError(table.source, table.lines[r],
                                "expected the frequencies of " + density.source + " line " +
                                    std::to_string(densityLine) + " (" + std::to_string(f.size()) +
                                    " from " + std::to_string(f.front()) + " Hz), found " +
                                    std::to_string(cf.size()) + " others");
    }
    return table.values[r];
}

/// Throws SpectrumFileError unless r (named name, at frequencyHz) lies in [0, 1].
void requireUnitRange(double r, const NdbcTable& t, const char* name, const std::string& recordTime,
                      double frequencyHz) {
    if (!(r >= 0.0 && r <= 1.0)) {
        throw SpectrumFileError(t.source, t.lines[t.find(recordTime)],
                                std::string("expected ") + name + " in [0, 1] at " +
                                    std::to_string(frequencyHz) + " Hz, found " +
                                    std::to_string(r));
    }
}

/// Sets the Fourier coefficients of bins from the four directional files' records at
/// recordTime; f (Hz) are the density record's frequencies. Throws SpectrumFileError.
void setNdbcDirections(const NdbcFiles& files, const NdbcTable& density, int densityLine,
                       const std::string& recordTime, const std::vector<double>& f,
                       std::vector<MeasuredBin>& bins) {
    const std::vector<double>* columns[4] = {};
    const NdbcTable* tables[4] = {files.alpha1, files.alpha2, files.r1, files.r2};
    for (int c = 0; c < 4; ++c) {
        columns[c] = &matchingValues(*tables[c], density, densityLine, recordTime, f);
    }
    for (std::size_t i = 0; i < f.size(); ++i) {
        const double a1 = (*columns[0])[i];
        const double a2 = (*columns[1])[i];
        double r1 = (*columns[2])[i];
        double r2 = (*columns[3])[i];
        MeasuredBin& bin = bins[i];
        bin.directional = BinDirectional::Fourier;
        if (missing(a1) || missing(a2) || missing(r1) || missing(r2)) {
            continue; // isotropic: r1 = r2 = 0
        }
        const double scale1 = files.r1->realTime ? 1.0 : 0.01; // historical: x100
        const double scale2 = files.r2->realTime ? 1.0 : 0.01;
        r1 *= scale1;
        r2 *= scale2;
        requireUnitRange(r1, *files.r1, "r1", recordTime, f[i]);
        requireUnitRange(r2, *files.r2, "r2", recordTime, f[i]);
        bin.alpha1 = thetaFromNautical(a1);
        bin.alpha2 = thetaFromNautical(a2);
        bin.r1 = r1;
        bin.r2 = r2;
    }
}

} // namespace

double ndbcBandwidth(double fHz) {
    if (fHz < 0.025) {
        return 0.010; // band 1, centred at 0.0201 Hz
    }
    if (fHz < 0.0975) {
        return 0.005;
    }
    return fHz < 0.3575 ? 0.010 : 0.020;
}

void setNdbcBandwidths(std::vector<MeasuredBin>& bins) {
    for (std::size_t i = 0; i < bins.size(); ++i) {
        MeasuredBin& b = bins[i];
        const double width = kTwoPi * ndbcBandwidth(b.w / kTwoPi);
        // Centred, unless that overlaps the bin below (NDBC's real-time 0.093 Hz band, 0.005
        // wide, reaches 0.0955 Hz, its 0.100 Hz band, 0.01 wide, starts at 0.095): then it
        // starts where that one ends, keeping its width.
        b.wLow = std::max(0.0, b.w - 0.5 * width);
        if (i > 0) {
            b.wLow = std::max(b.wLow, bins[i - 1].wHigh);
        }
        b.wHigh = b.wLow + width;
        if (!(b.w >= b.wLow && b.w <= b.wHigh)) {
            char text[200];
            std::snprintf(text, sizeof text,
                          "NDBC bandwidths: the bin at %g Hz cannot hold its frequency after the "
                          "one at %g Hz (not NDBC's frequencies); use midpoint edges",
                          b.w / kTwoPi, bins[i - 1].w / kTwoPi);
            throw std::invalid_argument(text);
        }
    }
}

MeasuredSpectrum ndbcRecord(const NdbcFiles& files, const std::string& time, BinEdges edges) {
    const int directionalFiles = requireNdbcFiles(files);
    const NdbcTable& density = *files.density;
    const std::size_t record = density.find(time);
    const std::string& recordTime = density.times[record];

    MeasuredSpectrum out;
    out.source = density.source;
    out.time = recordTime;
    out.bins = densityBins(density, record);
    if (edges == BinEdges::Ndbc) {
        setNdbcBandwidths(out.bins);
    } else {
        setMidpointEdges(out.bins);
    }
    if (directionalFiles == 4) {
        setNdbcDirections(files, density, density.lines[record], recordTime,
                          density.frequencies[record], out.bins);
    }
    out.validate();
    return out;
}

namespace {

/// What a CSV spectrum's header says about its rows.
struct CsvLayout {
    bool angular = false;    ///< w (rad/s) rather than f (Hz)
    int directionColumn = 0; ///< 0 none, 1 SeaState toward, 2 compass coming from
    std::size_t columns = 0;
};

/// The header's fields. Throws SpectrumFileError.
CsvLayout parseCsvHeader(const std::vector<std::string>& fields, const std::string& source,
                         int lineNumber) {
    CsvLayout layout;
    const bool known2 = fields.size() == 2 || fields.size() == 4;
    const bool first = !fields.empty() && (fields[0] == "f" || fields[0] == "w");
    bool ok = known2 && first && fields[1] == "S";
    if (ok && fields.size() == 4) {
        layout.directionColumn =
            fields[2] == "direction_deg" ? 1 : (fields[2] == "dir_from_deg" ? 2 : 0);
        ok = layout.directionColumn != 0 && fields[3] == "spread_deg";
    }
    if (!ok) {
        throw SpectrumFileError(source, lineNumber,
                                "expected the header f,S or w,S, optionally followed by "
                                "direction_deg,spread_deg or dir_from_deg,spread_deg");
    }
    layout.angular = fields[0] == "w";
    layout.columns = fields.size();
    return layout;
}

/// A row's bin, without edges; bins are the rows before it. Throws SpectrumFileError.
MeasuredBin parseCsvRow(const std::vector<std::string>& fields, const CsvLayout& layout,
                        const std::vector<MeasuredBin>& bins, const std::string& source,
                        int lineNumber) {
    const bool angular = layout.angular;
    if (fields.size() != layout.columns) {
        throw SpectrumFileError(source, lineNumber,
                                "expected " + std::to_string(layout.columns) + " columns, found " +
                                    std::to_string(fields.size()) +
                                    (fields.size() < layout.columns ? " (truncated?)" : ""));
    }
    MeasuredBin bin;
    const double freq = number(fields[0], source, lineNumber, angular ? "w (rad/s)" : "f (Hz)");
    const double s =
        number(fields[1], source, lineNumber, angular ? "S (m^2 s/rad)" : "S (m^2/Hz)");
    if (!(freq > 0.0) || (!bins.empty() && !(freq * (angular ? 1.0 : kTwoPi) > bins.back().w))) {
        throw SpectrumFileError(source, lineNumber,
                                "expected a frequency > 0 above the previous row's, found " +
                                    fields[0]);
    }
    if (s < 0.0) {
        throw SpectrumFileError(source, lineNumber,
                                "expected a spectral density >= 0, found " + fields[1]);
    }
    bin.w = angular ? freq : kTwoPi * freq;
    bin.density = angular ? s : s / kTwoPi;
    if (layout.directionColumn != 0) {
        const double dir = number(fields[2], source, lineNumber, "the direction (deg)");
        const double spreadDeg = number(fields[3], source, lineNumber, "the spread (deg)");
        if (!(spreadDeg >= 2.6 && spreadDeg < 81.0)) {
            throw SpectrumFileError(source, lineNumber,
                                    "expected a spread in [2.6, 81) deg, found " + fields[3]);
        }
        bin.directional = BinDirectional::MeanSpread;
        bin.alpha1 =
            layout.directionColumn == 1 ? wrapAngle(degToRad(dir)) : thetaFromNautical(dir);
        bin.spread = degToRad(spreadDeg);
    }
    return bin;
}

} // namespace

MeasuredSpectrum parseSpectrumCsv(std::string_view text, const std::string& source) {
    std::istringstream in{std::string(text)};
    std::string line;
    int lineNumber = 0;
    std::optional<CsvLayout> layout; // set by the header
    MeasuredSpectrum out;
    out.source = source;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (!line.empty() && line.back() == '\r') {
            line.pop_back();
        }
        if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') {
            continue;
        }
        const std::vector<std::string> fields = splitCsvLine(line);
        if (!layout) {
            layout = parseCsvHeader(fields, source, lineNumber);
            continue;
        }
        out.bins.push_back(parseCsvRow(fields, *layout, out.bins, source, lineNumber));
    }
    if (!layout) {
        throw SpectrumFileError(source, 0, "expected a CSV spectrum, found an empty file");
    }
    if (out.bins.size() < 2) {
        throw SpectrumFileError(source, 0, "expected at least two frequency rows");
    }
    setMidpointEdges(out.bins);
    try {
        out.validate();
    } catch (const std::invalid_argument& error) {
        throw SpectrumFileError(source, 0, error.what());
    }
    return out;
}

} // namespace seastate::core
