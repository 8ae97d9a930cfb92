// `seastate transition` and `seastate components --scenario` run as a process: their output
// agrees with the library, and bad scenarios exit with status 2, a message and nothing on stdout.
#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Compass.h>
#include <seastate/core/session/SeaSession.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

using namespace seastate;

namespace {

core::SessionParams stepOf(double maxStep) {
    core::SessionParams params;
    params.maxStep = maxStep;
    return params;
}

struct RunResult {
    int status = -1;
    std::string out;
    std::string err;
};

/// Runs seastate with the arguments (already shell-quoted), capturing stdout and stderr.
RunResult runSeastate(const std::string& arguments) {
    // One file per process: ctest runs these tests in parallel, each in its own process.
    const std::string errPath =
        testing::TempDir() + "seastate_stderr_" + std::to_string(::getpid()) + ".txt";
    const std::string command =
        std::string("'") + SEASTATE_EXECUTABLE + "' " + arguments + " 2>'" + errPath + "'";
    RunResult result;
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) {
        return result;
    }
    char buffer[65536];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) {
        result.out.append(buffer, n);
    }
    const int status = pclose(pipe);
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream err(errPath);
    std::ostringstream text;
    text << err.rdbuf();
    result.err = text.str();
    return result;
}

std::vector<std::vector<double>> parseCsv(const std::string& text, std::string& header) {
    std::istringstream in(text);
    std::getline(in, header);
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(in, line);) {
        std::vector<double> row;
        std::istringstream cells(line);
        for (std::string cell; std::getline(cells, cell, ',');) {
            row.push_back(std::stod(cell));
        }
        rows.push_back(row);
    }
    return rows;
}

const std::string kScenario = std::string(SEASTATE_SCENARIO_DIR) + "/wind-turns-90.json";

// Printed with --precision 12: values agree to 1e-11 relative (plus 1e-14 absolute for
// amplitudes that are 0 or rounding-small).
void expectPrinted(double printed, double exact) {
    EXPECT_NEAR(printed, exact, 1e-11 * std::abs(exact) + 1e-14);
}

} // namespace

TEST(TransitionCli, TotalsAgreeWithTheLibrary) {
    const RunResult r = runSeastate("transition --scenario '" + kScenario +
                                    "' --dt 0.1 --duration 60 --every 50 --totals --precision 12");
    ASSERT_EQ(r.status, 0) << r.err;
    std::string header;
    const auto rows = parseCsv(r.out, header);
    EXPECT_EQ(header, "t (s),wind_speed (m/s),direction_deg (deg),hs (m),hs_target (m),"
                      "energy (J/m^2),components");
    ASSERT_EQ(rows.size(), 13U); // t = 0, 5, ..., 60
    core::SeaSession sim(app::loadScenarioFile(kScenario), stepOf(0.1));
    for (std::size_t i = 0; i < rows.size(); ++i) {
        sim.advanceTo(5.0 * static_cast<double>(i));
        const core::WindModelDiagnostics d = sim.model().diagnostics();
        expectPrinted(rows[i][0], sim.time());
        expectPrinted(rows[i][1], d.windSpeed);
        expectPrinted(rows[i][2], core::radToDeg(d.direction));
        expectPrinted(rows[i][3], d.hs);
        expectPrinted(rows[i][4], d.hsTarget);
        expectPrinted(rows[i][5], d.energy);
        EXPECT_EQ(rows[i][6], d.componentCount);
    }
}

