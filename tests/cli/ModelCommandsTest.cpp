// The summary, spectrum, components and probe commands against the core library.
#include "CliRunner.h"

#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Compass.h>
#include <seastate/core/evaluation/ReferenceEvaluator.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>

using namespace seastate;
using test::runCli;
using test::seastateExecutable;

namespace {
nlohmann::json runModelJson(const std::vector<std::string>& args) {
    const test::CliResult r = runCli(seastateExecutable(), args);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    return nlohmann::json::parse(r.out);
}
} // namespace

TEST(ComponentsCommand, JsonAgreesWithTheLibraryExactly) {
    const nlohmann::json j = runModelJson({"components", "--wind", "12.5", "--direction", "30",
                                           "--directions", "8", "--seed", "7", "--format", "json"});
    core::SeaParams p;
    p.windSpeed = 12.5;
    p.direction = core::wrapAngle(core::degToRad(30.0));
    p.directions = 8;
    p.seed = 7;
    const core::ComponentSet set = core::buildComponents(p);
    const core::SeaDiagnostics d = core::diagnose(set);
    // JSON numbers are written with 17 significant digits, so doubles round-trip exactly.
    EXPECT_EQ(j.at("wind_speed").get<double>(), 12.5);
    EXPECT_EQ(j.at("direction_deg").get<double>(), core::radToDeg(p.direction));
    EXPECT_EQ(j.at("seed").get<int>(), 7);
    EXPECT_EQ(j.at("class").get<int>(), 4);
    EXPECT_EQ(j.at("directions").get<int>(), 8);
    EXPECT_EQ(j.at("band").at("count").get<int>(), 14);
    EXPECT_EQ(j.at("band").at("dw").get<double>(), 0.1);
    EXPECT_EQ(j.at("w_peak").get<double>(), d.peakFrequency);
    EXPECT_EQ(j.at("hs_full").get<double>(), d.hsFull);
    EXPECT_EQ(j.at("hs_band").get<double>(), d.hsBand);
    EXPECT_EQ(j.at("hs_components").get<double>(), d.hsComponents);
    const auto& list = j.at("components");
    ASSERT_EQ(list.size(), set.components.size());
    for (std::size_t n = 0; n < list.size(); ++n) {
        const core::WaveComponent& c = set.components[n];
        EXPECT_EQ(list[n].at("w").get<double>(), c.w);
        EXPECT_EQ(list[n].at("theta_deg").get<double>(),
                  core::wrapDegrees(core::radToDeg(c.theta)));
        EXPECT_EQ(list[n].at("k").get<double>(), c.k);
        EXPECT_EQ(list[n].at("amplitude").get<double>(), c.amplitude);
        EXPECT_EQ(list[n].at("phase").get<double>(), c.phase);
        EXPECT_EQ(list[n].at("dw").get<double>(), c.dw);
        EXPECT_EQ(list[n].at("dtheta_deg").get<double>(), core::radToDeg(c.dtheta));
    }
}

TEST(ComponentsCommand, CsvHasOneRowPerComponent) {
    const test::CliResult r = runCli(seastateExecutable(), {"components", "--format", "csv"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream in(r.out);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "i,j,w (rad/s),theta_deg (deg),k (rad/m),amplitude (m),phase (rad),"
                    "dw (rad/s),dtheta_deg (deg)");
    int rows = 0;
    while (std::getline(in, line)) {
        ++rows;
    }
    EXPECT_EQ(rows, 21 * 16);
}

TEST(SpectrumCommand, JsonAgreesWithTheLibrary) {
    const nlohmann::json j = runModelJson({"spectrum", "--wind", "15", "--from", "0.2", "--to", "2",
                                           "--samples", "10", "--format", "json"});
    const auto pm = core::makeSpectrum({core::SpectrumModel::PiersonMoskowitz, 15.0, 9.8, 1e5});
    EXPECT_EQ(j.at("spectrum"), "pm");
    EXPECT_EQ(j.at("class").get<int>(), 5);
    EXPECT_EQ(j.at("gravity").get<double>(), 9.8);
    EXPECT_EQ(j.at("w_peak").get<double>(), pm->peakFrequency());
    const auto w = j.at("w").get<std::vector<double>>();
    const auto s = j.at("S").get<std::vector<double>>();
    ASSERT_EQ(w.size(), 10U);
    EXPECT_EQ(w.front(), 0.2);
    EXPECT_EQ(w.back(), 2.0);
    for (std::size_t i = 0; i < w.size(); ++i) {
        EXPECT_EQ(s[i], pm->density(w[i]));
    }
}

TEST(SpectrumCommand, JonswapAndCalmSea) {
    const nlohmann::json j = runModelJson({"spectrum", "--wind", "10", "--spectrum", "jonswap",
                                           "--fetch", "50000", "--format", "json"});
    EXPECT_EQ(j.at("spectrum"), "jonswap");
    EXPECT_EQ(j.at("fetch").get<double>(), 50000.0);
    const nlohmann::json calm = runModelJson({"spectrum", "--wind", "0", "--format", "json"});
    EXPECT_TRUE(calm.at("w_peak").is_null()); // +inf has no JSON spelling
    EXPECT_EQ(calm.at("hs_full").get<double>(), 0.0);
}

TEST(ProbeCommand, CsvMatchesTheReferenceEvaluator) {
    const test::CliResult r =
        runCli(seastateExecutable(),
               {"probe", "--wind", "9", "--x0", "12", "--z0", "-3", "--t0", "100", "--duration",
                "2", "--dt", "0.5", "--reference", "--precision", "12"});
    ASSERT_EQ(r.status, 0) << r.err;
    core::SeaParams p;
    p.windSpeed = 9.0;
    const core::ComponentSet set = core::buildComponents(p);
    std::istringstream in(r.out);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "t (s),dx (m),dy (m),dz (m)");
    int rows = 0;
    while (std::getline(in, line)) {
        double t = 0, dx = 0, dy = 0, dz = 0;
        ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &t, &dx, &dy, &dz), 4) << line;
        EXPECT_DOUBLE_EQ(t, 100.0 + 0.5 * rows);
        const core::SurfaceSample s = core::evaluateReference(set.components, 12.0, -3.0, t);
        // Printed with 12 significant digits: |error| <= 5e-12 |value| (plus 1e-15 near zero).
        EXPECT_NEAR(dx, s.dx, 5e-12 * std::abs(s.dx) + 1e-15);
        EXPECT_NEAR(dy, s.dy, 5e-12 * std::abs(s.dy) + 1e-15);
        EXPECT_NEAR(dz, s.dz, 5e-12 * std::abs(s.dz) + 1e-15);
        ++rows;
    }
    EXPECT_EQ(rows, 5);
}

TEST(SummaryCommand, PrintsTheSeaState) {
    const test::CliResult r = runCli(seastateExecutable(), {"summary"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("sea-state class     3 (moderate)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Hs full spectrum    2.13516 m"), std::string::npos) << r.out;
}

TEST(Cli, HelpAndVersion) {
    const test::CliResult help = runCli(seastateExecutable(), {"--help"});
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("components"), std::string::npos);
    const test::CliResult sub = runCli(seastateExecutable(), {"probe", "--help"});
    EXPECT_EQ(sub.status, 0);
    EXPECT_NE(sub.out.find("--dt"), std::string::npos);
    const test::CliResult version = runCli(seastateExecutable(), {"--version"});
    EXPECT_EQ(version.status, 0);
    EXPECT_EQ(version.out.rfind("seastate ", 0), 0U) << version.out;
}
