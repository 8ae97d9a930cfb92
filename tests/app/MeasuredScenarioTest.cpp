// Scenario files naming a measured spectrum: the file is read relative to the scenario, each
// wind point's record is loaded once, and bad files and records are errors naming the key.
#include <seastate/core/MeasuredSpectrum.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <scenario/ScenarioJson.h>

using namespace seastate;
namespace fs = std::filesystem;

namespace {

const std::string kDir = SEASTATE_SCENARIO_DIR;

std::string errorOf(const std::string& text) {
    try {
        app::parseScenarioText(text, kDir + "/bad.json");
    } catch (const app::ScenarioError& error) {
        return error.what();
    }
    return "";
}

} // namespace

TEST(MeasuredScenario, ShippedScenarioLoadsItsRecords) {
    const core::Scenario s = app::loadScenarioFile(kDir + "/measured-41010.json");
    EXPECT_EQ(s.sea.spectrum, core::SpectrumModel::Measured);
    ASSERT_EQ(s.wind.size(), 3U);
    ASSERT_EQ(s.measured.records.size(), 3U);
    EXPECT_EQ(s.wind[1].record, "2020-06-01 02:50");
    EXPECT_EQ(s.measured.find("2020-06-01 02:50")->time, "2020-06-01 02:50");
    EXPECT_EQ(s.seaParams(10.0, 0.0).measured->time, "2020-06-01 00:50");
}

TEST(MeasuredScenario, WritesWhatItReads) {
    const core::Scenario s = app::loadScenarioFile(kDir + "/measured-41010.json");
    const std::string text = app::scenarioToJson(s);
    const core::Scenario back = app::parseScenarioText(text, kDir + "/roundtrip.json");
    EXPECT_EQ(app::scenarioToJson(back), text);
    EXPECT_EQ(back.measured.records.size(), 3U);
}

TEST(MeasuredScenario, ErrorsNameTheKey) {
    const std::string file =
        R"("spectrum": {"model": "measured", "file": "../ndbc/41010.data_spec"})";
    EXPECT_EQ(errorOf(R"({"spectrum": {"model": "measured"}, "wind": [{"time": 0}]})"),
              kDir + "/bad.json: spectrum.file: missing (expected the measured spectrum's file)");
    EXPECT_EQ(errorOf("{" + file + R"(, "wind": [{"time": 0, "record": "2020-07-01 00:00"}]})"),
              kDir + "/bad.json: wind[0].record: " + kDir +
                  "/../ndbc/41010.data_spec: no record at 2020-07-01 00:00 (the file has 149 "
                  "records, from 2020-06-08 03:50 to 2020-06-01 00:50)");
    EXPECT_EQ(errorOf("{" + file + R"(, "wind": [{"time": 0, "record": "soon"}]})"),
              kDir + "/bad.json: wind[0].record: record time must look like \"YYYY-MM-DD "
                     "hh:mm\" (got \"soon\")");
    EXPECT_EQ(
        errorOf(
            R"({"spectrum": {"model": "measured", "file": "nothing.txt"}, "wind": [{"time": 0}]})"),
        kDir + "/bad.json: spectrum.file: " + kDir +
            "/nothing.txt: expected a spectrum file, found no such file");
    EXPECT_EQ(errorOf(R"({"wind": [{"time": 0, "speed": 5, "record": "2020-06-01 00:50"}]})"),
              kDir + "/bad.json: wind[0].record: expected no record (the spectrum is not "
                     "measured)");
    // Without a measured spectrum the speed stays required.
    EXPECT_EQ(errorOf(R"({"wind": [{"time": 0}]})"),
              kDir + "/bad.json: wind[0].speed: missing (expected a number)");
}
