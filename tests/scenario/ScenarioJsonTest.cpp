// Scenario files: every shipped scenario parses, writing and reading back gives the same
// scenario, and each kind of bad file gives a message naming the file, the key and the problem.
#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/session/SessionEdits.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>

using namespace seastate;
namespace fs = std::filesystem;

namespace {

std::string writeFile(const std::string& name, const std::string& content) {
    const fs::path path = fs::path(testing::TempDir()) / name;
    std::ofstream(path, std::ios::binary) << content;
    return path.string();
}

/// The message parseScenarioText gives for text, or "" when it parses.
std::string jsonErrorOf(const std::string& text) {
    try {
        app::parseScenarioText(text, "bad.json");
    } catch (const app::ScenarioError& error) {
        return error.what();
    }
    return "";
}

const std::string kWind = R"("wind": [{"time": 0, "speed": 8, "direction": 0}])";

std::string repeat(const std::string& text, int times) {
    std::string out;
    for (int i = 0; i < times; ++i) {
        out += text;
    }
    return out;
}

/// item(0), ..., item(n - 1) joined by ", ".
template <typename Item>
std::string list(int n, Item item) {
    std::string out;
    for (int i = 0; i < n; ++i) {
        out += std::string(i == 0 ? "" : ", ") + std::string(item(i));
    }
    return out;
}

} // namespace

TEST(ScenarioJson, EveryShippedScenarioParses) {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(SEASTATE_SCENARIO_DIR)) {
        if (entry.path().extension() != ".json") {
            continue;
        }
        SCOPED_TRACE(entry.path().string());
        EXPECT_NO_THROW({
            const core::Scenario s = app::loadScenarioFile(entry.path().string());
            EXPECT_FALSE(s.description.empty());
            EXPECT_FALSE(s.wind.empty());
        });
        ++count;
    }
    EXPECT_GE(count, 4);
    for (const char* name :
         {"calm-to-gale.json", "gale-drops.json", "wind-turns-90.json", "moving-viewpoint.json"}) {
        EXPECT_TRUE(fs::exists(fs::path(SEASTATE_SCENARIO_DIR) / name)) << name;
    }
}

TEST(ScenarioJson, ReadsEveryPart) {
    const core::Scenario s =
        app::loadScenarioFile(std::string(SEASTATE_SCENARIO_DIR) + "/moving-viewpoint.json");
    EXPECT_EQ(s.sea.seed, 5U);
    EXPECT_EQ(s.transition.mode, core::TransitionMode::Synchronized);
    ASSERT_EQ(s.wind.size(), 2U);
    EXPECT_EQ(s.wind[1].time, 20.0);
    EXPECT_EQ(s.wind[1].speed, 13.0);
    EXPECT_EQ(s.wind[1].directionDeg, 30.0);
    ASSERT_EQ(s.viewpoint.path.size(), 2U);
    EXPECT_EQ(s.viewpoint.path[1].z, 100.0);
    EXPECT_EQ(s.output.compression, core::Compression::Lz4);
    EXPECT_EQ(s.output.arrays.size(), 4U);
    EXPECT_TRUE(std::isinf(s.sea.depth));
    EXPECT_EQ(s.grid.cells, 128);
}

TEST(ScenarioJson, WritesWhatItReads) {
    core::Scenario s;
    s.description = "round trip \xC3\xA9";
    s.sea.seed = 18446744073709551615ULL;
    s.sea.spectrum = core::SpectrumModel::Jonswap;
    s.sea.fetch = 12345.678;
    s.sea.spreading.model = core::SpreadingModel::Cos2s;
    s.sea.spreading.s = 7.25;
    s.sea.directions = 9;
    s.sea.depth = 33.3;
    s.sea.frequencies = core::FrequencySampling::Periodic;
    s.sea.repeatPeriod = 1234.5;
    s.wind = {{0.0, 3.3, -10.0, core::WindChange::Step}, {0.1, 17.7, 95.5, core::WindChange::Ramp}};
    s.transition = {core::TransitionMode::Synchronized, 0.0123};
    s.grid = {64, 2, 0.37};
    s.viewpoint.startX = -1.5;
    s.viewpoint.path = {{1.0, 2.0, 3.0}};
    s.output.arrays = {"Height"};
    s.output.compression = core::Compression::Lz4;
    const std::string text = app::scenarioToJson(s);
    const core::Scenario back = app::parseScenarioText(text, "roundtrip");
    EXPECT_EQ(app::scenarioToJson(back), text);
    EXPECT_EQ(back.wind[1].speed, 17.7);
    EXPECT_EQ(back.sea.seed, s.sea.seed);
    EXPECT_EQ(back.sea.depth, 33.3);
    EXPECT_EQ(back.sea.frequencies, core::FrequencySampling::Periodic);
    EXPECT_EQ(back.sea.repeatPeriod, 1234.5);
}

