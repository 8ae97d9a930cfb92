// `seastate export-inputs`: every tool's file read back with a small reader of its own (not the
// writer's code), summed with that tool's own formula, and compared with SeaState's linear
// elevation (and, for OpenFAST's WaveMod 6, velocity) at several places and times to 1e-6 m;
// OpenFAST's constraints checked on the written files; the output folder's rules; bad input.
#include "CliRunner.h"

#include <seastate/core/Angles.h>
#include <seastate/core/ComponentSet.h>
#include <seastate/core/Kinematics.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace seastate;
using test::runCli;
using test::seastateExecutable;

namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;
constexpr double kTolerance = 1e-6; // m (and m/s)

/// A fresh folder of its own, removed at the end.
struct TempDir {
    TempDir() {
        std::string pattern = (fs::temp_directory_path() / "seastate-inputs-XXXXXX").string();
        path = ::mkdtemp(pattern.data());
    }
    ~TempDir() {
        std::error_code error;
        fs::remove_all(path, error);
    }
    std::string operator/(const std::string& name) const { return path + "/" + name; }
    std::string path;
};

std::string readText(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The whitespace-separated words of each line.
std::vector<std::vector<std::string>> lines(const std::string& text) {
    std::vector<std::vector<std::string>> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::vector<std::string> row;
        std::string word;
        while (words >> word) {
            row.push_back(word);
        }
        out.push_back(row);
    }
    return out;
}

/// Rows of numbers, skipping lines that start with '!' and the first `header` lines.
std::vector<std::vector<double>> numberRows(const std::string& text, std::size_t header = 0) {
    std::vector<std::vector<double>> rows;
    const auto all = lines(text);
    for (std::size_t i = header; i < all.size(); ++i) {
        if (all[i].empty() || all[i][0][0] == '!' || std::isalpha(all[i][0][0]) != 0) {
            continue;
        }
        std::vector<double> row;
        for (const std::string& w : all[i]) {
            row.push_back(std::stod(w));
        }
        rows.push_back(row);
    }
    return rows;
}

/// Deep or finite-depth wave number by Newton on w^2 = g k tanh(k h), the test's own.
double waveNumber(double w, double g, double depth) {
    double k = w * w / g;
    if (!std::isfinite(depth)) {
        return k;
    }
    for (int i = 0; i < 100; ++i) {
        const double f = g * k * std::tanh(k * depth) - w * w;
        const double df =
            g * std::tanh(k * depth) + g * k * depth / std::pow(std::cosh(k * depth), 2);
        k -= f / df;
    }
    return k;
}

/// The sea the CLI arguments below describe, as core builds it.
core::SeaParams seaParams(double depth = core::kDeepWater, double gravity = 9.8) {
    core::SeaParams p;
    p.windSpeed = 12.0;
    p.direction = core::degToRad(30.0);
    p.directions = 8;
    p.seed = 3;
    p.frequencies = core::FrequencySampling::Periodic;
    p.repeatPeriod = 3600.0;
    p.depth = depth;
    p.gravity = gravity;
    return p;
}

std::vector<std::string> seaArgs(double depth = core::kDeepWater, double gravity = 9.8) {
    std::vector<std::string> a{"--wind",
                               "12",
                               "--direction",
                               "30",
                               "--directions",
                               "8",
                               "--seed",
                               "3",
                               "--frequencies",
                               "periodic",
                               "--frequency-period",
                               "3600",
                               "--gravity",
                               std::to_string(gravity)};
    if (std::isfinite(depth)) {
        a.insert(a.end(), {"--depth", std::to_string(depth)});
    }
    return a;
}

core::Kinematics seaKinematics(const core::SeaParams& p) {
    core::KinematicsParams k;
    k.gravity = p.gravity;
    k.depth = p.depth;
    return {core::buildComponents(p).components, k};
}

/// SeaState's linear elevation at the tools' (X, Y): x = X, z = -Y.
double seaElevation(const core::Kinematics& sea, double x, double y, double t) {
    return sea.atPoint(x, 0.0, -y, t).elevation; // eta is given wet or dry
}

test::CliResult exportInputs(const std::string& tool, const std::string& out,
                             std::vector<std::string> args) {
    std::vector<std::string> all{"export-inputs", "--tool", tool, "--out", out};
    all.insert(all.end(), args.begin(), args.end());
    return runCli(seastateExecutable(), all);
}

const std::vector<std::array<double, 2>> kPlaces{{0.0, 0.0}, {13.5, -7.25}, {-40.0, 25.0}};
const std::vector<double> kTimes{0.0, 7.3, 123.4, 1000.0};

} // namespace

