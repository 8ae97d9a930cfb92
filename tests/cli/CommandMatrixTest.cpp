// Every command with every model option and every output format, run as a process: each must
// succeed, name the unit of every CSV column and JSON number, print no "inf" or "nan", and print
// CSV numbers at the default 6 significant digits.
#include "CliRunner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <unistd.h>

using seastate::test::runCli;
using seastate::test::seastateExecutable;
namespace fs = std::filesystem;

namespace {

using Args = std::vector<std::string>;

const std::string kData = SEASTATE_DATA_DIR;

/// One value of each model option (or a group of options that go together).
struct ModelVariant {
    std::string name;
    Args args;
    bool spectrumOption; ///< whether S(w) depends on it (`seastate spectrum` takes it)
};

const std::vector<ModelVariant>& modelVariants() {
    static const std::vector<ModelVariant> kVariants{
        {"defaults", {}, true},
        {"calm", {"--wind", "0"}, true},
        {"wind", {"--wind", "14.5"}, true},
        {"jonswap", {"--spectrum", "jonswap", "--fetch", "50000"}, true},
        {"tma", {"--spectrum", "tma", "--depth", "20"}, true},
        {"depth", {"--depth", "30"}, true},
        {"gravity", {"--gravity", "9.81"}, true},
        {"ndbc",
         {"--spectrum-file", kData + "/ndbc/41010.data_spec", "--record", "2020-06-08 03:50",
          "--bin-edges", "ndbc"},
         true},
        {"ndbcFourier",
         {"--spectrum-file", kData + "/ndbc/41010w2019part.txt.gz", "--direction-estimator",
          "fourier"},
         false},
        {"direction", {"--direction", "30"}, false},
        {"directions", {"--directions", "3"}, false},
        {"cos2s", {"--spreading", "cos2s", "--s", "4"}, false},
        {"paperLiteral", {"--spreading", "paper-literal"}, false},
        {"seed", {"--seed", "7"}, false},
        {"random", {"--frequencies", "random"}, false},
        {"band", {"--w-min", "0.5", "--w-max", "1.5", "--dw", "0.25"}, false},
    };
    return kVariants;
}

/// Names that are counts, indices, flags or ratios: they have no unit.
bool unitless(const std::string& name) {
    static const std::set<std::string> kNames{"i",
                                              "j",
                                              "id",
                                              "class",
                                              "seed",
                                              "directions",
                                              "count",
                                              "components",
                                              "segments",
                                              "segment",
                                              "samples",
                                              "component_count",
                                              "dof",
                                              "waves",
                                              "level",
                                              "observed",
                                              "rayleigh",
                                              "steepness",
                                              "live_components",
                                              "p_h_above_hs",
                                              "p_crest_above_hs_half",
                                              "rayleigh_e_minus_2",
                                              "repeat_correlation",
                                              "confidence",
                                              "tp_resolved"};
    static const std::regex numbered("(folded|dry)_[0-9]+");
    return kNames.count(name) > 0 || std::regex_match(name, numbered);
}

/// Significant digits of a printed number ("0.00123" has 3, "1.5e-07" 2).
int significantDigits(std::string text) {
    const std::size_t e = text.find_first_of("eE");
    text = text.substr(0, e);
    std::string digits;
    for (const char c : text) {
        if (c >= '0' && c <= '9') {
            digits += c;
        }
    }
    const std::size_t first = digits.find_first_not_of('0');
    return first == std::string::npos ? 1 : static_cast<int>(digits.size() - first);
}

/// The CSV's header (after # comment lines) names every column's unit; every number has at most
/// 6 significant digits.
void expectCsv(const std::string& what, const std::string& text) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line) && line.rfind('#', 0) == 0) {
    }
    static const std::regex withUnit(R"([A-Za-z_][A-Za-z0-9_]* \([^()]+\))");
    std::istringstream header(line);
    int columns = 0;
    for (std::string cell; std::getline(header, cell, ',');) {
        ++columns;
        EXPECT_TRUE(std::regex_match(cell, withUnit) || unitless(cell))
            << what << ": header cell '" << cell << "' names no unit in '" << line << "'";
    }
    EXPECT_GT(columns, 1) << what;
    for (int row = 0; row < 50 && std::getline(in, line); ++row) {
        std::istringstream cells(line);
        for (std::string cell; std::getline(cells, cell, ',');) {
            EXPECT_LE(significantDigits(cell), 6) << what << ": '" << cell << "' in " << line;
        }
    }
}

/// Every number (or null) of a JSON document, at any depth, has its key in "units" or is a count.
void expectUnits(const std::string& what, const nlohmann::json& j, const nlohmann::json& units) {
    if (j.is_array()) {
        for (const nlohmann::json& item : j) {
            expectUnits(what, item, units);
        }
        return;
    }
    if (!j.is_object()) {
        return;
    }
    for (const auto& [key, value] : j.items()) {
        if (key == "units") {
            continue;
        }
        const bool numeric = value.is_number() || value.is_null() ||
                             (value.is_array() && !value.empty() && value[0].is_number());
        if (numeric) {
            EXPECT_TRUE(units.contains(key) || unitless(key))
                << what << ": JSON key '" << key << "' has no unit in " << units.dump();
        } else {
            expectUnits(what, value, units);
        }
    }
}

void expectNoInfinity(const std::string& what, const std::string& text) {
    static const std::regex word(R"((^|[^A-Za-z])(-?inf|nan)([^A-Za-z]|$))");
    EXPECT_FALSE(std::regex_search(text, word)) << what << ":\n" << text.substr(0, 2000);
}

