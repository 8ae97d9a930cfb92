// What a chart shows, as a table: the rows a chart's "Save as CSV" writes. Each chart fills one
// from the data it was last given, in the units its axes show.
#pragma once

#include <string>
#include <vector>

namespace seastate::vis {

struct ChartTable {
    std::string title;                     ///< the chart's title, one line ("Spectrum")
    std::vector<std::string> notes;        ///< lines written as "# ..." comments after the title
    std::vector<std::string> columns;      ///< names with units, e.g. "w (rad/s)"
    std::vector<std::vector<double>> rows; ///< each as long as columns; NaN is written "nan"
};

/// A curve of a chart: its name (with unit) and its points.
struct NamedSeries {
    std::string name;
    std::vector<double> x;
    std::vector<double> y; ///< as long as x
};

/// The curves of one chart joined on their x: a column `xColumn`, then one per series; a row for
/// every x any series has (in increasing order), holding each series' value there or NaN. Two
/// x are the same only when equal (sample times and frequencies of one grid are).
ChartTable joinSeries(std::string title, std::string xColumn,
                      const std::vector<NamedSeries>& series);

/// The table as CSV: "# SeaState chart: <title>", a "# " line per note, a header of the column
/// names, then one line per row with 12 significant digits. A column name holding a comma or a
/// quote is quoted (RFC 4180).
std::string chartTableCsv(const ChartTable& table);

} // namespace seastate::vis