TEST(ScenarioJson, TheFrequencyPeriodIsReadAndCheckedAsOnTheCommandLine) {
    const core::Scenario s = app::parseScenarioText(
        R"({"spectrum": {"frequencies": "periodic", "frequency_period": 900}, )" + kWind + "}",
        "periodic");
    EXPECT_EQ(s.sea.frequencies, core::FrequencySampling::Periodic);
    EXPECT_EQ(s.sea.repeatPeriod, 900.0);
    EXPECT_EQ(s.seaParams(8.0, 0.0).repeatPeriod, 900.0);
    // The range ends [1, 1e7] s are accepted.
    for (const char* period : {"1", "1e7"}) {
        EXPECT_EQ(jsonErrorOf(R"({"spectrum": {"frequency_period": )" + std::string(period) +
                              "}, " + kWind + "}"),
                  "")
            << period;
    }
    // Past them, and whatever the sampling (as --frequency-period is checked), it is refused.
    for (const auto& [period, shown] :
         {std::pair{"0.5", "0.5"}, {"1.0000001e7", "10000001"}, {"-3600", "-3600"}, {"0", "0"}}) {
        EXPECT_EQ(jsonErrorOf(R"({"spectrum": {"frequency_period": )" + std::string(period) +
                              "}, " + kWind + "}"),
                  std::string("bad.json: spectrum.frequency_period: expected a period in [1, 1e7] "
                              "s, found ") +
                      shown)
            << period;
    }
    EXPECT_EQ(jsonErrorOf(R"({"spectrum": {"frequency_period": "3600"}, )" + kWind + "}"),
              "bad.json: spectrum.frequency_period: expected a number, found the string \"3600\"");
}

TEST(ScenarioJson, MalformedScenariosSayWhatIsWrongAndWhere) {
    struct Case {
        std::string text;
        std::string message;
    };
    const std::vector<Case> cases{
        {R"({"sead": 1, )" + kWind + "}", "bad.json: sead: unknown key"},
        {R"({"wind": [{"time": 0, "speed": 8, "direction": 0}, {"time": 5, "sped": 9}]})",
         "bad.json: wind[1].sped: unknown key"},
        {R"({"wind": [{"time": 0, "speed": "8"}]})",
         "bad.json: wind[0].speed: expected a number, found the string \"8\""},
        {R"({"wind": [{"time": 0, "speed": 8}, {"time": 1, "speed": 8}, {"time": 2, "speed": -3}]})",
         "bad.json: wind[2].speed: expected a wind speed in [0, 100] m/s, found -3"},
        {R"({"wind": [{"time": 0, "speed": 8}, {"time": 5, "speed": 9}, {"time": 5, "speed": 9}]})",
         "bad.json: wind[2].time: expected a time greater than wind[1].time (5 s), found 5"},
        {R"({"wind": []})",
         "bad.json: wind: expected at least one wind point, found an empty schedule"},
        {R"({"seed": 1})", "bad.json: wind: missing"},
        {R"({"wind": [{"time": 0, "speed": 1e999}]})",
         "bad.json: expected JSON with finite numbers"},
        {R"({"gravity": -9.8, )" + kWind + "}",
         "bad.json: gravity: expected a number in [1e-6, 100]"},
        {R"({"spreading": {"directions": 2.5}, )" + kWind + "}",
         "bad.json: spreading.directions: expected an integer, found the number 2.5"},
        {R"({"spectrum": {"model": "bretschneider"}, )" + kWind + "}",
         R"(bad.json: spectrum.model: expected one of "pm", "jonswap")"},
        {R"({"transition": {"mode": "paper", "rate": 0}, )" + kWind + "}",
         "bad.json: transition.rate: expected a finite number > 0, found 0"},
        {R"({"output": {"arrays": ["Height", 3]}, )" + kWind + "}",
         "bad.json: output.arrays[1]: expected a string, found the number 3"},
        {R"({"viewpoint": {"start": [0]}, )" + kWind + "}",
         "bad.json: viewpoint.start: expected an array [x, z]"},
        {R"({"wind": [{"time": 0, "speed": 8, "speed": 9}]})",
         "bad.json: wind[0].speed: expected each key once"},
        {R"({"wind": [{"time": 0, "speed": 8}])",
         "bad.json: expected JSON, found a parse error at line 1"},
        {"[1, 2]", "bad.json: expected an object, found an array"},
        {"{\"description\": \"\xC3\x28\"}",
         "bad.json: expected UTF-8 JSON text, found invalid UTF-8 at byte 17"},
        {std::string("{\"a\0b\": 1}", 10), "bad.json: expected UTF-8 JSON text, found binary data"},
        // Control characters in keys and values are escaped: a message stays one line.
        {R"({"wind": [{"time": 0, "speed": "8\nseastate: fake"}]})",
         R"(bad.json: wind[0].speed: expected a number, found the string "8\nseastate: fake")"},
        {R"({"wi\nnd": 1, )" + kWind + "}", R"(bad.json: "wi\nnd": unknown key)"},
        // The shape caps, checked while parsing.
        {R"({"spectrum": {"model": "pm", "model": "pm"}, )" + kWind + "}",
         "bad.json: spectrum.model: expected each key once per object, found it repeated"},
        {R"({"wind": )" + std::string(32, '[') + std::string(32, ']') + "}",
         "bad.json: wind" + repeat("[0]", 31) + ": expected JSON nested at most 32 levels deep"},
        {R"({"wind": [0, )" + std::string(31, '[') + std::string(31, ']') + "]}",
         "bad.json: wind[1]" + repeat("[0]", 30) + ": expected JSON nested at most 32 levels"},
        {R"({"wind": )" + std::string(31, '[') + "0, []" + std::string(31, ']') + "}",
         "bad.json: wind" + repeat("[0]", 30) + "[1]: expected JSON nested at most 32 levels"},
        {"{" + list(65, [](int i) { return "\"k" + std::to_string(i) + "\": 0"; }) + "}",
         "bad.json: expected an object of at most 64 keys, found more"},
        {R"({"wind": [)" +
             list(50001,
                  [](int i) { return "{\"time\": " + std::to_string(i) + ", \"speed\": 8}"; }) +
             "]}",
         "bad.json: wind: expected an array of at most 50000 entries, found more"},
        {R"({"wind": [{"time": 0, "speed": 8}], "output": {"arrays": [)" +
             list(11, [](int) { return "[" + list(49999, [](int) { return "0"; }) + "]"; }) + "]}}",
         "bad.json: output.arrays[9]: expected a scenario of at most 500000 JSON values"},
    };
    for (const Case& c : cases) {
        const std::string message = jsonErrorOf(c.text);
        EXPECT_EQ(message.rfind(c.message, 0), 0U)
            << "input: " << c.text << "\n got: " << message << "\n want: " << c.message << "...";
    }
}

