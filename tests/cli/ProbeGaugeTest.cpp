// `seastate probe --gauge` (Eulerian gauges) and `--at` (several points): the columns per point,
// agreement with the rest-point probe at the rest point found, a record through a scenario's wind
// change, a gauge record fed to `seastate stats`, folding and conflicting options.
#include "CliRunner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace seastate;
using test::runCli;
using test::seastateExecutable;

namespace {

struct Csv {
    std::vector<std::string> header; ///< the columns' names, "eta_1" of "eta_1 (m)"
    std::vector<std::string> units;  ///< their units, "m" ("" for a flag)
    std::vector<std::vector<double>> rows;
};

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> fields;
    std::istringstream in(line);
    std::string field;
    while (std::getline(in, field, ',')) {
        fields.push_back(field);
    }
    return fields;
}

Csv parseCsv(const std::string& text) {
    Csv csv;
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    for (const std::string& cell : split(line)) {
        const std::size_t unit = cell.find(" (");
        csv.header.push_back(cell.substr(0, unit));
        csv.units.push_back(
            unit == std::string::npos ? "" : cell.substr(unit + 2, cell.size() - unit - 3));
    }
    while (std::getline(in, line)) {
        std::vector<double> row;
        for (const std::string& field : split(line)) {
            row.push_back(std::stod(field));
        }
        csv.rows.push_back(row);
    }
    return csv;
}

Csv probe(const std::vector<std::string>& args) {
    std::vector<std::string> all{"probe", "--precision", "17"}; // every value exactly
    all.insert(all.end(), args.begin(), args.end());
    const test::CliResult r = runCli(seastateExecutable(), all);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    return parseCsv(r.out);
}

std::string scenarioFile(const std::string& name) {
    return std::string(SEASTATE_DATA_DIR) + "/scenarios/" + name;
}

std::string number(double value) {
    std::ostringstream out;
    out.precision(17);
    out << value;
    return out.str();
}

double rms(const Csv& csv, std::size_t column, double from, double to) {
    double sum = 0.0;
    int n = 0;
    for (const std::vector<double>& row : csv.rows) {
        if (row[0] >= from && row[0] <= to) {
            sum += row[column] * row[column];
            ++n;
        }
    }
    return std::sqrt(sum / n);
}

} // namespace

TEST(ProbeGauge, ColumnsArePerGaugeInTheOrderOfAt) {
    const Csv csv =
        probe({"--gauge", "--at", "0,0", "--at", "100,-20", "--duration", "2", "--dt", "0.5"});
    EXPECT_EQ(csv.header, (std::vector<std::string>{"t", "eta_1", "dx_1", "dz_1", "folded_1",
                                                    "eta_2", "dx_2", "dz_2", "folded_2"}));
    EXPECT_EQ(csv.units, (std::vector<std::string>{"s", "m", "m", "m", "", "m", "m", "m", ""}));
    ASSERT_EQ(csv.rows.size(), 5U);
    EXPECT_DOUBLE_EQ(csv.rows.back()[0], 2.0);
    // Each gauge's record is the one it gives alone.
    const Csv second = probe({"--gauge", "--at", "100,-20", "--duration", "2", "--dt", "0.5"});
    for (std::size_t i = 0; i < csv.rows.size(); ++i) {
        for (std::size_t j = 0; j < 4; ++j) {
            EXPECT_EQ(csv.rows[i][5 + j], second.rows[i][1 + j]);
        }
    }
}

TEST(ProbeGauge, TheParticleUnderTheGaugeIsAtTheGaugeWithItsHeight) {
    const double x = 37.5, z = -12.0;
    const Csv gauge = probe({"--gauge", "--at", number(x) + "," + number(z), "--t0", "100",
                             "--duration", "3", "--dt", "1"});
    for (const std::vector<double>& row : gauge.rows) {
        // The rest point x - dx, z - dz of the particle at the gauge, probed the Lagrangian way.
        const Csv particle = probe({"--reference", "--x0", number(x - row[2]), "--z0",
                                    number(z - row[3]), "--t0", number(row[0]), "--duration", "0"});
        ASSERT_EQ(particle.rows.size(), 1U);
        // Newton's 1e-9 m, times a slope below 1, plus 12 printed digits of values below 50 m.
        EXPECT_NEAR(particle.rows[0][2], row[1], 1e-9);
        EXPECT_NEAR(particle.rows[0][1], row[2], 1e-9);
        EXPECT_NEAR(particle.rows[0][3], row[3], 1e-9);
    }
}

