// The memory estimate behind the 2 GB cap (core::estimateResources, docs/limits.md) against the
// peak resident set size of real `seastate run` processes, over grid sizes, array sets and
// compressions: it must be within 20 % of what is measured.
#include "Process.h"

#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/ResourceEstimate.h>
#include <seastate/core/session/Scenario.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace seastate {
namespace {

namespace fs = std::filesystem;

struct MemoryCase {
    int cells;
    int levels;
    const char* arrays; ///< JSON list of output arrays
    const char* compression;
};

class MemoryEstimate : public testing::TestWithParam<MemoryCase> {};

TEST_P(MemoryEstimate, IsWithinTwentyPercentOfTheMeasuredPeak) {
    const MemoryCase& c = GetParam();
    const fs::path dir =
        fs::temp_directory_path() / ("seastate-memory-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string scenarioPath = (dir / "scenario.json").string();
    std::ofstream(scenarioPath) << R"({"wind": [{"time": 0, "speed": 10, "direction": 0}],)"
                                << R"("grid": {"cells": )" << c.cells << R"(, "levels": )"
                                << c.levels << "},"
                                << R"("output": {"fps": 10, "duration": 1, "arrays": )" << c.arrays
                                << R"(, "compression": ")" << c.compression << R"("}})";
    const double estimate = core::estimateResources(app::loadScenarioFile(scenarioPath)).bytes;

    // Three frames fill the run's three frame buffers (one evaluated while two are written).
    const pid_t child = test::startSeastate(
        {"run", "--scenario", scenarioPath, "--out", (dir / "out").string(), "--frames", "3"}, {});
    long peakKiB = 0;
    ASSERT_EQ(test::waitExit(child, &peakKiB), 0);
    const double measured = static_cast<double>(peakKiB) * 1024.0;
    fs::remove_all(dir);

    RecordProperty("estimate_MB", std::to_string(estimate / 1e6));
    RecordProperty("measured_MB", std::to_string(measured / 1e6));
    EXPECT_NEAR(estimate / measured, 1.0, 0.2)
        << c.cells << " cells, " << c.levels << " levels, arrays " << c.arrays << ", "
        << c.compression << ": estimated " << estimate / 1e6 << " MB, measured peak "
        << measured / 1e6 << " MB";
}

constexpr const char* kAll = R"(["Displacement", "Height", "HorizontalDisplacement", "Jacobian",
                                "Normals", "RestPosition"])";

INSTANTIATE_TEST_SUITE_P(
    GridsArraysAndCompressions, MemoryEstimate,
    testing::Values(MemoryCase{128, 3, R"(["Height"])", "lz4"},
                    MemoryCase{512, 3, R"(["Height"])", "none"}, MemoryCase{512, 4, kAll, "zlib"},
                    MemoryCase{1024, 3, R"(["Displacement", "Height", "Jacobian", "Normals"])",
                               "lz4"}),
    [](const testing::TestParamInfo<MemoryCase>& param) {
        const MemoryCase& c = param.param;
        const std::string arrays = std::string(c.arrays) == R"(["Height"])" ? "Height"
                                   : std::string(c.arrays) == kAll          ? "AllArrays"
                                                                            : "DefaultArrays";
        return std::to_string(c.cells) + "Cells" + std::to_string(c.levels) + "Levels" + arrays +
               c.compression;
    });

} // namespace
} // namespace seastate
