// Plain-text output helpers of the command line.
#include <seastate/app/cli/JsonText.h>
#include <seastate/app/cli/TextOutput.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/common/NumberText.h>
#include <seastate/core/common/Quoted.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/measured/SpectrumText.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace seastate::app {

std::string formatNumber(double value) {
    return core::formatDecimal(value, core::limits::kMessageDigits);
}

std::string formatNumber(double value, int digits) {
    return core::formatDecimal(value, digits);
}

std::string headerCell(const Column& column) {
    return column.unit.empty() ? column.name : column.name + " (" + column.unit + ")";
}

std::string headerLine(const std::vector<Column>& columns, const std::string& separator) {
    std::string line;
    for (std::size_t c = 0; c < columns.size(); ++c) {
        line += (c > 0 ? separator : "") + headerCell(columns[c]);
    }
    return line;
}

void appendJsonUnits(std::string& out, const std::vector<Column>& columns) {
    out += '{';
    bool first = true;
    for (const Column& column : columns) {
        if (!column.unit.empty()) {
            out += first ? "" : ", ";
            first = false;
            appendJsonKey(out, column.name);
            appendJsonString(out, column.unit);
        }
    }
    out += '}';
}

void StdoutWriter::flushIfFull() {
    constexpr std::size_t kChunk = std::size_t{1} << 20U;
    if (m_text.size() >= kChunk) {
        flush();
    }
}

void writeStdout(const std::string& text) {
    // Written with write(2), not through iostreams, so that the reason of a failure is known.
    std::cout.flush();
    const char* data = text.data();
    std::size_t left = text.size();
    int error = std::fflush(stdout) != 0 ? errno : 0;
    while (error == 0 && left > 0) {
        const ssize_t written = ::write(STDOUT_FILENO, data, left);
        if (written < 0) {
            error = errno == EINTR ? 0 : errno;
            continue;
        }
        data += written;
        left -= static_cast<std::size_t>(written);
    }
    if (error != 0) {
        throw std::runtime_error(std::string("cannot write standard output: ") +
                                 std::strerror(error));
    }
}

void StdoutWriter::flush() {
    writeStdout(m_text);
    m_text.clear();
}

void appendCsvRow(std::string& out, const std::vector<double>& values, int digits) {
    for (std::size_t c = 0; c < values.size(); ++c) {
        out += c == 0 ? "" : ",";
        out += formatNumber(values[c], digits);
    }
    out += '\n';
}

void writeColumnRecord(const ColumnRecord& r, Format format, int digits) {
    for (std::size_t c = 0; c < r.values.size(); ++c) {
        for (std::size_t i = 0; i < r.values[c].size(); ++i) {
            if (!std::isfinite(r.values[c][i])) {
                throw std::runtime_error("the model gave a non-finite " + r.columns[c].name +
                                         " at t = " + formatNumber(r.values[0][i]) +
                                         " s; nothing was written");
            }
        }
    }
    StdoutWriter out;
    std::string& text = out.text();
    if (format == Format::Json) {
        text += r.jsonHeader + ",\n ";
        appendJsonKey(text, "units");
        std::vector<Column> units = r.headerUnits;
        units.insert(units.end(), r.columns.begin(), r.columns.end());
        appendJsonUnits(text, units);
        for (std::size_t c = 0; c < r.columns.size(); ++c) {
            text += ",\n ";
            appendJsonKey(text, r.columns[c].name);
            text += '[';
            for (std::size_t i = 0; i < r.values[c].size(); ++i) {
                text += i == 0 ? "" : ", ";
                appendJsonNumber(text, r.values[c][i]);
                out.flushIfFull();
            }
            text += ']';
        }
        text += "}\n";
    } else {
        text += headerLine(r.columns) + '\n';
        const std::size_t rows = r.values.empty() ? 0 : r.values[0].size();
        std::vector<double> row(r.values.size());
        for (std::size_t i = 0; i < rows; ++i) {
            for (std::size_t c = 0; c < r.values.size(); ++c) {
                row[c] = r.values[c][i];
            }
            appendCsvRow(text, row, digits);
            out.flushIfFull();
        }
    }
    out.flush();
}

void NumberTable::addRow(std::vector<double> row) {
    if (row.size() != m_columns.size()) {
        throw std::logic_error("NumberTable: row width differs from the column count");
    }
    for (std::size_t c = 0; c < row.size(); ++c) {
        if (!std::isfinite(row[c])) { // the table is written whole later: nothing is written
            throw std::runtime_error("the model gave a non-finite " + m_columns[c].name +
                                     "; nothing was written");
        }
    }
    m_rows.push_back(std::move(row));
}

