// `seastate export-inputs` for olaFlow, waves2Foam and WEC-Sim: every file read back with a small
// reader of its own, summed with the tool's own formula and compared with SeaState's linear
// elevation to 1e-6 m; a scenario at a time; the output folder's rules.
#include "ExportInputsHelpers.h"

#include <gtest/gtest.h>

#include <regex>

using namespace seastate;
using namespace seastate::test::inputs;
using test::runCli;
using test::seastateExecutable;
namespace fs = std::filesystem;

TEST(ExportInputs, OlaFlowWaveDictWithOlaFlowsOwnWaveLengths) {
    TempDir dir;
    const double depth = 40.0;
    const test::CliResult r = exportInputs("olaflow", dir / "out", seaArgs(depth, 9.81));
    ASSERT_EQ(r.status, 0) << r.err;
    // The reader: "key N ( v ... );" lists.
    std::map<std::string, std::vector<double>> lists;
    std::istringstream in(readText(dir / "out/waveDict"));
    std::string word;
    std::string key;
    bool inside = false;
    while (in >> word) {
        if (word == "(") {
            inside = true;
        } else if (word == ");") {
            inside = false;
        } else if (inside) {
            lists[key].push_back(std::stod(word));
        } else if (word.rfind("wave", 0) == 0) {
            key = word;
        }
    }
    const auto& periods = lists["wavePeriods"];
    ASSERT_EQ(periods.size(), core::buildComponents(seaParams(depth, 9.81)).components.size());
    ASSERT_EQ(lists["waveHeights"].size(), periods.size());
    ASSERT_EQ(lists["wavePhases"].size(), periods.size());
    ASSERT_EQ(lists["waveDirs"].size(), periods.size());
    EXPECT_NE(readText(dir / "out/waveDict").find("waveType    irregular;"), std::string::npos);
    const core::Kinematics sea = seaKinematics(seaParams(depth, 9.81));
    for (const auto& place : kPlaces) {
        for (const double t : kTimes) {
            double eta = 0.0; // olaFlow: H/2 cos(kx x + ky y - w t + phase)
            for (std::size_t i = 0; i < periods.size(); ++i) {
                const double T = periods[i];
                const double l0 = 9.81 * T * T / (2.0 * kPi);
                double l = l0;
                for (int n = 0; n < 100; ++n) {
                    l = l0 * std::tanh(2.0 * kPi * depth / l); // olaFlow's waveLength
                }
                const double k = 2.0 * kPi / l;
                const double heading = lists["waveDirs"][i] * kPi / 180.0;
                eta +=
                    0.5 * lists["waveHeights"][i] *
                    std::cos(k * std::cos(heading) * place[0] + k * std::sin(heading) * place[1] -
                             2.0 * kPi / T * t + lists["wavePhases"][i]);
            }
            EXPECT_NEAR(eta, seaElevation(sea, place[0], place[1], t), kTolerance)
                << "X " << place[0] << " Y " << place[1] << " t " << t;
        }
    }
    TempDir bad;
    EXPECT_EQ(exportInputs("olaflow", bad / "out", seaArgs()).status, 2); // deep water
    EXPECT_EQ(exportInputs("olaflow", bad / "out", seaArgs(depth, 9.8)).status, 2);
    EXPECT_FALSE(fs::exists(bad / "out"));
}

