// OpenFOAM v1912 itself (Debian's openfoam) runs SeaState's waveProperties: a tank of 3120 cells
// (blockMesh, setFields) whose inlet takes irregularMultiDirectional's alpha.water and U, five
// steps of interFoam, and the inlet's face values compared with SeaState's linear elevation and
// velocity (core Kinematics) at the faces' centres and the written times. A file with a phase or a
// direction converted wrongly must fail the same comparison.
#include <seastate/core/common/Angles.h>
#include <seastate/core/evaluation/Kinematics.h>
#include <seastate/core/interop/OpenFoamWaves.h>
#include <seastate/core/spectra/ComponentSet.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace seastate::core;
namespace fs = std::filesystem;

namespace {

// The tank: X in [0, kLength], Y in [-kWidth/2, kWidth/2], Z in [0, kHeight], the inlet at X = 0
// (inward normal +X, so v1912's patch frame is the global one), still water kDepth deep.
constexpr double kLength = 4.8;
constexpr double kWidth = 4.0;
constexpr double kHeight = 2.6;
constexpr double kDepth = 2.0;
constexpr int kCellsX = 12;
constexpr int kCellsY = 10; // one paddle per column of inlet faces
constexpr int kCellsZ = 26; // faces of kHeight / kCellsZ = 0.1 m
constexpr double kFaceHeight = kHeight / kCellsZ;
const std::array<const char*, 5> kTimes{"0.01", "0.02", "0.03", "0.04", "0.05"};

// The comparison's tolerances. v1912 evaluates its sum at the paddle centres (here the centres of
// the columns of faces) and the face centres, and a face's alpha is its wet fraction
// (h + eta - zMin) / dz: a column's water height sum(alpha dz) is h + eta exactly, up to the
// printed digits. Fields and mesh carry 12 significant digits (controlDict), the waveProperties
// 17: a fraction is exact to 5e-13, so a column of kCellsZ faces gives eta to kCellsZ dz 5e-13;
// the tolerance allows 200 times that. Velocities (|U| < 1 m/s here) are printed to 5e-13 m/s.
constexpr double kEtaTolerance = 200.0 * kCellsZ * kFaceHeight * 5e-13; // (m)
constexpr double kVelocityTolerance = 1e-10;                            // (m/s)

std::string readText(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The end of an application's log: where OpenFOAM says why it stopped.
std::string logTail(const fs::path& path) {
    const std::string text = readText(path);
    return text.size() > 1200 ? text.substr(text.size() - 1200) : text;
}

void writeText(const fs::path& path, const std::string& text) {
    std::ofstream out(path);
    out << text;
    ASSERT_TRUE(out.good()) << path;
}

/// The inlet patch's values in a written field: `value uniform X;` or
/// `value nonuniform List<T> N ( ... );`, each value a number or a vector "(a b c)".
std::vector<std::array<double, 3>> inletValues(const fs::path& field, std::size_t faces) {
    const std::string text = readText(field);
    std::size_t i = text.find("\n    inlet\n");
    EXPECT_NE(i, std::string::npos) << field;
    i = text.find("value", i);
    std::istringstream in(text.substr(i + 5));
    std::string kind;
    in >> kind;
    std::vector<std::array<double, 3>> out;
    const auto readOne = [&in]() {
        std::array<double, 3> v{};
        char c = 0;
        in >> std::ws;
        if (in.peek() == '(') {
            in >> c >> v[0] >> v[1] >> v[2] >> c;
        } else {
            in >> v[0];
        }
        return v;
    };
    if (kind == "uniform") {
        out.assign(faces, readOne());
    } else {
        std::string type;
        std::size_t n = 0;
        char open = 0;
        in >> type >> n >> open;
        for (std::size_t f = 0; f < n; ++f) {
            out.push_back(readOne());
        }
    }
    EXPECT_EQ(out.size(), faces) << field;
    return out;
}

/// The sea of the check: 3 m/s toward 20 deg (class 1, 384 components, Hs 0.19 m) on 2 m water.
ComponentSet theSea() {
    SeaParams p;
    p.windSpeed = 3.0;
    p.direction = degToRad(20.0);
    p.depth = kDepth;
    return buildComponents(p);
}

OpenFoamWaveOptions caseOptions() {
    OpenFoamWaveOptions o;
    o.waterDepth = kDepth;
    o.paddles = kCellsY;
    o.rampTime = 1e-6; // the full sea from the first step
    o.originX = 0.0;
    o.originY = 0.0;
    o.startTime = 12.5;
    return o;
}

std::string blockMeshDict() {
    std::ostringstream s;
    const double y0 = -0.5 * kWidth;
    const double y1 = 0.5 * kWidth;
    s << "FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }\n"
      << "scale 1;\nvertices (\n"
      << "(0 " << y0 << " 0) (" << kLength << " " << y0 << " 0) (" << kLength << " " << y1
      << " 0) (0 " << y1 << " 0)\n"
      << "(0 " << y0 << " " << kHeight << ") (" << kLength << " " << y0 << " " << kHeight << ") ("
      << kLength << " " << y1 << " " << kHeight << ") (0 " << y1 << " " << kHeight << ")\n);\n"
      << "blocks ( hex (0 1 2 3 4 5 6 7) (" << kCellsX << " " << kCellsY << " " << kCellsZ
      << ") simpleGrading (1 1 1) );\nedges ();\nboundary (\n"
      << "inlet { type patch; faces ((0 4 7 3)); }\n"
      << "outlet { type wall; faces ((1 5 6 2)); }\n"
      << "ground { type wall; faces ((0 1 2 3)); }\n"
      << "top { type patch; faces ((4 5 6 7)); }\n"
      << "sides1 { type wall; faces ((0 1 5 4)); }\n"
      << "sides2 { type wall; faces ((3 2 6 7)); }\n);\nmergePatchPairs ();\n";
    return s.str();
}

std::string setFieldsDict() {
    std::ostringstream s;
    s << "FoamFile { version 2.0; format ascii; class dictionary; object setFieldsDict; }\n"
      << "defaultFieldValues ( volScalarFieldValue alpha.water 0 );\n"
      << "regions ( boxToCell { box (-1 -10 -1) (10 10 " << kDepth
      << "); fieldValues ( volScalarFieldValue alpha.water 1 ); } );\n";
    return s.str();
}

/// Runs one OpenFOAM application on the case; its log is kept in the case folder.
int runFoam(const fs::path& dir, const std::string& application, const std::string& arguments) {
    // Debian's applications find their etc/ files through WM_PROJECT_DIR.
    const std::string command = "WM_PROJECT_DIR=\"${WM_PROJECT_DIR:-" SEASTATE_OPENFOAM_DIR "}\" " +
                                std::string(SEASTATE_OPENFOAM_BIN) + "/" + application +
                                " -case '" + dir.string() + "' " + arguments + " > '" +
                                (dir / ("log." + application)).string() + "' 2>&1";
    return std::system(command.c_str());
}

/// A case in its own temporary folder, removed afterwards unless the test failed.
class TankCase {
public:
    explicit TankCase(const std::string& name) {
        std::string pattern = (fs::temp_directory_path() / ("seastate-foam-" + name + "-XXXXXX"));
        m_dir = mkdtemp(pattern.data());
        fs::copy(SEASTATE_INTEROP_CASE, m_dir, fs::copy_options::recursive);
    }
    ~TankCase() {
        if (!::testing::Test::HasFailure()) {
            std::error_code ignored;
            fs::remove_all(m_dir, ignored);
        }
    }
    TankCase(const TankCase&) = delete;
    TankCase& operator=(const TankCase&) = delete;
    const fs::path& dir() const { return m_dir; }

    /// Writes the waveProperties and runs blockMesh, setFields, the cell centres and interFoam.
    /// Returns an empty string on success, else what failed.
    std::string run(const std::string& waveProperties) const {
        writeText(m_dir / "system/blockMeshDict", blockMeshDict());
        writeText(m_dir / "system/setFieldsDict", setFieldsDict());
        writeText(m_dir / "constant/waveProperties", waveProperties);
        if (runFoam(m_dir, "blockMesh", "") != 0) {
            return "blockMesh failed: " + logTail(m_dir / "log.blockMesh");
        }
        if (runFoam(m_dir, "postProcess", "-func writeCellCentres -time 0") != 0) {
            return "postProcess failed: " + logTail(m_dir / "log.postProcess");
        }
        if (runFoam(m_dir, "setFields", "") != 0) {
            return "setFields failed: " + logTail(m_dir / "log.setFields");
        }
        if (runFoam(m_dir, "interFoam", "") != 0) {
            return "interFoam failed: " + logTail(m_dir / "log.interFoam");
        }
        return {};
    }

private:
    fs::path m_dir;
};

/// The largest differences between OpenFOAM's inlet and SeaState's sea over the written times:
/// [0] a column's eta = sum(alpha dz) - h against SeaState's eta at the column's centre (m);
/// [1] a face's alpha against its wet fraction (h + eta - zMin) / dz;
/// [2] U on the faces wholly below min(h + eta, h) against SeaState's velocity at the face centre
///     (m/s); v1912 holds the velocity of faces above the mean level at its value there;
/// [3] |U| on dry faces (m/s), which must be 0;
/// [4] U on wet faces above the mean level against the wet fraction times SeaState's velocity at
///     the mean level (m/s).
std::array<double, 5> inletDifference(const fs::path& dir, const ComponentSet& sea,
                                      const OpenFoamWaveOptions& o) {
    const std::size_t faces = static_cast<std::size_t>(kCellsY) * kCellsZ;
    const auto centres = inletValues(dir / "0/C", faces);
    KinematicsParams kp;
    kp.gravity = o.gravity;
    kp.depth = o.waterDepth;
    const Kinematics kinematics(sea.components, kp);
    std::array<double, 5> worst{};
    for (const char* time : kTimes) {
        const double t = std::stod(time);
        const auto alpha = inletValues(dir / time / "alpha.water", faces);
        const auto velocity = inletValues(dir / time / "U", faces);
        std::vector<double> columnWater(kCellsY, 0.0);
        std::vector<double> columnY(kCellsY, 0.0);
        for (std::size_t f = 0; f < faces; ++f) {
            const auto& c = centres[f];
            const int column =
                static_cast<int>(std::floor((c[1] + 0.5 * kWidth) / kWidth * kCellsY));
            columnWater.at(column) += alpha[f][0] * kFaceHeight;
            columnY.at(column) = c[1];
            // SeaState's frame: x = X - X0, z = Y0 - Y, y = Z - h, t = t_of + t0.
            const double x = c[0] - o.originX;
            const double z = o.originY - c[1];
            const double ts = t + o.startTime;
            const double eta = kinematics.atPoint(x, -o.waterDepth, z, ts).elevation;
            const double level = o.waterDepth + eta;
            const double zMin = c[2] - 0.5 * kFaceHeight;
            const double zMax = c[2] + 0.5 * kFaceHeight;
            const double fraction = std::clamp((level - zMin) / kFaceHeight, 0.0, 1.0);
            worst[1] = std::max(worst[1], std::abs(alpha[f][0] - fraction));
            const auto& u = velocity[f];
            if (zMax < std::min(level, o.waterDepth)) {
                const KinematicsSample s = kinematics.atPoint(x, c[2] - o.waterDepth, z, ts);
                const std::array<double, 3> expected{s.velocity[0], -s.velocity[2], s.velocity[1]};
                for (int i = 0; i < 3; ++i) {
                    worst[2] = std::max(worst[2], std::abs(u[i] - expected[i]));
                }
            } else if (zMin > level) {
                worst[3] = std::max(worst[3], std::hypot(u[0], u[1], u[2]));
            } else if (level >= o.waterDepth && zMax >= o.waterDepth) {
                // v1912 gives a wet face above the mean level the velocity there, times its wet
                // fraction.
                const KinematicsSample s = kinematics.atPoint(x, 0.0, z, ts);
                const std::array<double, 3> expected{s.velocity[0], -s.velocity[2], s.velocity[1]};
                for (int i = 0; i < 3; ++i) {
                    worst[4] = std::max(worst[4], std::abs(u[i] - fraction * expected[i]));
                }
            }
        }
        for (int column = 0; column < kCellsY; ++column) {
            const double eta = kinematics
                                   .atPoint(-o.originX, -o.waterDepth, o.originY - columnY[column],
                                            t + o.startTime)
                                   .elevation;
            worst[0] = std::max(worst[0], std::abs(columnWater[column] - o.waterDepth - eta));
        }
    }
    return worst;
}

bool openFoamInstalled() {
    return fs::exists(fs::path(SEASTATE_OPENFOAM_BIN) / "interFoam");
}

} // namespace

// SeaState's waveProperties at the inlet: OpenFOAM's own wave model gives SeaState's elevation and
// velocity at every inlet face and written time.
TEST(OpenFoamInlet, InterFoamInletIsSeaStatesSea) {
    ASSERT_TRUE(openFoamInstalled())
        << "OpenFOAM v1912 is not installed (scripts/install-deps.sh installs Debian's openfoam)";
    const ComponentSet sea = theSea();
    const OpenFoamWaveOptions o = caseOptions();
    const TankCase tank("right");
    const std::string failure = tank.run(openFoamWaveProperties(sea.components, o));
    ASSERT_EQ(failure, "");
    const auto worst = inletDifference(tank.dir(), sea, o);
    std::cout << "inlet vs SeaState: eta " << worst[0] << " m, alpha " << worst[1] << ", U "
              << worst[2] << " m/s, dry U " << worst[3] << " m/s, U above the mean level "
              << worst[4] << " m/s\n";
    EXPECT_LT(worst[0], kEtaTolerance);
    EXPECT_LT(worst[1], kEtaTolerance / kFaceHeight);
    EXPECT_LT(worst[2], kVelocityTolerance);
    EXPECT_EQ(worst[3], 0.0);
    EXPECT_LT(worst[4], kVelocityTolerance);
}

// The same check fails for a file whose phases follow the opposite convention (w t - k x + phi:
// psi = -phi) or whose directions keep SeaState's angle (beta = theta, the handedness forgotten).
TEST(OpenFoamInlet, WrongConversionsFailTheCheck) {
    ASSERT_TRUE(openFoamInstalled())
        << "OpenFOAM v1912 is not installed (scripts/install-deps.sh installs Debian's openfoam)";
    const ComponentSet sea = theSea();
    const OpenFoamWaveOptions o = caseOptions();
    const auto withWrongConversion = [&](bool phase) {
        OpenFoamWaveOptions wrong = o;
        std::vector<WaveComponent> written = sea.components;
        for (WaveComponent& c : written) {
            if (phase) {
                // psi = -(phi - w t0): what a writer assuming w t - k x + phi would give.
                c.phase = std::fmod(2.0 * (c.w * o.startTime) - c.phase, kTwoPi) + kTwoPi;
            } else {
                c.theta = -c.theta;
            }
        }
        return openFoamWaveProperties(written, wrong);
    };
    for (const bool phase : {true, false}) {
        const TankCase tank(phase ? "phase" : "direction");
        const std::string failure = tank.run(withWrongConversion(phase));
        ASSERT_EQ(failure, "");
        const auto worst = inletDifference(tank.dir(), sea, o);
        std::cout << (phase ? "wrong phase" : "wrong direction") << ": eta " << worst[0]
                  << " m, alpha " << worst[1] << ", U " << worst[2] << " m/s\n";
        // Hs is 0.19 m: a wrong sea is centimetres off, 1e8 times the tolerance.
        EXPECT_GT(worst[0], 1e-2);
        EXPECT_GT(worst[0], kEtaTolerance);
        EXPECT_GT(worst[2], kVelocityTolerance);
    }
}