/// Runs `args --format format` and checks the output of that format.
void expectOutput(const Args& args, const std::string& format) {
    Args all = args;
    all.insert(all.end(), {"--format", format});
    std::string what = "seastate";
    for (const std::string& a : all) {
        what += " " + a;
    }
    const seastate::test::CliResult r = runCli(seastateExecutable(), all);
    ASSERT_EQ(r.status, 0) << what << ": " << r.err;
    ASSERT_FALSE(r.out.empty()) << what;
    expectNoInfinity(what, r.out);
    if (format == "csv") {
        expectCsv(what, r.out);
    } else if (format == "json") {
        const nlohmann::json j = nlohmann::json::parse(r.out);
        ASSERT_TRUE(j.contains("units") && j["units"].is_object()) << what;
        for (const auto& [key, unit] : j["units"].items()) {
            EXPECT_TRUE(unit.is_string() && !unit.get<std::string>().empty()) << what << key;
        }
        expectUnits(what, j, j["units"]);
    }
}

/// A command of the model options, its arguments and its formats.
struct ModelCommand {
    std::string name;
    Args args;
    std::vector<std::string> formats;
    bool spectrumOnly; ///< takes only the options S(w) depends on
};

const std::vector<ModelCommand>& modelCommands() {
    static const std::vector<ModelCommand> kCommands{
        {"summary", {"summary"}, {"table", "json"}, false},
        {"spectrum", {"spectrum", "--samples", "20"}, {"table", "csv", "json"}, true},
        {"components", {"components"}, {"table", "csv", "json"}, false},
        {"probe", {"probe", "--duration", "1", "--dt", "0.5"}, {"csv", "json"}, false},
        {"gauge",
         {"probe", "--gauge", "--at", "0,0", "--at", "10,5", "--duration", "1", "--dt", "0.5"},
         {"csv", "json"},
         false},
        {"kinematics",
         {"kinematics", "--at", "0,-5,0", "--duration", "1", "--dt", "0.5"},
         {"csv", "json"},
         false},
    };
    return kCommands;
}

struct Case {
    std::size_t command;
    std::size_t variant;
};

class ModelOptionMatrix : public testing::TestWithParam<Case> {};

TEST_P(ModelOptionMatrix, RunsInEveryFormatWithUnits) {
    const ModelCommand& command = modelCommands()[GetParam().command];
    const ModelVariant& variant = modelVariants()[GetParam().variant];
    Args args = command.args;
    args.insert(args.end(), variant.args.begin(), variant.args.end());
    if (command.spectrumOnly && !variant.spectrumOption) {
        // S(w) does not depend on it: refused as an option the command does not have.
        const seastate::test::CliResult r = runCli(seastateExecutable(), args);
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find("not expected"), std::string::npos) << r.err;
        return;
    }
    for (const std::string& format : command.formats) {
        expectOutput(args, format);
    }
}

std::vector<Case> allCases() {
    std::vector<Case> cases;
    for (std::size_t c = 0; c < modelCommands().size(); ++c) {
        for (std::size_t v = 0; v < modelVariants().size(); ++v) {
            cases.push_back({c, v});
        }
    }
    return cases;
}

INSTANTIATE_TEST_SUITE_P(Commands, ModelOptionMatrix, testing::ValuesIn(allCases()),
                         [](const testing::TestParamInfo<Case>& param) {
                             return modelCommands()[param.param.command].name + "_" +
                                    modelVariants()[param.param.variant].name;
                         });

/// A folder of the test's own (tests run side by side).
fs::path ownFolder(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("seastate-matrix-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

const std::string kTurningScenario = kData + "/scenarios/wind-turns-90.json";

TEST(CommandMatrix, TransitionInEveryFormatWithUnits) {
    for (const Args& extra : {Args{}, Args{"--totals"}}) {
        Args args{"transition", "--scenario", kTurningScenario, "--duration", "1", "--dt", "0.5"};
        args.insert(args.end(), extra.begin(), extra.end());
        for (const char* format : {"csv", "json"}) {
            expectOutput(args, format);
        }
    }
}

TEST(CommandMatrix, ScenarioCommandsInEveryFormatWithUnits) {
    for (const char* format : {"table", "csv", "json"}) {
        expectOutput({"components", "--scenario", kTurningScenario, "--at", "2"}, format);
    }
    for (const char* format : {"table", "json"}) {
        expectOutput({"summary", "--scenario", kTurningScenario, "--at", "2"}, format);
    }
    for (const char* format : {"csv", "json"}) {
        expectOutput({"probe", "--scenario", kTurningScenario, "--duration", "1"}, format);
    }
}

TEST(CommandMatrix, StatsOfEveryRecordKindInEveryFormatWithUnits) {
    const fs::path dir = ownFolder("stats");
    for (const Args& probe :
         {Args{"probe", "--duration", "300", "--dt", "0.5"},
          Args{"probe", "--gauge", "--at", "3,4", "--duration", "300", "--dt", "0.5"}}) {
        const seastate::test::CliResult record = runCli(seastateExecutable(), probe);
        ASSERT_EQ(record.status, 0) << record.err;
        const fs::path file = dir / "record.csv";
        std::ofstream(file) << record.out;
        for (const char* format : {"table", "csv", "json"}) {
            expectOutput({"stats", file.string()}, format);
        }
    }
    fs::remove_all(dir);
}

TEST(CommandMatrix, RunDryRunSucceedsWithoutAnOutputFolder) {
    const seastate::test::CliResult r =
        runCli(seastateExecutable(), {"run", "--scenario", kTurningScenario, "--dry-run"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("frames: "), std::string::npos) << r.out;
    expectNoInfinity("run --dry-run", r.out);
}

} // namespace
