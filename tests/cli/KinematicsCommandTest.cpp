// `seastate kinematics`: its columns, its numbers against core::Kinematics (Eulerian with Wheeler
// stretching and dry points, Lagrangian), the surface particle's velocity against the rate of
// `seastate probe`'s displacement, and bad input (exit 2, one line, nothing on stdout).
#include "CliRunner.h"

#include <seastate/core/evaluation/Kinematics.h>
#include <seastate/core/spectra/ComponentSet.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace seastate;
using test::runCli;
using test::seastateExecutable;

namespace {

test::CliResult kinematics(const std::vector<std::string>& args) {
    std::vector<std::string> all{"kinematics"};
    all.insert(all.end(), args.begin(), args.end());
    return runCli(seastateExecutable(), all);
}

nlohmann::json kinematicsJson(std::vector<std::string> args) {
    args.insert(args.end(), {"--format", "json"});
    const test::CliResult r = kinematics(args);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    return nlohmann::json::parse(r.out);
}

core::Kinematics coreKinematics(double depth, double density, bool wheeler) {
    core::SeaParams sea;
    sea.depth = depth;
    core::KinematicsParams params;
    params.gravity = sea.gravity;
    params.depth = depth;
    params.density = density;
    params.wheeler = wheeler;
    return core::Kinematics(core::buildComponents(sea).components, params);
}

const std::vector<std::string> kQuantities{"u", "v", "w", "ax", "ay", "az", "p_dyn"};

std::vector<double> values(const core::KinematicsSample& s) {
    return {s.velocity[0],     s.velocity[1],     s.velocity[2],    s.acceleration[0],
            s.acceleration[1], s.acceleration[2], s.dynamicPressure};
}

} // namespace

TEST(KinematicsCommand, CsvColumnsPerPoint) {
    const test::CliResult e = kinematics({"--at", "0,-5,0", "--at", "3,0.2,4", "--duration", "1"});
    ASSERT_EQ(e.status, 0) << e.err;
    EXPECT_EQ(
        e.out.substr(0, e.out.find('\n')),
        "t (s),u_1 (m/s),v_1 (m/s),w_1 (m/s),ax_1 (m/s^2),ay_1 (m/s^2),az_1 (m/s^2),p_dyn_1 (Pa),"
        "dry_1,u_2 (m/s),v_2 (m/s),w_2 (m/s),ax_2 (m/s^2),ay_2 (m/s^2),az_2 (m/s^2),p_dyn_2 (Pa),"
        "dry_2");
    EXPECT_EQ(std::count(e.out.begin(), e.out.end(), '\n'), 12); // header and t = 0, 0.1, ... 1
    const test::CliResult l = kinematics({"--at", "0,-5,0", "--lagrangian", "--duration", "0"});
    ASSERT_EQ(l.status, 0) << l.err;
    EXPECT_EQ(l.out.substr(0, l.out.find('\n')),
              "t (s),u_1 (m/s),v_1 (m/s),w_1 (m/s),ax_1 (m/s^2),ay_1 (m/s^2),az_1 (m/s^2),"
              "p_dyn_1 (Pa)");
}

TEST(KinematicsCommand, EulerianMatchesCoreWithWheelerAndDryPoints) {
    // JSON numbers carry 17 digits: the CLI's values are core's to rounding. The second point is
    // 0.4 m above the mean level, in and out of the water (Hs 2.1 m).
    const nlohmann::json j =
        kinematicsJson({"--depth", "20", "--density", "1000", "--wheeler", "--at", "5,-3,-7",
                        "--at", "-2,0.4,1", "--t0", "100", "--duration", "30", "--dt", "0.5"});
    EXPECT_EQ(j["description"], "eulerian");
    EXPECT_EQ(j["stretching"], "wheeler");
    const core::Kinematics kin = coreKinematics(20.0, 1000.0, true);
    const double at[2][3] = {{5, -3, -7}, {-2, 0.4, 1}};
    int dry = 0;
    ASSERT_EQ(j["t"].size(), 61U);
    for (std::size_t i = 0; i < j["t"].size(); ++i) {
        const double t = j["t"][i].get<double>();
        EXPECT_DOUBLE_EQ(t, 100.0 + 0.5 * static_cast<double>(i));
        for (int p = 0; p < 2; ++p) {
            const core::KinematicsSample s = kin.atPoint(at[p][0], at[p][1], at[p][2], t);
            const std::string n = "_" + std::to_string(p + 1);
            EXPECT_EQ(j["dry" + n][i].get<double>(), s.wet ? 0.0 : 1.0);
            dry += s.wet ? 0 : 1;
            const std::vector<double> expected = values(s);
            for (std::size_t q = 0; q < kQuantities.size(); ++q) {
                EXPECT_NEAR(j[kQuantities[q] + n][i].get<double>(), expected[q],
                            1e-12 * (1.0 + std::abs(expected[q])))
                    << kQuantities[q] << n << " at t = " << t;
            }
        }
    }
    EXPECT_GT(dry, 5);  // the upper point is out of the water part of the time ...
    EXPECT_LT(dry, 55); // ... and in it the rest
}