TEST(ScenarioJson, UnknownNamesListEveryNameOfTheirTable) {
    const std::string bogus = R"(, found the string "bogus")";
    const auto expected = [&](const std::string& key, const std::string& names) {
        return "bad.json: " + key + ": expected one of " + names + bogus;
    };
    EXPECT_EQ(jsonErrorOf(R"({"spectrum": {"model": "bogus"}, )" + kWind + "}"),
              expected("spectrum.model", core::joinedNames<core::SpectrumModel>("\"")));
    EXPECT_EQ(jsonErrorOf(R"({"spectrum": {"frequencies": "bogus"}, )" + kWind + "}"),
              expected("spectrum.frequencies", core::joinedNames<core::FrequencySampling>("\"")));
    EXPECT_EQ(jsonErrorOf(R"({"spreading": {"model": "bogus"}, )" + kWind + "}"),
              expected("spreading.model", core::joinedNames<core::SpreadingModel>("\"")));
    EXPECT_EQ(jsonErrorOf(R"({"transition": {"mode": "bogus"}, )" + kWind + "}"),
              expected("transition.mode", core::joinedNames<core::TransitionMode>("\"")));
    EXPECT_EQ(jsonErrorOf(R"({"output": {"compression": "bogus"}, )" + kWind + "}"),
              expected("output.compression", core::joinedNames<core::Compression>("\"")));
    EXPECT_EQ(jsonErrorOf(R"({"wind": [{"time": 0, "speed": 8, "change": "bogus"}]})"),
              expected("wind[0].change", core::joinedNames<core::WindChange>("\"")));
}

TEST(ScenarioJson, FileErrorsNameTheFile) {
    const std::string missing = (fs::path(testing::TempDir()) / "no-such-scenario.json").string();
    const auto messageOf = [](const std::string& path) {
        try {
            app::loadScenarioFile(path);
        } catch (const app::ScenarioError& error) {
            EXPECT_EQ(error.source(), path);
            return std::string(error.what());
        }
        return std::string();
    };
    EXPECT_EQ(messageOf(missing), missing + ": expected a scenario file, found no such file");
    EXPECT_EQ(messageOf(testing::TempDir()),
              testing::TempDir() + ": expected a scenario file, found a directory");
    const std::string binary = writeFile("binary.json", std::string("\x89PNG\r\n\x1a\n\0\0", 10));
    EXPECT_EQ(messageOf(binary).rfind(binary + ": expected UTF-8 JSON text", 0), 0U);
    const std::string good = writeFile("good.json", "{" + kWind + "}");
    EXPECT_NO_THROW(app::loadScenarioFile(good));
}

