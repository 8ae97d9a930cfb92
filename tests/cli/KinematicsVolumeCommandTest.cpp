// `seastate kinematics --volume DIR`: the series read back with VTK's readers equals core's
// kinematics at the grid's points (the model options reach it), /usr/bin/python3 with VTK reads
// the .pvd's frames, and bad input or a folder that is not SeaState's exits 2 writing nothing.
#include "ExportTestUtil.h"
#include "Process.h"

#include <seastate/core/evaluation/Kinematics.h>
#include <seastate/core/spectra/ComponentSet.h>

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLStructuredGridReader.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

namespace seastate {
namespace {

namespace fs = std::filesystem;
using vis::test::readPvd;
using vis::test::ScratchDir;

int run(const std::vector<std::string>& args, std::string& out, std::string& err) {
    return test::runSeastate(args, out, err);
}

} // namespace

TEST(KinematicsVolumeCommand, SeriesEqualsCoreAtTheGridPoints) {
    ScratchDir scratch;
    const std::string dir = (scratch.path() / "volume").string();
    std::string out, err;
    ASSERT_EQ(run({"kinematics",
                   "--wind",
                   "7",
                   "--direction",
                   "40",
                   "--depth",
                   "18",
                   "--volume",
                   dir,
                   "--area",
                   "-30,10,60,20",
                   "--cells",
                   "6,4,2",
                   "--volume-depth",
                   "12",
                   "--t0",
                   "3",
                   "--duration",
                   "1",
                   "--dt",
                   "0.5",
                   "--wheeler",
                   "--density",
                   "1000",
                   "--compression",
                   "zlib"},
                  out, err),
              0)
        << err;
    EXPECT_EQ(err, "");
    EXPECT_EQ(out,
              "seastate kinematics: 3 frames of 105 points (12 m deep) written to " + dir + "\n");
    core::SeaParams sea;
    sea.windSpeed = 7.0;
    sea.direction = 40.0 * std::acos(-1.0) / 180.0;
    sea.depth = 18.0;
    core::KinematicsParams params;
    params.depth = 18.0;
    params.density = 1000.0;
    params.wheeler = true;
    const core::Kinematics kinematics(core::buildComponents(sea).components, params);
    const auto entries = readPvd(fs::path(dir) / "volume.pvd");
    ASSERT_EQ(entries.size(), 3U);
    double largestPressure = 0.0;
    for (std::size_t f = 0; f < entries.size(); ++f) {
        const double t = 3.0 + 0.5 * static_cast<double>(f);
        EXPECT_DOUBLE_EQ(entries[f].first, t);
        vtkNew<vtkXMLStructuredGridReader> reader;
        reader->SetFileName((fs::path(dir) / entries[f].second).string().c_str());
        reader->Update();
        ASSERT_EQ(reader->GetErrorCode(), 0UL);
        vtkStructuredGrid* grid = reader->GetOutput();
        ASSERT_EQ(grid->GetNumberOfPoints(), 7 * 5 * 3);
        vtkDataArray* velocity = grid->GetPointData()->GetArray("Velocity");
        vtkDataArray* pressure = grid->GetPointData()->GetArray("DynamicPressure");
        ASSERT_NE(velocity, nullptr);
        ASSERT_NE(pressure, nullptr);
        for (int k = 0; k < 3; ++k) {
            for (int j = 0; j < 5; ++j) {
                for (int i = 0; i < 7; ++i) {
                    const vtkIdType p = i + 7 * (j + 5 * k);
                    double point[3];
                    grid->GetPoint(p, point);
                    const double x = -30.0 + 10.0 * i;
                    const double z = 10.0 + 10.0 * k;
                    // Float32 points: x and z to float rounding of |x| <= 30 m.
                    EXPECT_NEAR(point[0], x, 1e-5);
                    EXPECT_NEAR(point[2], z, 1e-5);
                    const double eta = kinematics.atPoint(x, 0.0, z, t).elevation;
                    // Evenly up the column, the top point on the surface exactly.
                    const double y = j == 4 ? eta : -12.0 + (eta + 12.0) * j / 4.0;
                    EXPECT_NEAR(point[1], y, 1e-5);
                    // Core at the exact point; the stored values are floats of these.
                    const core::KinematicsSample s = kinematics.atPoint(x, y, z, t);
                    EXPECT_TRUE(s.wet);
                    for (int c = 0; c < 3; ++c) {
                        EXPECT_NEAR(velocity->GetComponent(p, c), s.velocity[c],
                                    1e-6 * std::max(1.0, std::abs(s.velocity[c])));
                    }
                    EXPECT_NEAR(pressure->GetTuple1(p), s.dynamicPressure,
                                1e-6 * std::max(1.0, std::abs(s.dynamicPressure)));
                    largestPressure = std::max(largestPressure, std::abs(s.dynamicPressure));
                }
            }
        }
    }
    EXPECT_GT(largestPressure, 100.0) << "a 7 m/s sea moves the water";
}

TEST(KinematicsVolumeCommand, SystemPythonWithVtkReadsTheSeries) {
    if (std::system("/usr/bin/python3 -c 'import vtk' >/dev/null 2>&1") != 0) {
        GTEST_SKIP() << "/usr/bin/python3 has no vtk module (install python3-vtk9)";
    }
    ScratchDir scratch;
    const std::string dir = (scratch.path() / "volume").string();
    std::string out, err;
    ASSERT_EQ(
        run({"kinematics", "--volume", dir, "--cells", "4,3,5", "--duration", "0.2", "--dt", "0.1"},
            out, err),
        0)
        << err;
    const std::string script = (scratch.path() / "read.py").string();
    std::ofstream(script) << R"(import sys, os, xml.etree.ElementTree as ET
import vtk
folder = sys.argv[1]
sets = ET.parse(os.path.join(folder, "volume.pvd")).getroot().find("Collection").findall("DataSet")
assert len(sets) == 3, len(sets)
for ds in sets:
    reader = vtk.vtkXMLStructuredGridReader()
    reader.SetFileName(os.path.join(folder, ds.get("file")))
    reader.Update()
    data = reader.GetOutput()
    assert data.GetDimensions() == (5, 4, 6), data.GetDimensions()
    for name in ("Velocity", "Acceleration", "DynamicPressure"):
        assert data.GetPointData().GetArray(name) is not None, name
print("ok")
)";
    const std::string command = "/usr/bin/python3 '" + script + "' '" + dir + "' 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string pyOut;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) {
        pyOut.append(buffer, n);
    }
    EXPECT_EQ(::pclose(pipe), 0) << pyOut;
    EXPECT_EQ(pyOut, "ok\n");
}