TEST(KinematicsCommand, LagrangianMatchesCoreAndTheProbesRate) {
    const nlohmann::json j = kinematicsJson(
        {"--lagrangian", "--at", "12,0,-30", "--at", "12,-6,-30", "--t0", "40", "--duration", "2"});
    EXPECT_EQ(j["description"], "lagrangian");
    EXPECT_EQ(j["points"][1]["y0"], -6.0);
    const core::Kinematics kin = coreKinematics(core::kDeepWater, core::kSeaWaterDensity, false);
    for (std::size_t i = 0; i < j["t"].size(); ++i) {
        const double t = j["t"][i].get<double>();
        for (int p = 0; p < 2; ++p) {
            const std::vector<double> expected =
                values(kin.ofParticle(12.0, p == 0 ? 0.0 : -6.0, -30.0, t));
            for (std::size_t q = 0; q < kQuantities.size(); ++q) {
                EXPECT_NEAR(j[kQuantities[q] + "_" + std::to_string(p + 1)][i].get<double>(),
                            expected[q], 1e-12 * (1.0 + std::abs(expected[q])));
            }
        }
    }
    // The surface particle's velocity is the rate of the probe's displacement: central
    // differences over dt = 1e-3 s of `probe --reference` (12 significant digits: 1e-12 m of
    // 0.5 m, 1e-9 m/s after dividing by 2 dt) carry dt^2 / 6 sum a w^3 = 5e-7 m/s of
    // truncation for this sea (tests/core/KinematicsTest.cpp measures the bound): 2e-6 m/s.
    const test::CliResult probe =
        runCli(seastateExecutable(),
               {"probe", "--reference", "--x0", "12", "--z0", "-30", "--t0", "40.999", "--duration",
                "0.002", "--dt", "0.001", "--precision", "12"});
    ASSERT_EQ(probe.status, 0) << probe.err;
    std::istringstream lines(probe.out);
    std::string line;
    std::getline(lines, line);
    ASSERT_EQ(line, "t (s),dx (m),dy (m),dz (m)");
    std::vector<std::vector<double>> rows;
    while (std::getline(lines, line)) {
        std::vector<double> row;
        std::istringstream fields(line);
        std::string field;
        while (std::getline(fields, field, ',')) {
            row.push_back(std::stod(field));
        }
        rows.push_back(row);
    }
    ASSERT_EQ(rows.size(), 3U);
    const nlohmann::json at41 =
        kinematicsJson({"--lagrangian", "--at", "12,0,-30", "--t0", "41", "--duration", "0"});
    double worst = 0.0;
    for (std::size_t c = 0; c < 3; ++c) {
        const double rate = (rows[2][1 + c] - rows[0][1 + c]) / 0.002;
        EXPECT_NEAR(at41[kQuantities[c] + "_1"][0].get<double>(), rate, 2e-6) << kQuantities[c];
        worst = std::max(worst, std::abs(at41[kQuantities[c] + "_1"][0].get<double>() - rate));
    }
    std::cout << "[ measured ] surface particle velocity vs the rate of probe --reference " << worst
              << " m/s (tolerance 2e-6)\n";
}

