// `seastate export-inputs` for OpenFAST: every file read back with a small reader of its own (not
// the writer's code), summed with OpenFAST's own formula or read as its grid, and compared with
// SeaState's linear elevation (WaveMod 6: velocity, acceleration, pressure) at several places and
// times to 1e-6; OpenFAST's constraints (multiples of 2 pi / WaveTMax, each once, step counts,
// header and line layout) checked on the written files; bad input.
#include "ExportInputsHelpers.h"

#include <gtest/gtest.h>

using namespace seastate;
using namespace seastate::test::inputs;
using test::runCli;
using test::seastateExecutable;
namespace fs = std::filesystem;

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
