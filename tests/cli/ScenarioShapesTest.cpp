// Scenario files of any shape under the 16 MiB cap are accepted or refused quickly and in bounded
// memory: each worst shape (ScenarioShapes.h) is written to a file and read by
// `seastate components --scenario FILE --at 0`, which must exit 0 (valid) or 2 (refused) within
// kMaxSeconds of wall time with a peak resident set below kMaxResidentBytes.
#include "ScenarioShapes.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace seastate::test {
/// Test names print the shape's name, not its bytes.
// NOLINTNEXTLINE(readability-identifier-naming): the name GoogleTest looks for
void PrintTo(const ScenarioShape& shape, std::ostream* out) {
    *out << shape.name;
}
} // namespace seastate::test

namespace {

namespace fs = std::filesystem;
using namespace seastate::test;

/// Each shape takes at most about 1 s and 80 MB on an idle 2-core machine (docs/limits.md); the
/// bound leaves room for a CI machine whose 2 cores are shared with other builds.
constexpr double kMaxSeconds = 3.0;
constexpr long kMaxResidentBytes = 200L << 20U;
/// A child still running after this long is killed (today's main took minutes on some shapes).
constexpr double kKillSeconds = 30.0;

struct Outcome {
    int status = -1;        ///< exit status, or 128 + signal
    double seconds = 0.0;   ///< wall time
    long residentBytes = 0; ///< peak resident set (ru_maxrss)
    std::string stderrText;
};

/// Runs seastate on `scenario` with stdout discarded and stderr to a file.
Outcome readScenario(const std::string& scenario, const std::string& errPath) {
    const auto start = std::chrono::steady_clock::now();
    const pid_t child = fork();
    if (child == 0) {
        const int devNull = open("/dev/null", O_RDWR);
        const int err = open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        dup2(devNull, 0);
        dup2(devNull, 1);
        dup2(err, 2);
        execl(SEASTATE_EXECUTABLE, SEASTATE_EXECUTABLE, "components", "--scenario",
              scenario.c_str(), "--at", "0", "--format", "csv", static_cast<char*>(nullptr));
        _exit(127);
    }
    Outcome outcome;
    int status = 0;
    rusage usage{};
    while (wait4(child, &status, WNOHANG, &usage) == 0) {
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (elapsed > kKillSeconds) {
            kill(child, SIGKILL);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    outcome.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    outcome.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    outcome.residentBytes = usage.ru_maxrss * 1024L;
    std::ifstream in(errPath);
    std::getline(in, outcome.stderrText);
    return outcome;
}

class ScenarioShapes : public testing::TestWithParam<ScenarioShape> {};

TEST_P(ScenarioShapes, AreAcceptedOrRefusedQuicklyInBoundedMemory) {
    const ScenarioShape shape = GetParam();
    const fs::path dir = fs::path(testing::TempDir()) / "seastate-shapes";
    fs::create_directories(dir);
    const fs::path file = dir / (std::string(shape.name) + ".json");
    {
        const std::string text = makeShape(shape.name);
        ASSERT_FALSE(text.empty());
        ASSERT_LE(text.size(), kShapeBytes);
        std::ofstream(file, std::ios::binary) << text;
    }
    // One stderr file per shape: ctest runs shapes in parallel.
    const Outcome got =
        readScenario(file.string(), (dir / (std::string(shape.name) + ".stderr")).string());
    fs::remove(file);
    EXPECT_EQ(got.status, shape.valid ? 0 : 2) << got.stderrText;
    EXPECT_LE(got.seconds, kMaxSeconds) << got.stderrText;
    EXPECT_LE(got.residentBytes, kMaxResidentBytes);
    if (!shape.valid) {
        EXPECT_EQ(got.stderrText.rfind("seastate: " + file.string() + ": ", 0), 0U)
            << got.stderrText;
    }
    std::cout << shape.name << ": exit " << got.status << ", " << got.seconds << " s, "
              << (got.residentBytes >> 20U) << " MiB peak resident\n";
}

INSTANTIATE_TEST_SUITE_P(WorstShapes, ScenarioShapes, testing::ValuesIn(scenarioShapes()),
                         [](const testing::TestParamInfo<ScenarioShape>& param) {
                             std::string name = param.param.name;
                             for (char& c : name) {
                                 c = c == '-' ? '_' : c;
                             }
                             return name;
                         });

} // namespace