TEST(KinematicsCommand, ColumnIsAVerticalLineOfPoints) {
    // --column 4,-2,12,4 is the points y = 0, -4, -8, -12 under (4, -2), after the --at points.
    const nlohmann::json line = kinematicsJson(
        {"--depth", "12", "--at", "1,-1,1", "--column", "4,-2,12,4", "--duration", "3"});
    const nlohmann::json apart =
        kinematicsJson({"--depth", "12", "--at", "1,-1,1", "--at", "4,0,-2", "--at", "4,-4,-2",
                        "--at", "4,-8,-2", "--at", "4,-12,-2", "--duration", "3"});
    ASSERT_EQ(line["points"].size(), 5U);
    EXPECT_EQ(line["points"][4]["y"], -12.0);
    EXPECT_EQ(line, apart);
    const test::CliResult csv = kinematics({"--column", "0,0,5,2", "--lagrangian", "--dt", "1"});
    ASSERT_EQ(csv.status, 0) << csv.err;
    EXPECT_EQ(csv.out.substr(0, csv.out.find('\n')),
              "t (s),u_1 (m/s),v_1 (m/s),w_1 (m/s),ax_1 (m/s^2),ay_1 (m/s^2),az_1 (m/s^2),"
              "p_dyn_1 (Pa),u_2 (m/s),v_2 (m/s),w_2 (m/s),ax_2 (m/s^2),ay_2 (m/s^2),"
              "az_2 (m/s^2),p_dyn_2 (Pa)");
}

TEST(KinematicsCommand, BadInputIsOneLineAndNoOutput) {
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"--duration", "1"}, "kinematics needs the points"},
        {{"--column", "0,0,10"}, "--column expects X,Z,DEPTH,N"},
        {{"--column", "0,0,-10,5"}, "DEPTH a finite number > 0"},
        {{"--column", "0,0,10,1"}, "N a whole number in [2, 1000]"},
        {{"--column", "0,0,10,2.5"}, "N a whole number"},
        {{"--column", "0,0,10,1001"}, "N a whole number"},
        {{"--column", "nan,0,10,3"}, "--column expects X,Z,DEPTH,N"},
        {{"--column", "2e9,0,10,3"}, "X and Z finite"},
        {{"--depth", "20", "--column", "0,0,20.5,3"}, "below the bed"},
        {{"--column", "0,0,10,600", "--column", "0,0,10,401"}, "more than 1000 points"},
        {{"--at", "1,2"}, "--at expects X,Y,Z"},
        {{"--at", "1,2,3,4"}, "--at expects X,Y,Z"},
        {{"--at", "1,x,3"}, "--at expects X,Y,Z"},
        {{"--at", "nan,-1,0"}, "finite number"},
        {{"--at", "0,-1,inf"}, "finite number"},
        {{"--at", "0,-1,0x10"}, "--at expects X,Y,Z"},
        {{"--depth", "20", "--at", "0,-20.5,0"}, "below the bed"},
        {{"--lagrangian", "--at", "0,0.5,0"}, "above the mean level"},
        {{"--at", "0,-1,0", "--density", "0"}, "--density must be in"},
        {{"--at", "0,-1,0", "--density", "-1025"}, "--density must be in"},
        {{"--at", "0,-1,0", "--dt", "0"}, "--dt"},
        {{"--at", "0,-1,0", "--duration", "-1"}, "--duration"},
        {{"--at", "0,-1,0", "--duration", "1e9", "--dt", "1e-3"}, "at most 1e7 values"},
        {{"--at", "0,-1,0", "--wheeler", "--lagrangian"}, "excludes"},
        {{"--at", "0,-1,0", "--format", "table"}, "format"},
        {{"--at", "0,-1,0", "--depth", "0"}, "--depth"},
    };
    for (const auto& [args, expected] : cases) {
        const test::CliResult r = kinematics(args);
        std::string shown;
        for (const std::string& a : args) {
            shown += a + " ";
        }
        EXPECT_EQ(r.status, 2) << shown << r.err;
        EXPECT_EQ(r.out, "") << shown;
        EXPECT_NE(r.err.find(expected), std::string::npos) << shown << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << shown << ": " << r.err;
    }
}
