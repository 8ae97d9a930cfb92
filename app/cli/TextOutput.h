// Plain-text output of the command line: aligned tables and CSV from the same rows, and the JSON
// pieces several commands share.
#pragma once

#include "ModelOptions.h"

#include <seastate/core/ComponentSet.h>
#include <seastate/core/Diagnostics.h>

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace seastate::app {

/// Rows of numbers under named columns, printed as an aligned table or as CSV.
class NumberTable {
public:
    explicit NumberTable(std::vector<std::string> columns) : m_columns(std::move(columns)) {}
    /// Appends a row; it must have one value per column.
    void addRow(std::vector<double> row);
    /// CSV with a header line; numbers with 12 significant digits.
    void writeCsv(std::ostream& out) const;
    /// Right-aligned columns with a header line.
    void writeTable(std::ostream& out) const;
    /// Either of the two.
    void write(std::ostream& out, Format format) const;

private:
    std::vector<std::string> m_columns;
    std::vector<std::vector<double>> m_rows;
};

/// Writes `text` to standard output (file descriptor 1, after whatever stdio holds). Throws
/// std::runtime_error "cannot write standard output: <reason>" (exit status 1) when it cannot.
void writeStdout(const std::string& text);

/// Output streamed to standard output in chunks, for commands whose output can be large: append
/// to text(), call flushIfFull() now and then and flush() at the end. A failed write throws
/// std::runtime_error ("cannot write standard output: ...", exit status 1) at once.
class StdoutWriter {
public:
    std::string& text() { return m_text; }
    /// Writes the text once it holds about a megabyte.
    void flushIfFull();
    void flush();

private:
    std::string m_text;
};

/// A number as the CLI prints it: 12 significant digits, "inf"/"nan" spelled out.
std::string formatNumber(double value);

/// {"w_min", "w_max", "dw", "count"} of a band, appended as JSON text on one line.
void appendBandJson(std::string& out, const core::FrequencyBand& band);

/// The sea-state summary of a component set (used by `summary` and as a header elsewhere).
void writeSeaSummary(std::ostream& out, const core::ComponentSet& set,
                     const core::SeaDiagnostics& diagnostics);

} // namespace seastate::app
