// A chart's table as CSV.
#include <seastate/vis/ChartTable.h>

#include <cmath>
#include <cstdio>

namespace seastate::vis {
namespace {

std::string cell(double value) {
    if (std::isnan(value)) {
        return "nan";
    }
    if (std::isinf(value)) {
        return value > 0.0 ? "inf" : "-inf";
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.12g", value);
    return text;
}

std::string quoted(const std::string& name) {
    if (name.find_first_of(",\"\n") == std::string::npos) {
        return name;
    }
    std::string text = "\"";
    for (const char c : name) {
        text += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
    }
    return text + '"';
}

/// A comment line: line breaks inside it would start lines that are not comments.
std::string comment(const std::string& line) {
    std::string text = "# ";
    for (const char c : line) {
        text += c == '\n' || c == '\r' ? ' ' : c;
    }
    return text + '\n';
}

} // namespace

std::string chartTableCsv(const ChartTable& table) {
    std::string text = comment("SeaState chart: " + table.title);
    for (const std::string& note : table.notes) {
        text += comment(note);
    }
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
        text += (c > 0 ? "," : "") + quoted(table.columns[c]);
    }
    text += '\n';
    for (const std::vector<double>& row : table.rows) {
        for (std::size_t c = 0; c < row.size(); ++c) {
            text += (c > 0 ? "," : "") + cell(row[c]);
        }
        text += '\n';
    }
    return text;
}

} // namespace seastate::vis
