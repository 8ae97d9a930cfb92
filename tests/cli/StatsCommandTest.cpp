// `seastate stats` on records written by `seastate probe`: the spectrum's Hs comes back, bin
// centres are reported as repeating, random in-bin frequencies are not; bad records exit 2.
#include "CliRunner.h"
#include "TempDir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

using namespace seastate;
using test::runCli;
using test::seastateExecutable;
using test::TempDir;

namespace {

// Whether this build runs under AddressSanitizer (gcc defines the macro, clang has the feature).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

std::string writeTemp(const TempDir& dir, const std::string& name, const std::string& content) {
    std::string path = dir / name;
    std::ofstream(path, std::ios::binary) << content;
    return path;
}

nlohmann::json statsOfProbe(const TempDir& dir, const std::string& sampling,
                            const std::string& name) {
    const test::CliResult probe =
        runCli(seastateExecutable(), {"probe", "--duration", "1800", "--dt", "0.5", "--frequencies",
                                      sampling, "--seed", "11"});
    EXPECT_EQ(probe.status, 0) << probe.err;
    const std::string file = writeTemp(dir, name, probe.out);
    const test::CliResult stats = runCli(seastateExecutable(), {"stats", file, "--format", "json"});
    EXPECT_EQ(stats.status, 0) << stats.err;
    return nlohmann::json::parse(stats.out);
}

} // namespace

TEST(StatsCommand, ProbeRecordsShowRepetitionOnlyWithBinCentres) {
    const TempDir dir;
    const nlohmann::json centre = statsOfProbe(dir, "centre", "centre.csv");
    const nlohmann::json random = statsOfProbe(dir, "random", "random.csv");
    // One record's Hs: within 15 % of the spectrum's 2.1166 m (sampling error ~4 %, 3.5 sigma).
    EXPECT_NEAR(random.at("hs").get<double>(), 2.1166, 0.15 * 2.1166);
    EXPECT_EQ(random.at("samples"), 3601);
    EXPECT_GT(centre.at("repeat_correlation").get<double>(), 0.99);
    EXPECT_NEAR(std::remainder(centre.at("repeat_lag").get<double>(), 4.0 * M_PI / 0.1), 0.0,
                0.25 + 1e-9);
    EXPECT_LT(random.at("repeat_correlation").get<double>(), 0.6);
    EXPECT_EQ(random.at("heights").size(), 4U);
}

TEST(StatsCommand, BadRecordsAreUsageErrors) {
    const TempDir dir;
    const std::string noColumn = writeTemp(dir, "bad1.csv", "time,height\n0,1\n");
    const std::string badNumber = writeTemp(dir, "bad2.csv", "t,eta\n0,1\n0.5,x\n");
    const std::string tooShort = writeTemp(dir, "bad3.csv", "t,eta\n0,1\n0.5,2\n");
    for (const auto& [file, message] :
         {std::pair{noColumn, noColumn + " line 1: expected a header with a t column and an eta "
                                         "(or eta_1, dy) column (found \"time,height\")"},
          {badNumber, badNumber + " line 3: expected a number, found \"x\""},
          {tooShort, tooShort + ": record: at least 64 samples are needed (got 2)"}}) {
        const test::CliResult r = runCli(seastateExecutable(), {"stats", file});
        EXPECT_EQ(r.status, 2);
        EXPECT_TRUE(r.out.empty());
        EXPECT_EQ(r.err, "seastate: " + message + "\n");
    }
}

TEST(StatsCommand, AGaugeColumnIsReadBesideAGaugeWithEmptyCells) {
    // The GUI's gauge records: gauge 2, placed later, has empty cells (the row's last ones) before
    // its first sample; gauge 1's column reads, gauge 2's empty cell is named.
    std::string csv = "# SeaState wave gauges (Eulerian): 1 at x=0 z=0 m; 2 at x=5 z=5 m;\n"
                      "t,eta_1,dx_1,dz_1,eta_2,dx_2,dz_2\n";
    for (int i = 0; i < 200; ++i) {
        const std::string eta = std::to_string(std::sin(0.8 * 0.1 * i));
        csv +=
            std::to_string(0.1 * i) + "," + eta + ",0,0," + (i < 10 ? ",," : eta + ",0,0") + "\n";
    }
    const TempDir dir;
    const std::string file = writeTemp(dir, "gauges.csv", csv);
    const test::CliResult first =
        runCli(seastateExecutable(), {"stats", file, "--column", "eta_1", "--format", "json"});
    EXPECT_EQ(first.status, 0) << first.err;
    EXPECT_EQ(nlohmann::json::parse(first.out).at("samples"), 200);
    const test::CliResult second =
        runCli(seastateExecutable(), {"stats", file, "--column", "eta_2"});
    EXPECT_EQ(second.status, 2);
    EXPECT_EQ(second.err, "seastate: " + file + " line 3: expected a number, found \"\"\n");
}