TEST(ExportInputs, Waves2FoamIrregularInletWithItsPhaseLag) {
    TempDir dir;
    const double depth = 25.0;
    const test::CliResult r = exportInputs("waves2foam", dir / "out", seaArgs(depth));
    ASSERT_EQ(r.status, 0) << r.err;
    std::map<std::string, std::vector<double>> lists;
    std::istringstream in(readText(dir / "out/waveProperties.inletCoeffs"));
    std::string word;
    std::string key;
    int depthParen = 0;
    while (in >> word) {
        if (word == "(") {
            ++depthParen;
            continue;
        }
        if (word == ");") {
            depthParen = 0;
            continue;
        }
        if (depthParen > 0) {
            std::string clean;
            for (const char c : word) {
                if (c != '(' && c != ')') {
                    clean += c;
                }
            }
            lists[key].push_back(std::stod(clean));
        } else if (word == "amplitude" || word == "frequency" || word == "phaselag" ||
                   word == "waveNumber") {
            key = word;
        }
    }
    const std::size_t n = lists["amplitude"].size();
    ASSERT_EQ(n, core::buildComponents(seaParams(depth)).components.size());
    ASSERT_EQ(lists["waveNumber"].size(), 3 * n);
    const core::Kinematics sea = seaKinematics(seaParams(depth));
    for (const auto& place : kPlaces) {
        for (const double t : kTimes) {
            double eta = 0.0; // waves2Foam: amp cos(omega t - (k & x) + phi)
            for (std::size_t i = 0; i < n; ++i) {
                const double kx = lists["waveNumber"][3 * i];
                const double ky = lists["waveNumber"][3 * i + 1];
                eta += lists["amplitude"][i] *
                       std::cos(2.0 * kPi * lists["frequency"][i] * t -
                                (kx * place[0] + ky * place[1]) + lists["phaselag"][i]);
            }
            EXPECT_NEAR(eta, seaElevation(sea, place[0], place[1], t), kTolerance);
        }
    }
}

TEST(ExportInputs, WecSimSpectrumLongCrestedEverywhereDirectionalAtTheOrigin) {
    // Long-crested (one direction, toward +x = heading 0): WEC-Sim's sea is SeaState's everywhere.
    TempDir dir;
    const test::CliResult r =
        exportInputs("wecsim-spectrum", dir / "out",
                     {"--wind", "12", "--directions", "1", "--seed", "5", "--direction", "30"});
    ASSERT_EQ(r.status, 0) << r.err;
    core::SeaParams p;
    p.windSpeed = 12.0;
    p.directions = 1;
    p.seed = 5;
    p.direction = core::degToRad(30.0);
    // WEC-Sim's waves.direction for theta = 30 deg: the heading -30 deg (Y = -z), which the
    // README gives.
    EXPECT_NE(readText(dir / "out/README.txt").find("waves.direction = -30;"), std::string::npos);
    const double heading = -30.0 * kPi / 180.0;
    const auto wecSimEta = [](const std::vector<std::vector<double>>& rows, double x, double t) {
        const std::size_t n = rows.size();
        double eta = 0.0; // WEC-Sim: sqrt(2 S(w) dw) cos(w t - k Xt + phase), S(w) = S_f / 2 pi
        for (std::size_t i = 0; i < n; ++i) {
            const double w = 2.0 * kPi * rows[i][0];
            const double dw = i == 0       ? 2.0 * kPi * (rows[1][0] - rows[0][0])
                              : i + 1 == n ? 2.0 * kPi * (rows[n - 1][0] - rows[n - 2][0])
                                           : kPi * (rows[i + 1][0] - rows[i - 1][0]);
            const double amplitude = std::sqrt(2.0 * rows[i][1] / (2.0 * kPi) * dw);
            eta += amplitude * std::cos(w * t - w * w / 9.8 * x + rows[i][2]);
        }
        return eta;
    };
    const auto rows = numberRows(readText(dir / "out/spectrumImport.txt"));
    const core::Kinematics sea = seaKinematics(p);
    for (const auto& place : kPlaces) {
        for (const double t : kTimes) {
            const double along = place[0] * std::cos(heading) + place[1] * std::sin(heading);
            EXPECT_NEAR(wecSimEta(rows, along, t), seaElevation(sea, place[0], place[1], t),
                        kTolerance);
        }
    }
    // Directional, bin centres: components sharing a frequency are one line; exact at (0, 0).
    TempDir dir2;
    ASSERT_EQ(exportInputs("wecsim-spectrum", dir2 / "out", {"--wind", "12"}).status, 0);
    const auto merged = numberRows(readText(dir2 / "out/spectrumImport.txt"));
    core::SeaParams q;
    q.windSpeed = 12.0;
    EXPECT_EQ(merged.size(), core::buildComponents(q).components.size() / 16);
    const core::Kinematics directional = seaKinematics(q);
    for (const double t : kTimes) {
        EXPECT_NEAR(wecSimEta(merged, 0.0, t), seaElevation(directional, 0.0, 0.0, t), kTolerance);
    }
}

