// Scenario files naming a measured spectrum: the file is read relative to the scenario, each
// wind point's record is loaded once, and bad files and records are errors naming the key.
#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/measured/MeasuredSpectrum.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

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

TEST(MeasuredScenario, EstimatorAndBinEdgesAreKeysOfTheSpectrum) {
    const std::string spectrum =
        R"({"spectrum": {"model": "measured", "file": "../ndbc/41010.data_spec", )";
    const std::string wind = R"(}, "wind": [{"time": 0, "record": "2020-06-08 03:50"}]})";
    const core::Scenario plain = app::parseScenarioText(
        spectrum.substr(0, spectrum.size() - 2) + wind, kDir + "/plain.json");
    EXPECT_EQ(plain.sea.directionEstimator, core::DirectionEstimator::MaximumEntropy);
    EXPECT_EQ(plain.measured.edges, core::BinEdges::Midpoint);
    const core::Scenario chosen = app::parseScenarioText(
        spectrum + R"("estimator": "fourier", "edges": "ndbc")" + wind, kDir + "/chosen.json");
    EXPECT_EQ(chosen.sea.directionEstimator, core::DirectionEstimator::Fourier);
    EXPECT_EQ(chosen.measured.edges, core::BinEdges::Ndbc);
    // NDBC's bandwidths: the 0.1 Hz bin is 0.01 Hz wide (midpoints: 0.00875 Hz).
    const core::MeasuredSpectrum& record = *chosen.seaParams(10.0, 0.0).measured;
    for (const core::MeasuredBin& b : record.bins) {
        if (std::abs(b.w / core::kTwoPi - 0.1) < 1e-9) {
            EXPECT_NEAR(b.dw() / core::kTwoPi, 0.01, 1e-12);
        }
    }
    const core::Scenario back =
        app::parseScenarioText(app::scenarioToJson(chosen), kDir + "/back.json");
    EXPECT_EQ(back.sea.directionEstimator, core::DirectionEstimator::Fourier);
    EXPECT_EQ(back.measured.edges, core::BinEdges::Ndbc);
    EXPECT_NE(errorOf(spectrum + R"("estimator": "clipped")" + wind).find("spectrum.estimator"),
              std::string::npos);
}