TEST(ProbeGauge, SeveralRestPointsKeepTheLagrangianColumns) {
    const Csv csv = probe({"--at", "0,0", "--at", "5,5", "--duration", "1"});
    EXPECT_EQ(csv.header,
              (std::vector<std::string>{"t", "dx_1", "dy_1", "dz_1", "dx_2", "dy_2", "dz_2"}));
    const Csv one = probe({"--duration", "1"}); // today's rest point (0, 0): t,dx,dy,dz
    EXPECT_EQ(one.header, (std::vector<std::string>{"t", "dx", "dy", "dz"}));
    for (std::size_t i = 0; i < one.rows.size(); ++i) {
        EXPECT_EQ(csv.rows[i][1], one.rows[i][1]);
        EXPECT_EQ(csv.rows[i][2], one.rows[i][2]);
    }
}

TEST(ProbeGauge, AScenarioRecordRunsThroughItsWindChange) {
    // calm-to-gale: 3 m/s until 10 s, a ramp to 20 m/s at 70 s, then the sea grows.
    const Csv csv = probe({"--gauge", "--scenario", scenarioFile("calm-to-gale.json"), "--at",
                           "10,5", "--duration", "180", "--dt", "0.5"});
    // Before the change the record is the steady 3 m/s sea's (the scenario's seed and directions).
    const Csv calm = probe({"--gauge", "--wind", "3", "--directions", "16", "--seed", "1", "--at",
                            "10,5", "--duration", "9", "--dt", "0.5"});
    for (std::size_t i = 0; i < calm.rows.size(); ++i) {
        EXPECT_EQ(csv.rows[i], calm.rows[i]);
    }
    // 4 rms (Hs): about 0.15 m in the 3 m/s sea; growing toward the 20 m/s sea's 8.5 m after the
    // ramp, past 1 m in the last minute.
    EXPECT_LT(4.0 * rms(csv, 1, 0.0, 10.0), 0.3);
    EXPECT_GT(4.0 * rms(csv, 1, 120.0, 180.0), 1.0);
}

TEST(ProbeGauge, AGaugeRecordFeedsStats) {
    const test::CliResult r =
        runCli(seastateExecutable(), {"probe", "--gauge", "--at", "0,0", "--duration", "1800",
                                      "--dt", "0.5", "--frequencies", "random", "--seed", "11"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto file = std::filesystem::path(testing::TempDir()) / "gauge.csv";
    std::ofstream(file, std::ios::binary) << r.out;
    const test::CliResult stats = runCli(
        seastateExecutable(), {"stats", file.string(), "--column", "eta_1", "--format", "json"});
    ASSERT_EQ(stats.status, 0) << stats.err;
    const nlohmann::json j = nlohmann::json::parse(stats.out);
    // As the rest-point record (StatsCommandTest): the spectrum's 2.1166 m within 15 %; the
    // Eulerian record differs from it at second order (a few cm).
    EXPECT_NEAR(j.at("hs").get<double>(), 2.1166, 0.15 * 2.1166);
    EXPECT_EQ(j.at("samples"), 3601);
}

TEST(ProbeGauge, AFoldOverTheGaugeIsFlaggedAndTheRecordKept) {
    // One steep measured bin: k a = 1.5, so the surface loops over its crests. The gauge at
    // x = 0 is under the loop at t = 0 (three crossings; the loop's top is a = 1.5 / k above).
    const auto file = std::filesystem::path(testing::TempDir()) / "steep.csv";
    std::ofstream(file) << "w,S\n1.0,2000\n1.1,0.001\n";
    const test::CliResult r =
        runCli(seastateExecutable(), {"probe", "--gauge", "--at", "0,0", "--spectrum-file",
                                      file.string(), "--directions", "1", "--duration", "20"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream lines(r.out);
    std::string line;
    std::getline(lines, line);
    EXPECT_EQ(line, "t (s),eta_1 (m),dx_1 (m),dz_1 (m),folded_1");
    int rows = 0, folded = 0;
    while (std::getline(lines, line)) {
        ++rows;
        folded += line.substr(line.rfind(',') + 1) == "1" ? 1 : 0;
    }
    EXPECT_EQ(rows, 201); // 20 s at the default 0.1 s
    EXPECT_GT(folded, 0);
    EXPECT_LT(folded, rows);
}