TEST(ExportInputs, OpenFastComponentsAreOpenFastsOwnSea) {
    TempDir dir;
    const test::CliResult r = exportInputs("openfast-components", dir / "out", seaArgs());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = numberRows(readText(dir / "out/seastate.Comp"));
    const double step = 2.0 * kPi / 3600.0;
    std::set<long long> multiples;
    for (const auto& row : rows) {
        ASSERT_EQ(row.size(), 4U); // OpenFAST reads exactly four columns
        const double n = row[0] / step;
        EXPECT_NEAR(n, std::round(n), 1e-6) << "w = " << row[0];
        EXPECT_GE(std::round(n), 1.0);
        EXPECT_TRUE(multiples.insert(std::llround(n)).second) << "w = " << row[0] << " twice";
        EXPECT_GT(row[1], 0.0);
        EXPECT_GT(row[2], -180.0);
        EXPECT_LE(row[2], 180.0);
        EXPECT_GE(row[3], 0.0);
        EXPECT_LT(row[3], 360.0);
    }
    const core::SeaParams p = seaParams();
    EXPECT_EQ(rows.size(), core::buildComponents(p).components.size());
    const core::Kinematics sea = seaKinematics(p);
    for (const auto& place : kPlaces) {
        for (const double t : kTimes) {
            double eta = 0.0; // OpenFAST: sum H/2 cos(w t - k (X cos b + Y sin b) + psi)
            for (const auto& row : rows) {
                const double w = std::round(row[0] / step) * step; // OpenFAST snaps to J dw
                const double k = waveNumber(w, 9.8, core::kDeepWater);
                const double b = row[2] * kPi / 180.0;
                eta += 0.5 * row[1] *
                       std::cos(w * t - k * (place[0] * std::cos(b) + place[1] * std::sin(b)) +
                                row[3] * kPi / 180.0);
            }
            EXPECT_NEAR(eta, seaElevation(sea, place[0], place[1], t), kTolerance)
                << "X " << place[0] << " Y " << place[1] << " t " << t;
        }
    }
}

TEST(ExportInputs, OpenFastComponentsRefuseFrequenciesOpenFastCannotTake) {
    TempDir dir;
    const test::CliResult centre =
        exportInputs("openfast-components", dir / "out", {"--wind", "12"});
    EXPECT_EQ(centre.status, 2);
    EXPECT_NE(centre.err.find("--frequencies periodic"), std::string::npos) << centre.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
    // Periodic with another period than WaveTMax: not multiples of OpenFAST's step.
    std::vector<std::string> args = seaArgs();
    args.insert(args.end(), {"--wave-tmax", "3000"});
    const test::CliResult other = exportInputs("openfast-components", dir / "out", args);
    EXPECT_EQ(other.status, 2) << other.err;
    // A period too short for the bins: each needs 8 distinct multiples.
    const test::CliResult tooShort = exportInputs(
        "openfast-components", dir / "out",
        {"--frequencies", "periodic", "--frequency-period", "100", "--wave-tmax", "100"});
    EXPECT_EQ(tooShort.status, 2);
    EXPECT_NE(tooShort.err.find("frequency period must be at least"), std::string::npos)
        << tooShort.err;
}

TEST(ExportInputs, OpenFastElevationIsTheRecordAtTheOrigin) {
    TempDir dir;
    std::vector<std::string> args = seaArgs();
    args.insert(args.end(), {"--wave-tmax", "100", "--wave-dt", "0.5"});
    const test::CliResult r = exportInputs("openfast-elevation", dir / "out", args);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = numberRows(readText(dir / "out/seastate.Elev"));
    ASSERT_EQ(rows.size(), 201U); // 0 .. WaveTMax at WaveDT: N + 1 lines
    // OpenFAST keeps the record only if N is even with N / 2 a product of primes <= 23.
    long long half = static_cast<long long>(rows.size() - 1) / 2;
    EXPECT_EQ((rows.size() - 1) % 2, 0U);
    for (const long long prime : {2, 3, 5, 7, 11, 13, 17, 19, 23}) {
        while (half % prime == 0) {
            half /= prime;
        }
    }
    EXPECT_EQ(half, 1);
    EXPECT_NEAR(rows.back()[0], 100.0, 1e-12); // the last line is WaveTMax
    const core::Kinematics sea = seaKinematics(seaParams());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        ASSERT_EQ(rows[i].size(), 2U);
        EXPECT_NEAR(rows[i][0], 0.5 * static_cast<double>(i), 1e-12);
        EXPECT_NEAR(rows[i][1], seaElevation(sea, 0.0, 0.0, rows[i][0]), kTolerance);
    }
    // 100 / 0.3 is not whole; 2 x 29 has a prime above 23.
    for (const auto& timing :
         std::vector<std::vector<std::string>>{{"--wave-tmax", "100", "--wave-dt", "0.3"},
                                               {"--wave-tmax", "29", "--wave-dt", "0.5"}}) {
        TempDir bad;
        std::vector<std::string> a = seaArgs();
        a.insert(a.end(), timing.begin(), timing.end());
        const test::CliResult b = exportInputs("openfast-elevation", bad / "out", a);
        EXPECT_EQ(b.status, 2) << b.err;
        EXPECT_NE(b.err.find("WaveTMax"), std::string::npos) << b.err;
        EXPECT_FALSE(fs::exists(bad / "out"));
    }
}