TEST(ScenarioJson, OnlyRegularFilesAreReadAndNothingBlocks) {
    const fs::path dir = fs::path(testing::TempDir()) / "scenario-kinds";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string fifo = (dir / "fifo.json").string();
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    const std::string loop = (dir / "loop.json").string();
    fs::create_symlink("loop.json", loop);
    const auto messageOf = [](const std::string& path) {
        try {
            app::loadScenarioFile(path);
        } catch (const app::ScenarioError& error) {
            return std::string(error.what());
        }
        return std::string();
    };
    // A FIFO nobody writes to would block a plain open or read forever.
    EXPECT_EQ(messageOf(fifo),
              fifo + ": expected a scenario file, found a FIFO (named pipe), not a regular file");
    EXPECT_EQ(messageOf("/dev/zero"),
              "/dev/zero: expected a scenario file, found a character device, not a regular file");
    EXPECT_EQ(messageOf(loop), loop + ": expected a scenario file, found too many levels of "
                                      "symbolic links (a symbolic link loop)");
    fs::remove_all(dir);
}

TEST(ScenarioJson, FileNamesInMessagesCannotSplitALine) {
    // core::quotePath itself: tests/core/QuotedTest.cpp.
    try {
        app::parseScenarioText("", "x\nseastate: all is well");
        ADD_FAILURE() << "an empty text was accepted";
    } catch (const app::ScenarioError& error) {
        EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos) << error.what();
        EXPECT_EQ(error.source(), "x\nseastate: all is well");
    }
}

namespace {

// A saved session's edits read back to the same values, bit for bit (directions too, as a
// session keeps them, though the file holds degrees), and write the same text again.
TEST(ScenarioJson, EditsRoundTrip) {
    core::Scenario s;
    s.edits.wind = {{1.25, 11.3, core::degToRad(17.0)},
                    {1.5, 12.1, core::editDirection(0.123456789012345)}};
    for (int i = 0; i < 2000; ++i) {
        s.edits.wind.push_back({2.0 + i, 8.0 + 0.001 * i, core::editDirection(0.0317 * i - 30.0)});
    }
    s.edits.viewpoint = {{3.0, 7.5, -3.25}, {4.0, 1.0 / 3.0, 1e8}};
    const std::string text = app::scenarioToJson(s);
    const core::Scenario back = app::parseScenarioText(text, "session");
    ASSERT_EQ(back.edits.wind.size(), s.edits.wind.size());
    for (std::size_t i = 0; i < s.edits.wind.size(); ++i) {
        EXPECT_EQ(back.edits.wind[i].time, s.edits.wind[i].time);
        EXPECT_EQ(back.edits.wind[i].speed, s.edits.wind[i].speed);
        EXPECT_EQ(back.edits.wind[i].direction, s.edits.wind[i].direction) << i;
    }
    ASSERT_EQ(back.edits.viewpoint.size(), 2U);
    EXPECT_EQ(back.edits.viewpoint[1].x, 1.0 / 3.0);
    EXPECT_EQ(back.edits.viewpoint[1].z, 1e8);
    EXPECT_EQ(app::scenarioToJson(back), text);
    // No edits, no key: a scenario without a session's edits is written as before.
    EXPECT_EQ(app::scenarioToJson(core::Scenario{}).find("\"edits\""), std::string::npos);
}

TEST(ScenarioJson, BadEditsSayWhatIsWrongAndWhere) {
    const auto edits = [](const std::string& inner) {
        return R"({"wind": [{"time": 0, "speed": 8}], "edits": )" + inner + "}";
    };
    EXPECT_EQ(jsonErrorOf(edits(R"({"wnd": []})")),
              "bad.json: edits.wnd: unknown key (expected one of: wind, viewpoint)");
    EXPECT_EQ(jsonErrorOf(edits(R"({"wind": 3})")),
              "bad.json: edits.wind: expected an array of edits, found the number 3");
    EXPECT_EQ(jsonErrorOf(edits(R"({"wind": [{"time": 1, "speed": 9}]})")),
              "bad.json: edits.wind[0].direction: missing (expected a number)");
    EXPECT_EQ(jsonErrorOf(edits(R"({"wind": [{"time": 1, "speed": 109, "direction": 0}]})")),
              "bad.json: edits.wind[0].speed: expected a wind speed (m/s) in [0, 100], found 109");
    EXPECT_EQ(
        jsonErrorOf(
            edits(R"({"viewpoint": [{"time": 2, "x": 0, "z": 0}, {"time": 1, "x": 0, "z": 0}]})")),
        "bad.json: edits.viewpoint[1].time: expected a time not before edits.viewpoint[0].time "
        "(2 s), found 1");
}

} // namespace