TEST(KinematicsVolumeCommand, BadInputExitsTwoAndWritesNothing) {
    ScratchDir scratch;
    const std::string dir = (scratch.path() / "volume").string();
    const std::vector<std::vector<std::string>> cases{
        {"--area", "1,2,3"},
        {"--area", "0,0,-5,5"},
        {"--cells", "0,2,2"},
        {"--cells", "2.5,2,2"},
        {"--cells", "1000,1000,2"},
        {"--depth", "10", "--volume-depth", "11"},
        {"--volume-depth", "-1"},
        {"--dt", "0"},
        {"--duration", "1e6", "--dt", "1e-3"},
        {"--compression", "zip"},
        {"--lagrangian"},
        {"--at", "0,0,0"},
        {"--format", "json"},
    };
    for (const auto& extra : cases) {
        std::vector<std::string> args{"kinematics", "--volume", dir};
        args.insert(args.end(), extra.begin(), extra.end());
        std::string out, err;
        EXPECT_EQ(run(args, out, err), 2) << extra.front();
        EXPECT_EQ(out, "");
        EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
        EXPECT_FALSE(fs::exists(dir)) << extra.front();
    }
    std::string out, err;
    EXPECT_EQ(run({"kinematics", "--cells", "2,2,2", "--at", "0,0,0"}, out, err), 2);
    EXPECT_NE(err.find("need --volume"), std::string::npos) << err;
    // A folder holding somebody else's file is refused without --force and left as it was.
    fs::create_directories(dir);
    std::ofstream(fs::path(dir) / "mine.txt") << "mine\n";
    EXPECT_EQ(run({"kinematics", "--volume", dir}, out, err), 2);
    EXPECT_NE(err.find("use --force"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(fs::path(dir) / "volume.pvd"));
    EXPECT_EQ(run({"kinematics", "--volume", dir, "--force", "--duration", "0"}, out, err), 0)
        << err;
    EXPECT_TRUE(fs::exists(fs::path(dir) / "mine.txt"));
    EXPECT_EQ(readPvd(fs::path(dir) / "volume.pvd").size(), 1U);
}

} // namespace seastate