TEST(ExportInputs, OpenFastKinematicsOnOpenFastsGridInItsOrder) {
    TempDir dir;
    const double depth = 30.0;
    std::vector<std::string> args = seaArgs(depth);
    args.insert(args.end(),
                {"--wave-tmax", "4", "--wave-dt", "0.5", "--nx", "2", "--ny", "3", "--nz", "4",
                 "--x-half-width", "10", "--y-half-width", "8", "--z-depth", "20"});
    const test::CliResult r = exportInputs("openfast-kinematics", dir / "out", args);
    ASSERT_EQ(r.status, 0) << r.err;
    const int nx = 3; // 2 NX - 1
    const int ny = 5;
    const int nz = 4;
    const int steps = 8;
    const core::Kinematics sea = seaKinematics(seaParams(depth));
    const std::vector<std::string> names{"Vxi", "Vyi", "Vzi", "Axi", "Ayi", "Azi", "DynP"};
    std::map<std::string, std::vector<std::vector<std::string>>> files;
    for (const std::string& name : names) {
        auto all = lines(readText(dir / ("out/seastate." + name)));
        ASSERT_EQ(all.size(), 13U + static_cast<std::size_t>((steps + 1) * ny * nz)) << name;
        files[name].assign(all.begin() + 13, all.end());
    }
    const auto elev = lines(readText(dir / "out/seastate.Elev"));
    ASSERT_EQ(elev.size(), 13U + static_cast<std::size_t>((steps + 1) * ny));
    int dry = 0;
    for (int m = 0; m <= steps; ++m) {
        const double t = 0.5 * m;
        for (int k = 0; k < nz; ++k) {
            // OpenFAST's nodes: Z_Depth (cos(n dtheta) - 1), n = NZ - 1 - k: the deepest first.
            const double zNode = 20.0 * (std::cos((nz - 1 - k) * kPi / (2.0 * (nz - 1))) - 1.0);
            for (int j = 0; j < ny; ++j) {
                const double yNode = -8.0 + 4.0 * j;
                const std::size_t line = static_cast<std::size_t>((m * nz + k) * ny + j);
                for (int i = 0; i < nx; ++i) {
                    const double xNode = -10.0 + 10.0 * i;
                    const core::KinematicsSample s = sea.atPoint(xNode, zNode, -yNode, t);
                    const double expected[7] = {
                        s.velocity[0],      -s.velocity[2],    s.velocity[1],    s.acceleration[0],
                        -s.acceleration[2], s.acceleration[1], s.dynamicPressure};
                    for (std::size_t f = 0; f < names.size(); ++f) {
                        const auto& row = files[names[f]][line];
                        ASSERT_EQ(row.size(), static_cast<std::size_t>(nx)) << names[f];
                        if (!s.wet) {
                            EXPECT_EQ(row[i], "dry");
                            continue;
                        }
                        const double tolerance = f == 6 ? 1e-6 * 1025.0 * 9.8 : kTolerance;
                        EXPECT_NEAR(std::stod(row[i]), expected[f], tolerance)
                            << names[f] << " m " << m << " node " << i << j << k;
                    }
                    dry += s.wet ? 0 : 1;
                    if (k == nz - 1) {
                        const auto& row = elev[13 + static_cast<std::size_t>(m * ny + j)];
                        ASSERT_EQ(row.size(), static_cast<std::size_t>(nx));
                        EXPECT_NEAR(std::stod(row[i]), seaElevation(sea, xNode, yNode, t),
                                    kTolerance);
                    }
                }
            }
        }
    }
    EXPECT_GT(dry, 0); // some surface nodes sit above a trough: the "dry" path is exercised
    // Below the bed: refused.
    TempDir bad;
    std::vector<std::string> deep = seaArgs(depth);
    deep.insert(deep.end(), {"--wave-tmax", "4", "--wave-dt", "0.5", "--z-depth", "40"});
    const test::CliResult b = exportInputs("openfast-kinematics", bad / "out", deep);
    EXPECT_EQ(b.status, 2) << b.err;
}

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
                                      "0.1", "--format", "csv"});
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
