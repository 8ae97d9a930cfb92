// Plain-text output helpers of the command line.
#include "TextOutput.h"

#include <seastate/core/Angles.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <unistd.h>

namespace seastate::app {

std::string formatNumber(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.12g", value);
    return buffer;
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

void NumberTable::addRow(std::vector<double> row) {
    if (row.size() != m_columns.size()) {
        throw std::logic_error("NumberTable: row width differs from the column count");
    }
    m_rows.push_back(std::move(row));
}

void NumberTable::writeCsv(std::ostream& out) const {
    for (std::size_t c = 0; c < m_columns.size(); ++c) {
        out << (c ? "," : "") << m_columns[c];
    }
    out << '\n';
    for (const auto& row : m_rows) {
        for (std::size_t c = 0; c < row.size(); ++c) {
            out << (c ? "," : "") << formatNumber(row[c]);
        }
        out << '\n';
    }
}

void NumberTable::writeTable(std::ostream& out) const {
    std::vector<std::size_t> widths(m_columns.size());
    std::vector<std::vector<std::string>> cells;
    for (std::size_t c = 0; c < m_columns.size(); ++c) {
        widths[c] = m_columns[c].size();
    }
    for (const auto& row : m_rows) {
        std::vector<std::string> text;
        for (std::size_t c = 0; c < row.size(); ++c) {
            text.push_back(formatNumber(row[c]));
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
    writeLine(m_columns);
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

nlohmann::json bandJson(const core::FrequencyBand& band) {
    return {{"w_min", band.wMin}, {"w_max", band.wMax}, {"dw", band.dw}, {"count", band.count}};
}

void writeSeaSummary(std::ostream& out, const core::ComponentSet& set,
                     const core::SeaDiagnostics& d) {
    const core::SeaParams& p = set.params;
    const auto& seaClass = core::SeaStateTable::builtin().lookup(p.windSpeed);
    out << "SeaState sea state\n"
        << "  wind                " << formatNumber(p.windSpeed) << " m/s toward "
        << formatNumber(core::radToDeg(p.direction)) << " deg\n"
        << "  spectrum            " << core::toString(p.spectrum)
        << (p.spectrum == core::SpectrumModel::Jonswap ? ", fetch " + formatNumber(p.fetch) + " m"
                                                       : "")
        << ", g = " << formatNumber(p.gravity) << " m/s^2\n"
        << "  sea-state class     " << set.seaStateClass << " (" << seaClass.name << ")\n"
        << "  band                " << formatNumber(set.band.wMin) << " to "
        << formatNumber(set.band.wMax) << " rad/s, dw = " << formatNumber(set.band.dw)
        << " rad/s, n = " << set.band.count << (p.band ? " (overridden)" : "") << '\n'
        << "  directions          m = " << p.directions << ", spreading "
        << core::toString(p.spreading.model) << '\n'
        << "  components          K = " << d.componentCount << ", seed " << p.seed << '\n'
        << "  depth               "
        << (std::isinf(p.depth) ? std::string("deep water") : formatNumber(p.depth) + " m") << '\n'
        << "  peak frequency      " << formatNumber(d.peakFrequency) << " rad/s\n"
        << "  Tp / Tm01 / Tm02    " << formatNumber(d.tp) << " / " << formatNumber(d.tm01) << " / "
        << formatNumber(d.tm02) << " s\n"
        << "  Hs full spectrum    " << formatNumber(d.hsFull) << " m\n"
        << "  Hs simulated band   " << formatNumber(d.hsBand) << " m\n"
        << "  Hs components       " << formatNumber(d.hsComponents) << " m\n"
        << "  variance            " << formatNumber(d.variance) << " m^2 (energy "
        << formatNumber(d.energy) << " J/m^2)\n"
        << "  steepness sum(a k)  " << formatNumber(d.steepness) << '\n';
}

} // namespace seastate::app