// --plot: two PNG charts through VTK, which needs an X display; without one the command says how
// to get one before doing any work.
TEST(StatsCommand, PlotsAreTwoPngChartsAndNeedADisplay) {
    const test::CliResult probe =
        runCli(seastateExecutable(), {"probe", "--duration", "600", "--dt", "0.5"});
    ASSERT_EQ(probe.status, 0) << probe.err;
    const TempDir dir;
    const std::string file = writeTemp(dir, "plotted.csv", probe.out);
    const std::string prefix = dir / "plot";

    const char* display = std::getenv("DISPLAY");
    const std::string saved = display != nullptr ? display : "";
    ::unsetenv("DISPLAY");
    const test::CliResult headless =
        runCli(seastateExecutable(), {"stats", file, "--plot", prefix});
    if (display != nullptr) {
        ::setenv("DISPLAY", saved.c_str(), 1);
    }
    EXPECT_EQ(headless.status, 1) << headless.err;
    EXPECT_NE(headless.err.find("xvfb-run -a seastate stats"), std::string::npos) << headless.err;
    EXPECT_TRUE(headless.out.empty());
    EXPECT_FALSE(std::filesystem::exists(prefix + "-spectrum.png"));

    if (kAddressSanitizer) {
        // Under LeakSanitizer the X server's and Mesa's own allocations would fail the drawing
        // run; the drawing is tested by the ci preset.
        GTEST_SKIP() << "charts are drawn through Mesa, which a sanitizer build does not check";
    }
    if (std::system("command -v xvfb-run > /dev/null") != 0) {
        GTEST_SKIP() << "no xvfb-run to draw the charts with";
    }
    const test::CliResult drawn =
        runCli("/usr/bin/xvfb-run", {"-a", "-s", "-screen 0 1280x800x24", seastateExecutable(),
                                     "stats", file, "--plot", prefix});
    ASSERT_EQ(drawn.status, 0) << drawn.err;
    EXPECT_NE(drawn.out.find("hm0"), std::string::npos);
    for (const char* suffix : {"-spectrum.png", "-heights.png"}) {
        std::ifstream png(prefix + suffix, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(png)), std::istreambuf_iterator<char>());
        ASSERT_GT(bytes.size(), 24U) << suffix;
        EXPECT_EQ(bytes.substr(1, 3), "PNG") << suffix;
        // IHDR: big-endian width and height at bytes 16 and 20: 900 x 600.
        const auto be32 = [&](std::size_t at) {
            return (static_cast<unsigned>(static_cast<unsigned char>(bytes[at])) << 24U) |
                   (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 1])) << 16U) |
                   (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 2])) << 8U) |
                   static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 3]));
        };
        EXPECT_EQ(be32(16), 900U) << suffix;
        EXPECT_EQ(be32(20), 600U) << suffix;
        EXPECT_GT(bytes.size(), 8000U) << suffix << ": a blank page compresses to far less";
    }
}

TEST(StatsCommand, AShortRecordSaysItsPeakPeriodIsNotResolved) {
    // 40 s of the 14 m/s sea (Tp 10.2 s): four peak periods, far under the 20 needed.
    const test::CliResult probe =
        runCli(seastateExecutable(), {"probe", "--wind", "14", "--duration", "40", "--dt", "0.1"});
    ASSERT_EQ(probe.status, 0) << probe.err;
    const TempDir dir;
    const std::string file = writeTemp(dir, "short.csv", probe.out);
    const test::CliResult json = runCli(seastateExecutable(), {"stats", file, "--format", "json"});
    ASSERT_EQ(json.status, 0) << json.err;
    const nlohmann::json j = nlohmann::json::parse(json.out);
    EXPECT_TRUE(j.at("tp").is_null());
    EXPECT_FALSE(j.at("tp_resolved").get<bool>());
    EXPECT_EQ(j.at("segment"), 64); // a quarter of 401 samples, as a power of two
    EXPECT_DOUBLE_EQ(j.at("df").get<double>(), 1.0 / 6.4);
    EXPECT_EQ(j.at("spectrum").at("S_low").size(), j.at("spectrum").at("S").size());
    const test::CliResult table = runCli(seastateExecutable(), {"stats", file});
    ASSERT_EQ(table.status, 0) << table.err;
    EXPECT_NE(table.out.find("tp                      not resolved: the record (40 s)"),
              std::string::npos)
        << table.out;
}