void NumberTable::writeCsv(std::ostream& out) const {
    std::string text = headerLine(m_columns) + '\n';
    for (const auto& row : m_rows) {
        appendCsvRow(text, row, m_digits);
    }
    out << text;
}

void NumberTable::writeTable(std::ostream& out) const {
    std::vector<std::size_t> widths(m_columns.size());
    std::vector<std::vector<std::string>> cells;
    std::vector<std::string> header;
    for (std::size_t c = 0; c < m_columns.size(); ++c) {
        header.push_back(headerCell(m_columns[c]));
        widths[c] = header.back().size();
    }
    for (const auto& row : m_rows) {
        std::vector<std::string> text;
        for (std::size_t c = 0; c < row.size(); ++c) {
            text.push_back(formatNumber(row[c], m_digits));
            widths[c] = std::max(widths[c], text.back().size());
        }
        cells.push_back(std::move(text));
    }
    const auto writeLine = [&](const std::vector<std::string>& line) {
        for (std::size_t c = 0; c < line.size(); ++c) {
            out << (c ? "  " : "") << std::string(widths[c] - line[c].size(), ' ') << line[c];
        }
        out << '\n';
    };
    writeLine(header);
    for (const auto& line : cells) {
        writeLine(line);
    }
}

void NumberTable::write(std::ostream& out, Format format) const {
    if (format == Format::Csv) {
        writeCsv(out);
    } else {
        writeTable(out);
    }
}

void appendBandJson(std::string& out, const core::FrequencyBand& band) {
    out += "{";
    appendJsonKey(out, "w_min");
    appendJsonNumber(out, band.wMin);
    out += ", ";
    appendJsonKey(out, "w_max");
    appendJsonNumber(out, band.wMax);
    out += ", ";
    appendJsonKey(out, "dw");
    appendJsonNumber(out, band.dw);
    out += ", ";
    appendJsonKey(out, "count");
    appendJsonInteger(out, static_cast<long long>(band.count));
    out += "}";
}

namespace {

/// What a calm sea has instead of a peak frequency and periods.
constexpr const char* kCalm = "none (calm sea)";

/// ": depth-limited (...)" when the sea is, else "" (criteria in core/Diagnostics.h).
std::string depthWarning(const core::SeaParams& p, const core::SeaDiagnostics& d, int digits) {
    const auto fmt = [digits](double value) { return formatNumber(value, digits); };
    const core::DepthLimitation lim =
        core::depthLimitation(d.hsComponents, d.peakFrequency, p.depth, p.gravity);
    if (!lim.limited) {
        return "";
    }
    std::string why;
    if (lim.breaking) {
        why = "Hs/h = " + fmt(lim.hsOverDepth) + " > 0.42: the highest waves break";
    }
    if (lim.shallow) {
        why += std::string(why.empty() ? "" : "; ") + "k_p h = " + fmt(lim.peakKh) +
               " < pi/10: shallow water, beyond linear theory";
    }
    return "; WARNING depth-limited sea (" + why + ")";
}

/// The summary rows every sea has: components, depth, peak frequency and periods.
std::string componentAndPeriodRows(const core::SeaParams& p, const core::SeaDiagnostics& d,
                                   int digits) {
    const auto fmt = [digits](double value) { return formatNumber(value, digits); };
    // A calm sea has no peak: no "inf rad/s" and no periods of 0 s.
    const bool calm = !std::isfinite(d.peakFrequency);
    std::ostringstream out;
    out << "  components          K = " << d.componentCount << ", seed " << p.seed
        << (p.frequencies == core::FrequencySampling::Random ? ", random in-bin frequencies" : "")
        << (p.frequencies == core::FrequencySampling::Periodic
                ? ", periodic frequencies (multiples of 2 pi / " + formatNumber(p.repeatPeriod) +
                      " s)"
                : std::string())
        << '\n'
        << "  depth               "
        << (p.depth == core::kDeepWater ? std::string("deep water") : fmt(p.depth) + " m")
        << depthWarning(p, d, digits) << '\n'
        << "  peak frequency      " << (calm ? std::string(kCalm) : fmt(d.peakFrequency) + " rad/s")
        << '\n'
        << "  Tp / Tm01 / Tm02    "
        << (calm ? std::string(kCalm)
                 : fmt(d.tp) + " / " + fmt(d.tm01) + " / " + fmt(d.tm02) + " s")
        << '\n';
    return out.str();
}

/// The summary of a measured sea: its source and record, bins and directions from the file.
void writeMeasuredSummary(std::ostream& out, const core::ComponentSet& set,
                          const core::SeaDiagnostics& d, int digits) {
    const auto fmt = [digits](double value) { return formatNumber(value, digits); };
    const core::SeaParams& p = set.params;
    const core::MeasuredSpectrum& m = *p.measured;
    std::string directions = "the sea's spreading " + core::toString(p.spreading.model) +
                             " around " + fmt(core::radToDeg(p.direction)) + " deg";
    if (!m.bins.empty() && m.bins.front().directional == core::BinDirectional::Fourier) {
        directions = "the file's Fourier coefficients (r1, r2, alpha1, alpha2), " +
                     core::labelOf(p.directionEstimator);
    } else if (!m.bins.empty() && m.bins.front().directional == core::BinDirectional::MeanSpread) {
        directions = "the file's mean direction and spread (cos-2s)";
    }
    const auto direction = [&fmt](double theta) {
        if (std::isnan(theta)) {
            return std::string("none");
        }
        return fmt(core::radToDeg(theta)) + " deg (waves from " +
               fmt(core::nauticalFromTheta(theta)) + " deg true)";
    };
    out << "SeaState sea state (measured spectrum)\n"
        << "  source              " << core::quotePath(m.source)
        << (m.time.empty() ? "" : ", record " + m.time) << '\n'
        << "  bins                n = " << m.bins.size() << ", " << fmt(set.band.wMin) << " to "
        << fmt(set.band.wMax)
        << " rad/s, uneven (edges at midpoints between the file's frequencies)\n"
        << "  directions          2m = " << 2 * p.directions << " over the full circle, from "
        << directions << '\n'
        << componentAndPeriodRows(p, d, digits) << "  Hs file (4 sqrt m0) " << fmt(d.hsFull)
        << " m\n"
        << "  Hs components       " << fmt(d.hsComponents) << " m\n"
        << "  mean direction file " << direction(m.meanDirection()) << '\n'
        << "  mean direction sea  " << direction(core::meanDirection(set.components)) << '\n'
        << "  variance            " << fmt(d.variance) << " m^2 (energy " << fmt(d.energy)
        << " J/m^2)\n"
        << "  steepness sum(a k)  " << fmt(d.steepness) << '\n';
}

/// ", growth stopped at F m (fully developed)" when JONSWAP's fetch is capped, else "".
std::string fetchCap(const core::SeaParams& p, int digits) {
    const auto fmt = [digits](double value) { return formatNumber(value, digits); };
    if ((p.spectrum != core::SpectrumModel::Jonswap && p.spectrum != core::SpectrumModel::Tma) ||
        p.windSpeed == 0.0) {
        return "";
    }
    core::JonswapParams j;
    j.windSpeed = p.windSpeed;
    j.gravity = p.gravity;
    j.fetch = p.fetch;
    const double effective = core::Jonswap(j).effectiveFetch();
    return effective < p.fetch ? " (growth stopped at " + fmt(effective) + " m: fully developed)"
                               : "";
}

} // namespace