TEST(TransitionCli, ComponentRowsAndJsonAgreeWithTheLibrary) {
    const RunResult csv = runSeastate("transition --scenario '" + kScenario +
                                      "' --dt 0.5 --duration 30 --every 30 --precision 12");
    const RunResult json = runSeastate("transition --scenario '" + kScenario +
                                       "' --dt 0.5 --duration 30 --every 30 --format json");
    ASSERT_EQ(csv.status, 0) << csv.err;
    ASSERT_EQ(json.status, 0) << json.err;
    std::string header;
    const auto rows = parseCsv(csv.out, header);
    EXPECT_EQ(header, "t (s),id,w (rad/s),theta_deg (deg),amplitude (m),target (m)");
    const nlohmann::json doc = nlohmann::json::parse(json.out);
    ASSERT_EQ(doc["steps"].size(), 3U); // t = 0, 15, 30

    core::SeaSession sim(app::loadScenarioFile(kScenario), stepOf(0.5));
    std::size_t row = 0;
    for (int step = 0; step < 3; ++step) {
        sim.advanceTo(15.0 * step);
        const nlohmann::json& s = doc["steps"][step];
        EXPECT_EQ(s["t"].get<double>(), sim.time());
        EXPECT_EQ(s["hs"].get<double>(), sim.model().diagnostics().hs); // JSON round-trips
        ASSERT_EQ(s["amplitudes"].size(), sim.model().components().size());
        for (std::size_t n = 0; n < sim.model().components().size(); ++n, ++row) {
            const core::LiveComponent& c = sim.model().components()[n];
            ASSERT_LT(row, rows.size());
            expectPrinted(rows[row][0], sim.time());
            EXPECT_EQ(rows[row][1], static_cast<double>(c.id));
            expectPrinted(rows[row][2], c.wave.w);
            expectPrinted(rows[row][3], core::wrapDegrees(core::radToDeg(c.wave.theta)));
            expectPrinted(rows[row][4], c.wave.amplitude);
            expectPrinted(rows[row][5], c.target);
            EXPECT_EQ(s["amplitudes"][n]["id"].get<std::uint64_t>(), c.id);
            EXPECT_EQ(s["amplitudes"][n]["amplitude"].get<double>(), c.wave.amplitude);
            EXPECT_EQ(s["amplitudes"][n]["target"].get<double>(), c.target);
        }
    }
    EXPECT_EQ(row, rows.size());
}

TEST(TransitionCli, ComponentsAtATimeAreTheLiveSet) {
    const RunResult r =
        runSeastate("components --scenario '" + kScenario + "' --at 25 --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json doc = nlohmann::json::parse(r.out);
    core::SeaSession sim(app::loadScenarioFile(kScenario), stepOf(0.1));
    sim.advanceTo(25.0);
    EXPECT_EQ(doc["time"].get<double>(), 25.0);
    EXPECT_EQ(doc["direction_deg"].get<double>(), 90.0);
    ASSERT_EQ(doc["components"].size(), sim.model().components().size());
    for (std::size_t n = 0; n < sim.model().components().size(); ++n) {
        const core::LiveComponent& c = sim.model().components()[n];
        EXPECT_EQ(doc["components"][n]["id"].get<std::uint64_t>(), c.id);
        EXPECT_EQ(doc["components"][n]["amplitude"].get<double>(), c.wave.amplitude);
        EXPECT_EQ(doc["components"][n]["target"].get<double>(), c.target);
        EXPECT_EQ(doc["components"][n]["phase"].get<double>(), c.wave.phase);
    }
    const RunResult mixed = runSeastate("components --scenario '" + kScenario + "' --wind 5");
    EXPECT_EQ(mixed.status, 2);
    EXPECT_TRUE(mixed.out.empty());
}

TEST(TransitionCli, BadScenariosExitTwoWithTheMessageAndNoOutput) {
    const std::string bad = testing::TempDir() + "bad-speed.json";
    std::ofstream(bad) << R"({"wind": [{"time": 0, "speed": 8}, {"time": 3, "speed": -3}]})";
    const std::vector<std::pair<std::string, std::string>> cases{
        {"transition --scenario '" + bad + "'",
         bad + ": wind[1].speed: expected a wind speed in [0, 100] m/s, found -3"},
        {"transition --scenario '" + bad + "' --totals --format json", bad + ": wind[1].speed"},
        {"components --scenario '" + bad + "' --at 1", bad + ": wind[1].speed"},
        {"transition --scenario /nonexistent/s.json",
         "/nonexistent/s.json: expected a scenario file"},
        {"transition --scenario '" + testing::TempDir() + "'", "found a directory"},
        {"transition --scenario '" + kScenario + "' --dt 0", "--dt must be"},
    };
    for (const auto& [arguments, message] : cases) {
        const RunResult r = runSeastate(arguments);
        EXPECT_EQ(r.status, 2) << arguments;
        EXPECT_TRUE(r.out.empty()) << arguments << " wrote: " << r.out.substr(0, 200);
        EXPECT_NE(r.err.find(message), std::string::npos) << arguments << "\n stderr: " << r.err;
    }
}
