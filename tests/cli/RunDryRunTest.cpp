// `seastate run --dry-run`: the estimate (vis::estimateExport) printed as key: value lines
// without touching the output folder, its size on disk against real runs' folders, and the warning
// for a grid smaller than two peak wavelengths, which a real run prints too.
#include "ExportTestUtil.h"
#include "Process.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace seastate {
namespace {

namespace fs = std::filesystem;
using vis::test::ScratchDir;

// A small grid of a steady 10 m/s sea (1889 vertices, 336 components).
constexpr const char* kSmall = R"({
  "seed": 3,
  "wind": [{"time": 0, "speed": 10, "direction": 20}],
  "grid": {"cells": 32, "levels": 2},
  "output": {"fps": 10, "duration": 1}
})";

const std::string kCalmToGale = SEASTATE_SOURCE_DIR "/data/scenarios/calm-to-gale.json";

std::map<std::string, std::string> keyValues(const std::string& text) {
    std::map<std::string, std::string> values;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        const auto colon = line.find(": ");
        EXPECT_NE(colon, std::string::npos) << line;
        values[line.substr(0, colon)] = line.substr(colon + 2);
    }
    return values;
}

double folderBytes(const fs::path& dir) {
    double bytes = 0.0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        bytes += static_cast<double>(entry.file_size());
    }
    return bytes;
}

} // namespace

TEST(RunDryRun, PrintsTheEstimateAndWritesNothing) {
    const ScratchDir dir;
    const std::string scenario = (dir.path() / "small.json").string();
    std::ofstream(scenario) << kSmall;
    const fs::path out = dir.path() / "out";
    std::string text, err;
    ASSERT_EQ(test::runSeastate({"run", "--scenario", scenario, "--out", out.string(), "--dry-run",
                                 "--frames", "25", "--fixed-grid"},
                                text, err),
              0)
        << err;
    // A fixed grid of 32 cells, 2 levels at 1.23 m (an eighth of the 10 m/s band's shortest
    // wave): 79 m, under two of its 83 m peak wavelength. (A grid that follows the sea would
    // take 5.2 m, 4 peak wavelengths over 64 cells, and not be warned about.)
    EXPECT_EQ(err.rfind("seastate: warning: the grid covers 79 m, less than two peak wavelengths "
                        "(2 x 83 m) of the wind at t = 0 s",
                        0),
              0U)
        << err;
    EXPECT_FALSE(fs::exists(out));
    const auto values = keyValues(text);
    EXPECT_EQ(values.at("frames"), "25");
    EXPECT_EQ(values.at("grid_points"), "1889"); // 33^2 + (3 32^2 / 4 + 32)
    EXPECT_EQ(values.at("last_frame_time_s"), "2.4");
    for (const char* key : {"disk_bytes", "disk_size", "seconds", "time", "compression", "arrays",
                            "peak_wavelength_m", "grid_side_m", "memory_bytes"}) {
        EXPECT_EQ(values.count(key), 1U) << key;
    }
}

/// The estimate against a real run's folder, per compression and array choice: within 10 % (the
/// per-vertex sizes were measured on another sea and grid; docs/export.md "Estimates").
TEST(RunDryRun, TheSizeOnDiskIsWithinTenPercentOfARealRun) {
    const ScratchDir dir;
    const std::string scenario = (dir.path() / "small.json").string();
    std::ofstream(scenario) << kSmall;
    int n = 0;
    for (const auto& [compression, arrays] :
         {std::pair{"zlib", ""}, {"lz4", ""}, {"none", "Height"}, {"lz4", "Height,Jacobian"}}) {
        const fs::path out = dir.path() / ("out" + std::to_string(n++));
        std::vector<std::string> args{"run",   "--scenario",    scenario,
                                      "--out", out.string(),    "--frames",
                                      "20",    "--compression", compression};
        if (std::string(arrays).size() > 0) {
            args.insert(args.end(), {"--arrays", arrays});
        }
        std::string text, err;
        args.emplace_back("--dry-run");
        ASSERT_EQ(test::runSeastate(args, text, err), 0) << err;
        const double estimate = std::stod(keyValues(text).at("disk_bytes"));
        args.pop_back();
        ASSERT_EQ(test::runSeastate(args, text, err), 0) << err;
        const double real = folderBytes(out);
        EXPECT_NEAR(estimate, real, 0.10 * real) << compression << " " << arrays;
    }
}

TEST(RunDryRun, AGridSmallerThanTwoPeakWavelengthsIsWarnedAboutInBothModes) {
    const ScratchDir dir;
    const std::string warning = "seastate: warning: the grid covers 109 m, less than two peak "
                                "wavelengths (2 x 333 m) of the wind at t = 70 s";
    std::string text, err;
    // A grid held in place keeps the 3 m/s start's spacing (0.21 m, 128 cells, 3 levels); the
    // 20 m/s end's peak wavelength is 2 pi g / w_p^2 with w_p = 8.596 / 20 rad/s.
    ASSERT_EQ(test::runSeastate({"run", "--scenario", kCalmToGale, "--out",
                                 (dir.path() / "a").string(), "--dry-run", "--fixed-grid"},
                                text, err),
              0);
    EXPECT_EQ(err.rfind(warning, 0), 0U) << err;
    const double wp = std::pow(4.0 * 0.74 / 5.0, 0.25) * 9.8 / 20.0; // PM peak (DESIGN.md 2.1)
    EXPECT_NEAR(std::stod(keyValues(text).at("peak_wavelength_m")), 2.0 * M_PI * 9.8 / (wp * wp),
                0.05 + 1e-9); // printed to 0.1 m
    // The first 10 s are calm (3 m/s, 3.3 m): no warning for them.
    ASSERT_EQ(
        test::runSeastate({"run", "--scenario", kCalmToGale, "--out", (dir.path() / "b").string(),
                           "--dry-run", "--duration", "9", "--fixed-grid"},
                          text, err),
        0);
    EXPECT_EQ(err, "");
    // A real run warns at its start, then runs.
    ASSERT_EQ(
        test::runSeastate({"run", "--scenario", kCalmToGale, "--out", (dir.path() / "c").string(),
                           "--from", "100", "--frames", "1", "--fixed-grid"},
                          text, err),
        0);
    EXPECT_EQ(err.rfind(warning, 0), 0U) << err;
    EXPECT_TRUE(fs::exists(dir.path() / "c" / "surface.pvd"));
}

TEST(RunDryRun, AGridThatFollowsTheSeaIsNotWarnedAbout) {
    const ScratchDir dir;
    std::string text, err;
    // Without --fixed-grid the spacing follows the gale: the grid at 20 m/s covers 4 of its 333 m
    // peak wavelength, seaSpacing's max(lambda_min / 8, 4 lambda_p / 512).
    ASSERT_EQ(test::runSeastate({"run", "--scenario", kCalmToGale, "--out",
                                 (dir.path() / "a").string(), "--dry-run"},
                                text, err),
              0);
    EXPECT_EQ(err, "");
    EXPECT_GE(std::stod(keyValues(text).at("grid_side_m")), 4.0 * 333.0);
}

} // namespace seastate