TEST(ExportInputs, WecSimElevationIsTheRecordAtTheOrigin) {
    TempDir dir;
    std::vector<std::string> args = seaArgs();
    args.insert(args.end(), {"--wave-tmax", "60", "--wave-dt", "0.2"});
    ASSERT_EQ(exportInputs("wecsim-elevation", dir / "out", args).status, 0);
    const auto rows = numberRows(readText(dir / "out/elevationImport.txt"));
    ASSERT_EQ(rows.size(), 301U);
    const core::Kinematics sea = seaKinematics(seaParams());
    for (const auto& row : rows) {
        ASSERT_EQ(row.size(), 2U);
        EXPECT_NEAR(row[1], seaElevation(sea, 0.0, 0.0, row[0]), kTolerance);
    }
}

TEST(ExportInputs, ScenarioAtATimeStartsTheToolsClockThere) {
    TempDir dir;
    const std::string scenario = std::string(SEASTATE_DATA_DIR) + "/scenarios/wind-turns-90.json";
    const test::CliResult r =
        exportInputs("wecsim-elevation", dir / "out",
                     {"--scenario", scenario, "--at", "30", "--dt", "0.1", "--wave-tmax", "40"});
    ASSERT_EQ(r.status, 0) << r.err;
    // The written sea at the tools' t equals the live sea at 30 + t: compared through the
    // components `seastate components --scenario` lists (the CLI's own scenario reader).
    const test::CliResult list =
        runCli(seastateExecutable(), {"components", "--scenario", scenario, "--at", "30", "--dt",
                                      "0.1", "--format", "csv", "--precision", "17"});
    ASSERT_EQ(list.status, 0) << list.err;
    std::vector<core::WaveComponent> live;
    const auto rows = lines(list.out);
    for (std::size_t i = 1; i < rows.size(); ++i) {
        if (rows[i].empty()) {
            continue;
        }
        std::vector<double> v;
        std::stringstream line(rows[i][0]);
        std::string cell;
        while (std::getline(line, cell, ',')) {
            v.push_back(std::stod(cell));
        }
        core::WaveComponent c; // id, w, theta_deg, k, amplitude, target, phase, dw, dtheta_deg
        c.w = v[1];
        c.theta = v[2] * kPi / 180.0;
        c.k = v[3];
        c.amplitude = v[4];
        c.phase = v[6];
        live.push_back(c);
    }
    ASSERT_FALSE(live.empty());
    const auto written = numberRows(readText(dir / "out/elevationImport.txt"));
    ASSERT_EQ(written.size(), 161U);
    for (const auto& row : written) {
        double expected = 0.0; // SeaState at the origin at 30 + t
        for (const core::WaveComponent& c : live) {
            expected += c.amplitude * std::cos(-c.w * (30.0 + row[0]) + c.phase);
        }
        EXPECT_NEAR(row[1], expected, kTolerance) << row[0];
    }
}

TEST(ExportInputs, OutputFolderRulesAsRun) {
    TempDir dir;
    fs::create_directories(dir / "busy");
    std::ofstream(dir / "busy/notes.txt") << "keep me\n";
    const test::CliResult busy = exportInputs("wecsim-elevation", dir / "busy", {});
    EXPECT_EQ(busy.status, 2);
    EXPECT_NE(busy.err.find("--force"), std::string::npos) << busy.err;
    EXPECT_FALSE(fs::exists(dir / "busy/elevationImport.txt"));
    const test::CliResult forced =
        exportInputs("wecsim-elevation", dir / "busy", {"--force", "--wave-tmax", "10"});
    EXPECT_EQ(forced.status, 0) << forced.err;
    EXPECT_EQ(readText(dir / "busy/notes.txt"), "keep me\n");
    EXPECT_TRUE(fs::exists(dir / "busy/elevationImport.txt"));
    // A symlink with one of the names is never followed or replaced, even with --force.
    fs::create_directories(dir / "planted");
    std::ofstream(dir / "target.txt") << "not SeaState's\n";
    fs::create_symlink(dir / "target.txt", dir / "planted/README.txt");
    const test::CliResult planted =
        exportInputs("wecsim-elevation", dir / "planted", {"--force", "--wave-tmax", "10"});
    EXPECT_EQ(planted.status, 2) << planted.err;
    EXPECT_EQ(readText(dir / "target.txt"), "not SeaState's\n");
    EXPECT_FALSE(fs::exists(dir / "planted/elevationImport.txt"));
    for (const auto& entry : fs::directory_iterator(dir / "planted")) {
        EXPECT_EQ(entry.path().filename(), "README.txt"); // no temporary left behind
    }
}

