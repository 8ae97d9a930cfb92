// The conventions every command shares, checked against core: the model options a command's
// choices need (spectrum --spectrum tma --depth, --spectrum-file), summary as JSON and of a
// scenario, --precision and its default, a calm sea without "inf", stats reading a gauge record
// as it is, run --dry-run without --out.
#include "CliRunner.h"

#include <seastate/core/common/NumberText.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/core/spectra/Spectrum.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace seastate;
using test::runCli;
using test::seastateExecutable;
namespace fs = std::filesystem;

namespace {

const std::string kConventionsData = SEASTATE_DATA_DIR;
const std::string kScenario = kConventionsData + "/scenarios/wind-turns-90.json";

test::CliResult ok(const std::vector<std::string>& args) {
    test::CliResult r = runCli(seastateExecutable(), args);
    EXPECT_EQ(r.status, 0) << r.err;
    return r;
}

nlohmann::json json(std::vector<std::string> args) {
    args.insert(args.end(), {"--format", "json"});
    return nlohmann::json::parse(ok(args).out);
}

/// The rows of a two-column CSV after its header.
std::vector<std::pair<double, double>> pairs(const std::string& csv, std::string& header) {
    std::istringstream in(csv);
    std::getline(in, header);
    std::vector<std::pair<double, double>> rows;
    for (std::string line; std::getline(in, line);) {
        double a = 0.0, b = 0.0;
        EXPECT_TRUE(core::readDecimal(line.substr(0, line.find(',')), a)) << line;
        EXPECT_TRUE(core::readDecimal(line.substr(line.find(',') + 1), b)) << line;
        rows.emplace_back(a, b);
    }
    return rows;
}

void expectConventionsUsageError(const std::vector<std::string>& args, const std::string& part) {
    const test::CliResult r = runCli(seastateExecutable(), args);
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

fs::path ownFile(const std::string& name, const std::string& content) {
    const fs::path path = fs::temp_directory_path() /
                          ("seastate-conventions-" + std::to_string(::getpid()) + "-" + name);
    std::ofstream(path) << content;
    return path;
}

} // namespace

TEST(OutputConventions, SpectrumTakesTheDepthTmaNeedsAndAgreesWithCore) {
    std::string header;
    const auto rows = pairs(ok({"spectrum", "--spectrum", "tma", "--depth", "15", "--wind", "12",
                                "--samples", "7", "--format", "csv", "--precision", "17"})
                                .out,
                            header);
    EXPECT_EQ(header, "w (rad/s),S (m^2 s/rad)");
    core::SpectrumParams p;
    p.model = core::SpectrumModel::Tma;
    p.windSpeed = 12.0;
    p.depth = 15.0;
    const auto tma = core::makeSpectrum(p);
    ASSERT_EQ(rows.size(), 7U);
    for (const auto& [w, s] : rows) {
        EXPECT_EQ(s, tma->density(w)) << w; // 17 digits read back exactly
    }
    expectConventionsUsageError({"spectrum", "--spectrum", "tma"}, "--spectrum tma needs --depth");
}

TEST(OutputConventions, SpectrumOfAMeasuredRecordCarriesItsHs) {
    const std::string file = kConventionsData + "/ndbc/41010.data_spec";
    const nlohmann::json spectrum =
        json({"spectrum", "--spectrum-file", file, "--record", "2020-06-08 03:50"});
    const nlohmann::json summary =
        json({"summary", "--spectrum-file", file, "--record", "2020-06-08 03:50"});
    EXPECT_EQ(spectrum.at("spectrum"), "measured");
    EXPECT_EQ(spectrum.at("record"), "2020-06-08 03:50");
    EXPECT_EQ(spectrum.at("hs_full").get<double>(), summary.at("hs_full").get<double>());
    EXPECT_NEAR(spectrum.at("hs_full").get<double>(), 1.11885, 5e-6);
    EXPECT_EQ(spectrum.at("band").at("count"), 46);
}

TEST(OutputConventions, SummaryJsonAgreesWithCoreExactly) {
    const nlohmann::json j =
        json({"summary", "--wind", "12.5", "--directions", "8", "--seed", "3"});
    core::SeaParams p;
    p.windSpeed = 12.5;
    p.directions = 8;
    p.seed = 3;
    const core::ComponentSet set = core::buildComponents(p);
    const core::SeaDiagnostics d = core::diagnose(set);
    EXPECT_EQ(j.at("class"), set.seaStateClass);
    EXPECT_EQ(j.at("component_count"), d.componentCount);
    EXPECT_EQ(j.at("w_peak").get<double>(), d.peakFrequency);
    EXPECT_EQ(j.at("tp").get<double>(), d.tp);
    EXPECT_EQ(j.at("tm02").get<double>(), d.tm02);
    EXPECT_EQ(j.at("hs_full").get<double>(), d.hsFull);
    EXPECT_EQ(j.at("hs_components").get<double>(), d.hsComponents);
    EXPECT_EQ(j.at("energy").get<double>(), d.energy);
    EXPECT_EQ(j.at("units").at("hs_full"), "m");
    const nlohmann::json calm = json({"summary", "--wind", "0"});
    EXPECT_TRUE(calm.at("w_peak").is_null());
    EXPECT_TRUE(calm.at("tp").is_null());
}

TEST(OutputConventions, SummaryOfAScenarioIsItsLiveSeaAtTheTime) {
    const nlohmann::json summary = json({"summary", "--scenario", kScenario, "--at", "25"});
    const nlohmann::json live = json({"components", "--scenario", kScenario, "--at", "25"});
    EXPECT_EQ(summary.at("time").get<double>(), live.at("time").get<double>());
    EXPECT_EQ(summary.at("hs_live").get<double>(), live.at("hs_components").get<double>());
    EXPECT_EQ(summary.at("hs_target").get<double>(), live.at("hs_target").get<double>());
    EXPECT_EQ(summary.at("live_components"), live.at("components").size());
    EXPECT_EQ(summary.at("hs_full").get<double>(), live.at("hs_full").get<double>());
    const std::string text = ok({"summary", "--scenario", kScenario, "--at", "25"}).out;
    EXPECT_NE(text.find("t = 25 s"), std::string::npos) << text;
    expectConventionsUsageError({"summary", "--scenario", kScenario, "--wind", "5"},
                                "--wind cannot be combined with --scenario");
    expectConventionsUsageError({"summary", "--at", "5"}, "--at needs --scenario");
}

TEST(OutputConventions, NumbersPrintAtSixDigitsUnlessToldOtherwise) {
    core::SpectrumParams p;
    const auto pm = core::makeSpectrum(p);
    for (const auto& [precision, tolerance] : {std::pair{"", 5e-6}, {"3", 5e-3}, {"17", 0.0}}) {
        std::vector<std::string> args{
            "spectrum",  "--from", "0.5",      "--to", "1.5",
            "--samples", "5",      "--format", "csv"}; // w = 0.5, 0.75, ... at any precision
        if (*precision != '\0') {
            args.insert(args.end(), {"--precision", precision});
        }
        std::string header;
        for (const auto& [w, s] : pairs(ok(args).out, header)) {
            EXPECT_NEAR(s, pm->density(w), tolerance * pm->density(w)) << precision;
            if (*precision == '\0') {
                EXPECT_EQ(core::formatDecimal(s, 6), core::formatDecimal(pm->density(w), 6));
            }
        }
    }
    const std::string summary = ok({"summary"}).out;
    EXPECT_NE(summary.find("Hs full spectrum    2.13516 m\n"), std::string::npos) << summary;
    expectConventionsUsageError({"spectrum", "--precision", "0"}, "--precision");
    expectConventionsUsageError({"probe", "--precision", "18"}, "--precision");
    expectConventionsUsageError({"stats", "x.csv", "--precision", "0x10"}, "--precision");
}

TEST(OutputConventions, ACalmSeaPrintsNoInfinity) {
    const std::string text = ok({"summary", "--wind", "0"}).out;
    EXPECT_EQ(text.find("inf"), std::string::npos) << text;
    EXPECT_NE(text.find("peak frequency      none (calm sea)"), std::string::npos) << text;
    const std::string table = ok({"components", "--wind", "0"}).out;
    EXPECT_EQ(table.find("inf"), std::string::npos) << table;
}

TEST(OutputConventions, StatsReadsAOneGaugeRecordAsItIs) {
    const test::CliResult one = ok({"probe", "--gauge", "--at", "5,5", "--duration", "400"});
    const fs::path single = ownFile("one-gauge.csv", one.out);
    const nlohmann::json j = json({"stats", single.string()});
    EXPECT_EQ(j.at("column"), "eta_1");
    const nlohmann::json named = json({"stats", single.string(), "--column", "eta_1"});
    EXPECT_EQ(j.at("hs").get<double>(), named.at("hs").get<double>());
    // Two gauges: which one is the reader's choice, and the message says how to make it.
    const test::CliResult two =
        ok({"probe", "--gauge", "--at", "5,5", "--at", "9,9", "--duration", "400"});
    const fs::path both = ownFile("two-gauges.csv", two.out);
    expectConventionsUsageError(
        {"stats", both.string()},
        "the record has 2 eta columns (eta_1, eta_2): choose one with --column, "
        "such as --column eta_1");
    EXPECT_EQ(json({"stats", both.string(), "--column", "eta_2"}).at("column"), "eta_2");
    fs::remove(single);
    fs::remove(both);
}

TEST(OutputConventions, RunDryRunNeedsNoOutputFolder) {
    const test::CliResult r = ok({"run", "--scenario", kScenario, "--dry-run", "--frames", "3"});
    EXPECT_NE(r.out.find("frames: 3\n"), std::string::npos) << r.out;
    expectConventionsUsageError({"run", "--scenario", kScenario}, "--out is required");
}
