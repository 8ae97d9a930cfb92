// Plain-text output of the command line: aligned tables and CSV from the same rows, and the JSON
// pieces several commands share.
#pragma once

#include <seastate/app/cli/ModelOptions.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace seastate::app {

/// A column of a table, CSV or JSON record: its name (the JSON key) and its unit ("rad/s",
/// "m^2 s/rad"; empty for counts, indices and flags, which have none).
struct Column {
    std::string name;
    std::string unit;
};

/// A column's header cell, "w (rad/s)" as the GUI's chart CSVs write it; a unitless one as its
/// name ("id").
std::string headerCell(const Column& column);
/// The header cells of `columns` joined by `separator`.
std::string headerLine(const std::vector<Column>& columns, const std::string& separator = ",");
/// Appends the value of a JSON document's "units" key, `{"w": "rad/s", ...}`: the columns that
/// have a unit, in column order.
void appendJsonUnits(std::string& out, const std::vector<Column>& columns);

/// Rows of numbers under named columns, printed as an aligned table or as CSV.
class NumberTable {
public:
    /// `digits`: significant digits of the numbers (--precision).
    NumberTable(std::vector<Column> columns, int digits)
        : m_columns(std::move(columns)), m_digits(digits) {}
    /// Appends a row; it must have one value per column.
    void addRow(std::vector<double> row);
    /// CSV with a header line of headerCell()s.
    void writeCsv(std::ostream& out) const;
    /// Right-aligned columns with a header line.
    void writeTable(std::ostream& out) const;
    /// Either of the two.
    void write(std::ostream& out, Format format) const;

private:
    std::vector<Column> m_columns;
    int m_digits;
    std::vector<std::vector<double>> m_rows;
};

/// Appends one CSV line: `values` with `digits` significant digits, comma-separated (the one CSV
/// row writer of the command line's tables and records).
void appendCsvRow(std::string& out, const std::vector<double>& values, int digits);

/// A record held by column, the first one t (s).
struct ColumnRecord {
    std::vector<Column> columns;
    std::vector<std::vector<double>> values; ///< one vector per column, of equal lengths
    /// The JSON form's leading keys ("{\"points\": [...]"), without a trailing comma or brace.
    std::string jsonHeader;
    std::vector<Column> headerUnits; ///< the units of jsonHeader's numbers
};

/// Streams a record to standard output: CSV (a header line of headerCell()s, one row per sample,
/// `digits` significant digits) or JSON (the header's keys, "units", then one exact array per
/// column). Every value is checked finite before a byte is written: else std::runtime_error
/// naming the column and time, nothing written.
void writeColumnRecord(const ColumnRecord& record, Format format, int digits);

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

/// A number as the CLI prints it in messages: core::limits::kMessageDigits significant digits,
/// "inf"/"nan" spelled out (core::formatDecimal, the one formatter).
std::string formatNumber(double value);
/// A number of a command's output: `digits` significant digits (--precision).
std::string formatNumber(double value, int digits);

/// {"w_min", "w_max", "dw", "count"} of a band, appended as JSON text on one line.
void appendBandJson(std::string& out, const core::FrequencyBand& band);

/// The sea-state summary of a component set (used by `summary` and as a header elsewhere), its
/// numbers with `digits` significant digits; a calm sea's peak and periods read "none (calm)".
void writeSeaSummary(std::ostream& out, const core::ComponentSet& set,
                     const core::SeaDiagnostics& diagnostics, int digits);

} // namespace seastate::app