void writeSeaSummary(std::ostream& out, const core::ComponentSet& set,
                     const core::SeaDiagnostics& d, int digits) {
    const auto fmt = [digits](double value) { return formatNumber(value, digits); };
    if (set.params.spectrum == core::SpectrumModel::Measured && set.params.measured) {
        writeMeasuredSummary(out, set, d, digits);
        return;
    }
    const core::SeaParams& p = set.params;
    const auto& seaClass = core::SeaStateTable::builtin().lookup(p.windSpeed);
    out << "SeaState sea state\n"
        << "  wind                " << fmt(p.windSpeed) << " m/s toward "
        << fmt(core::radToDeg(p.direction)) << " deg\n"
        << "  spectrum            " << core::toString(p.spectrum)
        << (p.spectrum == core::SpectrumModel::Jonswap || p.spectrum == core::SpectrumModel::Tma
                ? ", fetch " + fmt(p.fetch) + " m" + fetchCap(p, digits)
                : "")
        << ", g = " << fmt(p.gravity) << " m/s^2\n"
        << "  sea-state class     " << set.seaStateClass << " (" << seaClass.name << ")\n"
        << "  band                " << fmt(set.band.wMin) << " to " << fmt(set.band.wMax)
        << " rad/s, dw = " << fmt(set.band.dw) << " rad/s, n = " << set.band.count
        << (p.band ? " (overridden)" : "") << '\n'
        << "  directions          m = " << p.directions << ", spreading "
        << core::toString(p.spreading.model) << '\n'
        << componentAndPeriodRows(p, d, digits) << "  Hs full spectrum    " << fmt(d.hsFull)
        << " m\n"
        << "  Hs simulated band   " << fmt(d.hsBand) << " m\n"
        << "  Hs components       " << fmt(d.hsComponents) << " m\n"
        << "  variance            " << fmt(d.variance) << " m^2 (energy " << fmt(d.energy)
        << " J/m^2)\n"
        << "  steepness sum(a k)  " << fmt(d.steepness) << '\n';
}

} // namespace seastate::app
