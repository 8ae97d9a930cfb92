// A chart's table as CSV.
#include <seastate/core/common/Limits.h>
#include <seastate/core/common/NumberText.h>
#include <seastate/vis/charts/ChartTable.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace seastate::vis {
namespace {

/// 12 significant digits ("nan" for a gap, "inf" spelled out), as SeaState's other data tables.
std::string cell(double value) {
    return core::formatDecimal(value, core::limits::kMessageDigits);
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

ChartTable joinSeries(std::string title, std::string xColumn,
                      const std::vector<NamedSeries>& series) {
    ChartTable table;
    table.title = std::move(title);
    table.columns.push_back(std::move(xColumn));
    std::vector<double> xs;
    for (const NamedSeries& s : series) {
        table.columns.push_back(s.name);
        xs.insert(xs.end(), s.x.begin(), s.x.end());
    }
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    table.rows.assign(xs.size(), std::vector<double>(series.size() + 1, nan));
    for (std::size_t r = 0; r < xs.size(); ++r) {
        table.rows[r][0] = xs[r];
    }
    for (std::size_t c = 0; c < series.size(); ++c) {
        const NamedSeries& s = series[c];
        for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
            const auto row = std::lower_bound(xs.begin(), xs.end(), s.x[i]) - xs.begin();
            table.rows[static_cast<std::size_t>(row)][c + 1] = s.y[i];
        }
    }
    return table;
}

} // namespace seastate::vis
