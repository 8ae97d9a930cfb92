// A chart's table as CSV: the header, the notes, the numbers and the awkward names.
#include <seastate/vis/charts/ChartTable.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace {

using seastate::vis::ChartTable;
using seastate::vis::chartTableCsv;

TEST(ChartTableCsv, WritesTitleNotesHeaderAndRows) {
    ChartTable table;
    table.title = "Spectrum";
    table.notes = {"wind 10 m/s from 0 deg", "t = 12.5 s"};
    table.columns = {"w (rad/s)", "S (m^2 s/rad)"};
    table.rows = {{0.5, 0.25}, {1.0 / 3.0, 2e-7}};
    EXPECT_EQ(chartTableCsv(table), "# SeaState chart: Spectrum\n"
                                    "# wind 10 m/s from 0 deg\n"
                                    "# t = 12.5 s\n"
                                    "w (rad/s),S (m^2 s/rad)\n"
                                    "0.5,0.25\n"
                                    "0.333333333333,2e-07\n");
}

TEST(ChartTableCsv, NumbersReadBackWithinTwelveDigits) {
    ChartTable table;
    table.title = "t";
    table.columns = {"x"};
    for (const double v : {3.14159265358979, -1.0e-300, 6.02214076e23, 0.1}) {
        table.rows.push_back({v});
    }
    std::istringstream in(chartTableCsv(table));
    std::string line;
    std::getline(in, line); // title
    std::getline(in, line); // header
    for (const auto& row : table.rows) {
        ASSERT_TRUE(std::getline(in, line));
        const double back = std::stod(line);
        EXPECT_LE(std::abs(back - row[0]), 5e-12 * std::abs(row[0]));
    }
}

TEST(ChartTableCsv, NonFiniteValuesAndAwkwardNamesStayOneCellEach) {
    ChartTable table;
    table.title = "two\nlines";
    table.notes = {"a\nnote"};
    table.columns = {"a, b", "say \"x\""};
    table.rows = {
        {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity()}};
    EXPECT_EQ(chartTableCsv(table), "# SeaState chart: two lines\n"
                                    "# a note\n"
                                    "\"a, b\",\"say \"\"x\"\"\"\n"
                                    "nan,-inf\n");
}

} // namespace

namespace {

TEST(JoinSeries, RowsAreTheUnionOfTheXWithNanWhereASeriesHasNoPoint) {
    const ChartTable table =
        seastate::vis::joinSeries("Gauge elevation", "t (s)",
                                  {{"eta 1 (m)", {0.0, 0.1, 0.2}, {1.0, 2.0, 3.0}},
                                   {"eta 2 (m)", {0.1, 0.2, 0.3}, {-1.0, -2.0, -3.0}}});
    EXPECT_EQ(table.title, "Gauge elevation");
    EXPECT_EQ(table.columns, (std::vector<std::string>{"t (s)", "eta 1 (m)", "eta 2 (m)"}));
    ASSERT_EQ(table.rows.size(), 4U);
    EXPECT_EQ(table.rows[0][0], 0.0);
    EXPECT_EQ(table.rows[0][1], 1.0);
    EXPECT_TRUE(std::isnan(table.rows[0][2]));
    EXPECT_EQ(table.rows[2][1], 3.0);
    EXPECT_EQ(table.rows[2][2], -2.0);
    EXPECT_TRUE(std::isnan(table.rows[3][1]));
    EXPECT_EQ(table.rows[3][2], -3.0);
}

} // namespace