TEST(ExportInputs, SummarySaysThePeriodicSampling) {
    const test::CliResult r =
        runCli(seastateExecutable(), {"summary", "--wind", "12", "--frequencies", "periodic",
                                      "--frequency-period", "1800"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("periodic frequencies (multiples of 2 pi / 1800 s)"), std::string::npos)
        << r.out;
}

TEST(ExportInputs, OpenFoamWavePropertiesWithV1912sOwnFormula) {
    TempDir dir;
    const double depth = 30.0;
    const test::CliResult r = exportInputs("openfoam", dir / "out", seaArgs(depth));
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string text = readText(dir / "out/waveProperties");
    EXPECT_NE(text.find("waveModel       irregularMultiDirectional;"), std::string::npos);
    EXPECT_NE(text.find("waterDepthRef   30;"), std::string::npos);
    // The reader: "key N ( (v v ...) (v ...) ... );", a row of values per frequency.
    const auto list = [&text](const std::string& key) {
        const std::size_t from = text.find("    " + key + "\n");
        EXPECT_NE(from, std::string::npos) << key;
        const std::string body = text.substr(from, text.find(';', from) - from);
        std::istringstream head(body.substr(key.size() + 4));
        std::size_t count = 0;
        head >> count;
        std::vector<std::vector<double>> rows;
        const std::regex row(R"(\(([^()]*)\))");
        for (auto m = std::sregex_iterator(body.begin(), body.end(), row);
             m != std::sregex_iterator(); ++m) {
            std::istringstream values((*m)[1].str());
            rows.emplace_back();
            for (double v = 0.0; values >> v;) {
                rows.back().push_back(v);
            }
        }
        EXPECT_EQ(rows.size(), count) << key;
        return rows;
    };
    const auto periods = list("wavePeriods");
    const auto heights = list("waveHeights");
    const auto phases = list("wavePhases");
    const auto dirs = list("waveDirs");
    const core::SeaParams params = seaParams(depth);
    const core::Kinematics sea = seaKinematics(params);
    const std::size_t components = core::buildComponents(params).components.size();
    std::vector<double> T;
    std::vector<double> H;
    std::vector<double> psi;
    std::vector<double> beta;
    for (std::size_t row = 0; row < periods.size(); ++row) {
        ASSERT_EQ(heights.at(row).size(), periods[row].size());
        ASSERT_EQ(phases.at(row).size(), periods[row].size());
        ASSERT_EQ(dirs.at(row).size(), periods[row].size());
        for (std::size_t i = 0; i < periods[row].size(); ++i) {
            T.push_back(periods[row][i]);
            H.push_back(heights[row][i]);
            psi.push_back(phases[row][i]);
            beta.push_back(dirs[row][i]);
        }
    }
    ASSERT_EQ(T.size(), components);
    for (const auto& place : kPlaces) {
        for (const double t : kTimes) {
            double eta = 0.0; // v1912: H/2 cos(K (X cos b + Y sin b) - 2 pi t / T + psi)
            for (std::size_t i = 0; i < T.size(); ++i) {
                const double K = waveNumber(2.0 * kPi / T[i], 9.8, depth);
                const double b = beta[i] * kPi / 180.0;
                eta += 0.5 * H[i] *
                       std::cos(K * (place[0] * std::cos(b) + place[1] * std::sin(b)) -
                                2.0 * kPi / T[i] * t + psi[i]);
            }
            EXPECT_NEAR(eta, seaElevation(sea, place[0], place[1], t), kTolerance)
                << "X " << place[0] << " Y " << place[1] << " t " << t;
        }
    }
    EXPECT_NE(readText(dir / "out/README.txt").find("irregularMultiDirectional"),
              std::string::npos);
    TempDir bad;
    EXPECT_EQ(exportInputs("openfoam", bad / "out", seaArgs()).status, 2); // deep water
    EXPECT_FALSE(fs::exists(bad / "out"));
}
