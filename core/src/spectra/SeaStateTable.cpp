// The sea-state table: CSV parsing, validation and lookup by wind speed.
#include "common/Validate.h"

#include <seastate/core/common/CsvText.h>
#include <seastate/core/common/NumberText.h>
#include <seastate/core/common/Quoted.h>
#include <seastate/core/spectra/SeaStateTable.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace seastate::core {

namespace embedded {
extern const std::string_view seaStatesCsv; // data/sea_states.csv, compiled in
}

FrequencyBand FrequencyBand::fromEdges(double wMin, double wMax, double dw, int maxCount) {
    detail::requireNonNegative("band w_min (rad/s)", wMin);
    detail::requirePositive("band w_max (rad/s)", wMax);
    detail::requirePositive("band dw (rad/s)", dw);
    if (!(wMin < wMax)) {
        throw std::invalid_argument("band w_min must be below w_max (got w_min " +
                                    detail::formatValue(wMin) + ", w_max " +
                                    detail::formatValue(wMax) + ")");
    }
    const double steps = (wMax - wMin) / dw;
    if (steps > maxCount + 0.5) {
        throw std::invalid_argument("band (w_max - w_min) / dw must be at most " +
                                    std::to_string(maxCount) + " frequencies (got " +
                                    detail::formatValue(steps) + ")");
    }
    const double rounded = std::round(steps);
    if (rounded < 1.0 || std::abs(steps - rounded) > 1e-6 * std::max(1.0, rounded)) {
        throw std::invalid_argument("band (w_max - w_min) / dw must be a whole number >= 1 (got " +
                                    detail::formatValue(steps) + ")");
    }
    return {wMin, wMax, dw, static_cast<int>(rounded)};
}

namespace {

double parseNumber(const std::string& text, int line, const char* column) {
    if (text == "inf") {
        return std::numeric_limits<double>::infinity();
    }
    double value = 0.0;
    if (!readDecimal(text, value)) {
        throw std::invalid_argument("sea-state table line " + std::to_string(line) + ", column " +
                                    column + ": expected a number, found " + quoteToken(text));
    }
    return value;
}

/// Throws std::invalid_argument unless `fields` are the table's header.
void checkHeader(const std::vector<std::string>& fields, int lineNumber) {
    const std::string expected = "class,name,u_lo,u_hi,w_lo,w_hi,dw,count";
    std::string joined;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        joined += (i ? "," : "") + fields[i];
    }
    if (joined != expected) {
        throw std::invalid_argument("sea-state table line " + std::to_string(lineNumber) +
                                    ": expected the header \"" + expected + "\"");
    }
}

/// One class row; its wind range must start where the previous class's ends (previousUHi, m/s).
/// Throws std::invalid_argument naming the line.
SeaStateClass parseClass(const std::vector<std::string>& fields, int lineNumber,
                         double previousUHi) {
    if (fields.size() != 8) {
        throw std::invalid_argument("sea-state table line " + std::to_string(lineNumber) +
                                    ": expected 8 columns, found " + std::to_string(fields.size()));
    }
    SeaStateClass row;
    row.number = static_cast<int>(parseNumber(fields[0], lineNumber, "class"));
    row.name = fields[1];
    row.uLo = parseNumber(fields[2], lineNumber, "u_lo");
    row.uHi = parseNumber(fields[3], lineNumber, "u_hi");
    const double wLo = parseNumber(fields[4], lineNumber, "w_lo");
    const double wHi = parseNumber(fields[5], lineNumber, "w_hi");
    const double dw = parseNumber(fields[6], lineNumber, "dw");
    const double count = parseNumber(fields[7], lineNumber, "count");
    try {
        row.band = FrequencyBand::fromEdges(wLo, wHi, dw);
    } catch (const std::invalid_argument& error) {
        throw std::invalid_argument("sea-state table line " + std::to_string(lineNumber) + ": " +
                                    error.what());
    }
    if (row.band.count != count) {
        throw std::invalid_argument("sea-state table line " + std::to_string(lineNumber) +
                                    ": count " + fields[7] + " disagrees with the band (" +
                                    std::to_string(row.band.count) + " steps)");
    }
    if (row.uLo != previousUHi || !(row.uHi > row.uLo)) {
        throw std::invalid_argument("sea-state table line " + std::to_string(lineNumber) +
                                    ": wind classes must tile [0, inf) in order");
    }
    return row;
}

} // namespace

SeaStateTable SeaStateTable::fromCsv(std::string_view text) {
    std::istringstream in{std::string(text)};
    std::string line;
    int lineNumber = 0;
    bool headerSeen = false;
    std::vector<SeaStateClass> classes;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') {
            continue;
        }
        const auto fields = splitCsvLine(line);
        if (!headerSeen) {
            checkHeader(fields, lineNumber);
            headerSeen = true;
            continue;
        }
        classes.push_back(
            parseClass(fields, lineNumber, classes.empty() ? 0.0 : classes.back().uHi));
    }
    if (classes.empty() || !std::isinf(classes.back().uHi)) {
        throw std::invalid_argument("sea-state table: the last class must end at u_hi = inf");
    }
    return SeaStateTable(std::move(classes));
}

const SeaStateTable& SeaStateTable::builtin() {
    static const SeaStateTable table = fromCsv(embedded::seaStatesCsv);
    return table;
}

SeaStateTable::SeaStateTable(std::vector<SeaStateClass> classes) : m_classes(std::move(classes)) {}

const SeaStateClass& SeaStateTable::lookup(double windSpeed) const {
    detail::requireNonNegative("wind speed (m/s)", windSpeed);
    for (const SeaStateClass& row : m_classes) {
        if (windSpeed >= row.uLo && windSpeed < row.uHi) {
            return row;
        }
    }
    return m_classes.back();
}

} // namespace seastate::core
