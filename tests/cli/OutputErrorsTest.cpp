// Failures every command must report: standard output that cannot be written (a full disk, here
// /dev/full) is exit status 1 with a message, never a success with truncated output; and names in
// messages are quoted, so a newline in a path cannot split the one line of an error.
#include "Process.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace seastate {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = SEASTATE_SOURCE_DIR "/data/scenarios/moving-viewpoint.json";

struct Scratch {
    Scratch() : path(fs::temp_directory_path() / ("seastate-out-" + std::to_string(getpid()))) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~Scratch() { fs::remove_all(path); }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
    fs::path path;
};

class FullStdout : public testing::TestWithParam<std::vector<std::string>> {};

TEST_P(FullStdout, IsAnErrorWithStatus1AndAMessage) {
    const Scratch scratch;
    test::ProcessOptions options;
    options.stdoutPath = "/dev/full";
    options.stderrPath = (scratch.path / "err").string();
    const auto start = std::chrono::steady_clock::now();
    const int status = test::waitExit(test::startSeastate(GetParam(), options));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string err = test::readFile(options.stderrPath);
    EXPECT_EQ(status, 1) << err;
    EXPECT_NE(err.find("cannot write standard output: No space left on device"), std::string::npos)
        << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    // A long streamed output stops at the first failed write, not after computing it all.
    EXPECT_LT(seconds, 20.0);
}

INSTANTIATE_TEST_SUITE_P(
    EveryCommand, FullStdout,
    testing::Values(std::vector<std::string>{"summary"},
                    std::vector<std::string>{"spectrum", "--format", "json"},
                    std::vector<std::string>{"components", "--format", "csv"},
                    std::vector<std::string>{"probe", "--duration", "10"},
                    std::vector<std::string>{"transition", "--scenario", kScenario},
                    // Would stream about 600 MB of rows: must stop at once.
                    std::vector<std::string>{"transition", "--scenario", kScenario, "--totals",
                                             "--dt", "0.001", "--every", "1", "--duration", "9000"},
                    std::vector<std::string>{"--help"}),
    [](const testing::TestParamInfo<std::vector<std::string>>& param) {
        // "transition_dt_0_001", say: the words of the command line, letters and digits only.
        std::string name = std::to_string(param.index);
        for (const std::string& word : param.param) {
            if (word.find('/') != std::string::npos) {
                continue; // a file name
            }
            name += '_';
            for (const char c : word) {
                name += std::isalnum(static_cast<unsigned char>(c)) != 0 ? c : '_';
            }
        }
        return name;
    });

// The largest outputs the caps allow stay under the 2 GB memory cap (docs/limits.md): 1e7 spectrum
// rows were 2.3 GB as a table held whole before they were streamed.
class LargeOutputs : public testing::TestWithParam<std::vector<std::string>> {};

TEST_P(LargeOutputs, StayUnderTheMemoryCap) {
    long peakKiB = 0;
    ASSERT_EQ(test::waitExit(test::startSeastate(GetParam(), {}), &peakKiB), 0);
    EXPECT_LT(static_cast<double>(peakKiB) * 1024.0, 2.0e9) << peakKiB / 1024 << " MiB";
}

INSTANTIATE_TEST_SUITE_P(AtTheCaps, LargeOutputs,
                         testing::Values(std::vector<std::string>{"spectrum", "--samples",
                                                                  "10000000"},
                                         std::vector<std::string>{"spectrum", "--samples",
                                                                  "10000000", "--format", "json"}),
                         [](const testing::TestParamInfo<std::vector<std::string>>& param) {
                             return param.param.size() > 3 ? std::string("SpectrumJson")
                                                           : std::string("SpectrumTable");
                         });

TEST(QuotedNames, ANewlineInAPathStaysInsideTheOneLineOfTheMessage) {
    const Scratch scratch;
    const fs::path file = scratch.path / "two\nlines";
    std::ofstream(file) << "not a folder\n";
    test::ProcessOptions options;
    options.stderrPath = (scratch.path / "err").string();
    const int status = test::waitExit(test::startSeastate(
        {"run", "--scenario", kScenario, "--out", file.string(), "--frames", "1"}, options));
    const std::string err = test::readFile(options.stderrPath);
    EXPECT_EQ(status, 2) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find("two\\nlines\": it is not a folder"), std::string::npos) << err;
}

} // namespace
} // namespace seastate
