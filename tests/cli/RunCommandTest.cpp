// `seastate run` as a process: every frame it writes equals what core computes, the series and
// tables agree with `seastate transition`, the mesh is a clean surface, /usr/bin/python3 with VTK
// reads it, and interruption, unwritable folders and full disks leave a valid series.
#include "ExportTestUtil.h"
#include "Process.h"

#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/session/SeaSession.h>
#include <seastate/core/spectra/SeaStateTable.h>

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFeatureEdges.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>
#include <utility>

namespace seastate {
namespace {

namespace fs = std::filesystem;
using vis::test::readVtp;
using vis::test::ScratchDir;

// A small grid, a wind change at 0.35 s with a fast rate, and a moving viewpoint: 11 frames in 1 s.
constexpr const char* kRunScenario = R"({
  "seed": 7,
  "wind": [
    {"time": 0, "speed": 10, "direction": 30},
    {"time": 0.35, "speed": 13, "direction": 60}
  ],
  "transition": {"mode": "paper", "rate": 0.05},
  "grid": {"cells": 16, "levels": 2, "spacing": 0},
  "viewpoint": {"start": [0, 0], "path": [{"time": 1, "x": 40, "z": -20}]},
  "output": {"fps": 10, "duration": 1, "compression": "lz4"}
})";
constexpr int kFrames = 11;
constexpr double kFps = 10.0;

std::string writeScenario(const ScratchDir& dir, const std::string& text = kRunScenario) {
    std::string path = (dir.path() / "scenario.json").string();
    std::ofstream(path) << text;
    return path;
}

/// Runs seastate; on an unexpected status prints what it said.
int run(const std::vector<std::string>& arguments, std::string* err = nullptr,
        test::ProcessOptions options = {}) {
    std::string out;
    std::string error;
    const int status = test::runSeastate(arguments, out, error, std::move(options));
    if (err != nullptr) {
        *err = error;
    }
    return status;
}

/// A series is valid when its .pvd is a collection whose every file reads, no frame file is left
/// unlisted and no temporary is left. Returns the number of frames.
std::size_t expectValidSeries(const fs::path& dir) {
    EXPECT_TRUE(vis::test::temporaries(dir).empty());
    const auto entries = vis::test::readPvd(dir / "surface.pvd");
    for (const auto& [time, file] : entries) {
        EXPECT_GT(readVtp(dir / file)->GetNumberOfPoints(), 0) << file;
    }
    std::size_t frameFiles = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        frameFiles += name.rfind("surface_", 0) == 0 ? 1U : 0U;
    }
    EXPECT_EQ(frameFiles, entries.size());
    EXPECT_EQ(vis::test::readPvd(dir / "components.pvd").size(), entries.size());
    return entries.size();
}

double highestBandFrequency(const core::Scenario& scenario) {
    double wMax = 0.0;
    for (const core::WindPoint& point : scenario.wind) {
        wMax = std::max(wMax, core::SeaStateTable::builtin().lookup(point.speed).band.wMax);
    }
    return wMax;
}

class RunTest : public ::testing::Test {
protected:
    void SetUp() override {
        scenarioPath = writeScenario(scratch);
        out = (scratch.path() / "out").string();
    }
    ScratchDir scratch;
    std::string scenarioPath;
    std::string out;
};

/// The file of frame `index` of a series (as ExportWriter names them: surface_000012.vtp).
std::string frameName(const std::string& series, std::size_t index) {
    char digits[24];
    std::snprintf(digits, sizeof digits, "%06zu", index);
    return series + "_" + digits + ".vtp";
}

std::string fileBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(RunTest, ATimeWindowWritesTheWholeRunsFramesThere) {
    // --from 0.25 --to 0.95 --every 2 at 10 frames/s: frames 3, 5, 7, 9 of the whole run, byte for
    // byte (the sea is still simulated from t = 0).
    std::string err;
    ASSERT_EQ(run({"run", "--scenario", scenarioPath, "--out", out}, &err), 0) << err;
    const std::string window = (scratch.path() / "window").string();
    ASSERT_EQ(run({"run", "--scenario", scenarioPath, "--out", window, "--from", "0.25", "--to",
                   "0.95", "--every", "2"},
                  &err),
              0)
        << err;
    const auto entries = vis::test::readPvd(fs::path(window) / "surface.pvd");
    ASSERT_EQ(entries.size(), 4U);
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const std::size_t frame = 3 + 2 * i;
        EXPECT_EQ(entries[i].first, static_cast<double>(frame) / kFps);
        EXPECT_EQ(fileBytes(fs::path(window) / entries[i].second),
                  fileBytes(fs::path(out) / frameName("surface", frame)))
            << "frame " << frame;
        EXPECT_EQ(fileBytes(fs::path(window) / frameName("components", i)),
                  fileBytes(fs::path(out) / frameName("components", frame)))
            << "frame " << frame;
    }
    // --frames counts from --from; a window with no frame and a stride of 0 are refused.
    const std::string counted = (scratch.path() / "counted").string();
    ASSERT_EQ(
        run({"run", "--scenario", scenarioPath, "--out", counted, "--from", "0.5", "--frames", "3"},
            &err),
        0)
        << err;
    EXPECT_EQ(vis::test::readPvd(fs::path(counted) / "surface.pvd").back().first, 0.7);
    const std::string none = (scratch.path() / "none").string();
    EXPECT_EQ(
        run({"run", "--scenario", scenarioPath, "--out", none, "--from", "0.51", "--to", "0.55"},
            &err),
        2);
    EXPECT_NE(err.find("no frame between --from 0.51 s and --to 0.55 s"), std::string::npos) << err;
    EXPECT_EQ(run({"run", "--scenario", scenarioPath, "--out", none, "--every", "0"}, &err), 2);
    EXPECT_NE(err.find("--every must be an integer in [1, 1e7]"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(none));
}

TEST_F(RunTest, EveryFrameEqualsWhatCoreComputes) {
    std::string err;
    ASSERT_EQ(run({"run", "--scenario", scenarioPath, "--out", out, "--arrays", "all"}, &err), 0)
        << err;
    const auto entries = vis::test::readPvd(fs::path(out) / "surface.pvd");
    ASSERT_EQ(entries.size(), static_cast<std::size_t>(kFrames));

    const core::Scenario scenario = app::loadScenarioFile(scenarioPath);
    core::SeaSession simulation(scenario); // the default step, as the GUI's
    core::SurfaceEvaluator evaluator;
    for (int i = 0; i < kFrames; ++i) {
        const double t = i / kFps;
        EXPECT_EQ(entries[static_cast<std::size_t>(i)].first, t);
        if (t > simulation.time()) {
            simulation.advanceTo(t);
        }
        const auto view = scenario.viewpoint.at(t);
        core::ViewGridParams gridParams;
        gridParams.cellsPerLevel = scenario.grid.cells;
        gridParams.levels = scenario.grid.levels;
        // The automatic spacing follows the sea (docs/grid.md): the session's at this time.
        gridParams.spacing = simulation.gridSpacing();
        gridParams.viewX = view.x;
        gridParams.viewZ = view.z;
        const core::ViewGrid grid(gridParams, highestBandFrequency(scenario), scenario.sea.gravity);
        const std::size_t n = grid.vertexCount();
        std::vector<float> dx(n), dy(n), dz(n), nx(n), ny(n), nz(n), jacobian(n);
        evaluator.evaluateGrid(
            simulation.model().waves(), grid, t, core::kAllFields,
            {dx.data(), dy.data(), dz.data(), nx.data(), ny.data(), nz.data(), jacobian.data()});

        auto data = readVtp(fs::path(out) / entries[static_cast<std::size_t>(i)].second);
        ASSERT_EQ(static_cast<std::size_t>(data->GetNumberOfPoints()), n);
        ASSERT_EQ(static_cast<std::size_t>(data->GetNumberOfPolys()), grid.triangleCount());
        vtkPointData* pd = data->GetPointData();
        vtkDataArray* rest = pd->GetArray("RestPosition");
        vtkDataArray* displacement = pd->GetArray("Displacement");
        vtkDataArray* height = pd->GetArray("Height");
        vtkDataArray* horizontal = pd->GetArray("HorizontalDisplacement");
        vtkDataArray* jac = pd->GetArray("Jacobian");
        vtkDataArray* normals = pd->GetArray("Normals");
        for (vtkDataArray* array : {rest, displacement, height, horizontal, jac, normals}) {
            ASSERT_NE(array, nullptr);
        }
        // Both sides run the same float evaluation of the same components; 1e-5 allows a
        // different summation order of ~300 float terms of at most 1 m (300 * 2^-24 = 2e-5 worst
        // case, far less in practice). Rest positions and points are float: at |x| <= 100 m one
        // rounding is 2^-24 * 128 = 8e-6 m, two of them 1.6e-5 m.
        constexpr double kValue = 1e-5;
        constexpr double kPosition = 4e-5;
        for (std::size_t v = 0; v < n; ++v) {
            const auto id = static_cast<vtkIdType>(v);
            ASSERT_NEAR(rest->GetComponent(id, 0), grid.restX()[v], kPosition) << v;
            ASSERT_NEAR(rest->GetComponent(id, 2), grid.restZ()[v], kPosition) << v;
            ASSERT_NEAR(height->GetTuple1(id), dy[v], kValue) << v;
            ASSERT_NEAR(displacement->GetComponent(id, 0), dx[v], kValue) << v;
            ASSERT_NEAR(displacement->GetComponent(id, 1), dy[v], kValue) << v;
            ASSERT_NEAR(displacement->GetComponent(id, 2), dz[v], kValue) << v;
            ASSERT_NEAR(horizontal->GetTuple1(id), std::hypot(dx[v], dz[v]), kValue) << v;
            ASSERT_NEAR(jac->GetTuple1(id), jacobian[v], kValue) << v;
            ASSERT_NEAR(normals->GetComponent(id, 0), nx[v], kValue) << v;
            ASSERT_NEAR(normals->GetComponent(id, 1), ny[v], kValue) << v;
            ASSERT_NEAR(normals->GetComponent(id, 2), nz[v], kValue) << v;
            double p[3];
            data->GetPoint(id, p);
            ASSERT_NEAR(p[0], grid.restX()[v] + dx[v], kPosition) << v;
            ASSERT_NEAR(p[1], dy[v], kValue) << v;
            ASSERT_NEAR(p[2], grid.restZ()[v] + dz[v], kPosition) << v;
        }
        const core::WindModelDiagnostics d = simulation.model().diagnostics();
        vtkFieldData* fd = data->GetFieldData();
        EXPECT_EQ(fd->GetArray("Time")->GetTuple1(0), t);
        EXPECT_EQ(fd->GetArray("WindSpeed")->GetTuple1(0), d.windSpeed);
        EXPECT_NEAR(fd->GetArray("WindDirection")->GetTuple1(0), d.direction * 180.0 / M_PI, 1e-12);
        EXPECT_EQ(fd->GetArray("HsNow")->GetTuple1(0), d.hs);
        EXPECT_EQ(fd->GetArray("HsTarget")->GetTuple1(0), d.hsTarget);
        EXPECT_EQ(fd->GetArray("ComponentCount")->GetTuple1(0), d.componentCount);
        EXPECT_EQ(fd->GetArray("Seed")->GetTuple1(0), 7.0);
        ASSERT_NE(fd->GetArray("GridSpacing"), nullptr);
        EXPECT_EQ(fd->GetArray("GridSpacing")->GetTuple1(0), grid.spacing());
        EXPECT_EQ(fd->GetArray("GridSpacingTime")->GetTuple1(0), simulation.gridSpacingTime());
        EXPECT_EQ(fd->GetArray("SeaStateClass")->GetTuple1(0),
                  core::SeaStateTable::builtin().lookup(d.windSpeed).number);
    }
    expectValidSeries(out);
}

TEST_F(RunTest, ComponentsAndTablesAgreeWithTransition) {
    std::string err;
    ASSERT_EQ(run({"run", "--scenario", scenarioPath, "--out", out}, &err), 0) << err;
    std::string transition;
    // The run's session steps 0.05 s (core::kDefaultSessionStep); transition prints every second
    // step of the same grid.
    ASSERT_EQ(test::runSeastate({"transition", "--scenario", scenarioPath, "--dt", "0.05",
                                 "--duration", "1", "--every", "2", "--precision", "12"},
                                transition, err),
              0)
        << err;
    // transition: t,id,w,theta_deg,amplitude,target; components.csv:
    // t,id,w,theta_deg,kx,kz,amplitude,target
    std::istringstream in(transition);
    std::string line;
    std::getline(in, line);
    ASSERT_EQ(line, "t (s),id,w (rad/s),theta_deg (deg),amplitude (m),target (m)");
    std::map<std::pair<int, long long>, std::vector<double>> expected;
    for (; std::getline(in, line);) {
        const auto row = vis::test::parseRow(line);
        expected[{static_cast<int>(std::lround(row[0] * kFps)), std::llround(row[1])}] = row;
    }
    const auto csv = vis::test::readLines(fs::path(out) / "components.csv");
    ASSERT_EQ(csv.size(), expected.size() + 1);
    EXPECT_EQ(csv[0], "t (s),id,w (rad/s),theta_deg (deg),kx (rad/m),kz (rad/m),amplitude (m),"
                      "target (m)");
    // Both print 12 significant digits of the same doubles; the times differ in the last bit at
    // most (i / 10 against i * 0.1), which may change the 12th digit of nothing else.
    const auto near = [](double a, double b) {
        return std::abs(a - b) <= 1e-11 * std::abs(b) + 1e-300;
    };
    for (std::size_t r = 1; r < csv.size(); ++r) {
        const auto row = vis::test::parseRow(csv[r]);
        ASSERT_EQ(row.size(), 8U);
        const auto key =
            std::make_pair(static_cast<int>(std::lround(row[0] * kFps)), std::llround(row[1]));
        ASSERT_EQ(expected.count(key), 1U) << csv[r];
        const auto& want = expected[key];
        EXPECT_NEAR(row[0], want[0], 1e-12);
        EXPECT_TRUE(near(row[2], want[2])) << csv[r];
        EXPECT_TRUE(near(row[3], want[3])) << csv[r];
        EXPECT_TRUE(near(row[6], want[4])) << csv[r];
        EXPECT_TRUE(near(row[7], want[5])) << csv[r];
        // k from (kx, kz) is the deep-water k = w^2 / g of the component (scenario: deep water).
        EXPECT_NEAR(std::hypot(row[4], row[5]), row[2] * row[2] / 9.8, 1e-10);
    }

    // components.pvd: frame i holds the same components (by Id) with the same amplitudes.
    const auto entries = vis::test::readPvd(fs::path(out) / "components.pvd");
    ASSERT_EQ(entries.size(), static_cast<std::size_t>(kFrames));
    for (std::size_t f = 0; f < entries.size(); ++f) {
        EXPECT_NEAR(entries[f].first, static_cast<double>(f) / kFps, 1e-15);
        auto points = readVtp(fs::path(out) / entries[f].second);
        vtkDataArray* ids = points->GetPointData()->GetArray("Id");
        vtkDataArray* amplitude = points->GetPointData()->GetArray("Amplitude");
        vtkDataArray* target = points->GetPointData()->GetArray("TargetAmplitude");
        ASSERT_NE(ids, nullptr);
        std::size_t count = 0;
        for (const auto& [key, want] : expected) {
            count += key.first == static_cast<int>(f) ? 1U : 0U;
        }
        ASSERT_EQ(static_cast<std::size_t>(points->GetNumberOfPoints()), count);
        for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p) {
            const auto& want = expected[{static_cast<int>(f), std::llround(ids->GetTuple1(p))}];
            ASSERT_FALSE(want.empty());
            EXPECT_TRUE(near(amplitude->GetTuple1(p), want[4]));
            EXPECT_TRUE(near(target->GetTuple1(p), want[5]));
        }
    }

    // spectrum.csv: per frame, S_effective = sum a^2 / (2 dw) of the live components at w. With
    // the scenario's steady start, frame 0 has S_effective = S_target (eq. 6 inverted).
    const auto spectrum = vis::test::readLines(fs::path(out) / "spectrum.csv");
    ASSERT_GT(spectrum.size(), 1U);
    EXPECT_EQ(spectrum[0], "t (s),w (rad/s),S_target (m^2 s/rad),S_effective (m^2 s/rad)");
    std::size_t firstFrameRows = 0;
    for (std::size_t r = 1; r < spectrum.size(); ++r) {
        const auto row = vis::test::parseRow(spectrum[r]);
        ASSERT_EQ(row.size(), 4U);
        if (row[0] == 0.0) {
            ++firstFrameRows;
            EXPECT_NEAR(row[3], row[2], 1e-9 * row[2] + 1e-15) << spectrum[r];
        }
    }
    EXPECT_GT(firstFrameRows, 0U);
}

TEST_F(RunTest, TheMeshIsAManifoldWithItsBoundaryOnTheOuterBorder) {
    ASSERT_EQ(run({"run", "--scenario", scenarioPath, "--out", out, "--frames", "2"}), 0);
    // The topology test uses the rest positions (a flat grid), where the border is known exactly.
    auto data = readVtp(fs::path(out) / "surface_000001.vtp");
    vtkDataArray* rest = data->GetPointData()->GetArray("Displacement");
    ASSERT_NE(rest, nullptr);
    vtkNew<vtkPoints> flat;
    flat->SetNumberOfPoints(data->GetNumberOfPoints());
    double minX = 1e300, maxX = -1e300, minZ = 1e300, maxZ = -1e300;
    for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
        double p[3];
        data->GetPoint(i, p);
        const double x = p[0] - rest->GetComponent(i, 0);
        const double z = p[2] - rest->GetComponent(i, 2);
        flat->SetPoint(i, x, 0.0, z);
        minX = std::min(minX, x);
        maxX = std::max(maxX, x);
        minZ = std::min(minZ, z);
        maxZ = std::max(maxZ, z);
    }
    vtkNew<vtkPolyData> mesh;
    mesh->SetPoints(flat);
    mesh->SetPolys(data->GetPolys());
    vtkNew<vtkFeatureEdges> edges;
    edges->SetInputData(mesh);
    edges->BoundaryEdgesOff();
    edges->FeatureEdgesOff();
    edges->ManifoldEdgesOff();
    edges->NonManifoldEdgesOn();
    edges->Update();
    EXPECT_EQ(edges->GetOutput()->GetNumberOfLines(), 0) << "non-manifold edges";

    edges->NonManifoldEdgesOff();
    edges->BoundaryEdgesOn();
    edges->Update();
    vtkPolyData* boundary = edges->GetOutput();
    ASSERT_GT(boundary->GetNumberOfLines(), 0);
    // Float rest positions (|x| < 100 m): 1e-4 m is several roundings.
    constexpr double kOnBorder = 1e-4;
    double length = 0.0;
    for (vtkIdType i = 0; i < boundary->GetNumberOfPoints(); ++i) {
        double p[3];
        boundary->GetPoint(i, p);
        const bool onBorder =
            std::abs(p[0] - minX) < kOnBorder || std::abs(p[0] - maxX) < kOnBorder ||
            std::abs(p[2] - minZ) < kOnBorder || std::abs(p[2] - maxZ) < kOnBorder;
        EXPECT_TRUE(onBorder) << "boundary point inside the grid at " << p[0] << ", " << p[2];
    }
    vtkCellArray* lines = boundary->GetLines();
    lines->InitTraversal();
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    while (lines->GetNextCell(count, ids) != 0) {
        double a[3];
        double b[3];
        boundary->GetPoint(ids[0], a);
        boundary->GetPoint(ids[1], b);
        length += std::hypot(a[0] - b[0], a[2] - b[2]);
    }
    // The boundary is exactly the outer square: no holes or cracks add length.
    EXPECT_NEAR(length, 2.0 * (maxX - minX) + 2.0 * (maxZ - minZ), 1e-3);
}

TEST_F(RunTest, SystemPythonWithVtkReadsTheSeries) {
    if (std::system("/usr/bin/python3 -c 'import vtk' >/dev/null 2>&1") != 0) {
        GTEST_SKIP() << "/usr/bin/python3 has no vtk module (install python3-vtk9)";
    }
    ASSERT_EQ(run({"run", "--scenario", scenarioPath, "--out", out}), 0);
    const std::string script = (scratch.path() / "read.py").string();
    std::ofstream(script) << R"(import sys, os, xml.etree.ElementTree as ET
import vtk
folder = sys.argv[1]
for series, arrays in (("surface", ["Displacement", "Height", "Jacobian", "Normals"]),
                       ("components", ["Amplitude", "TargetAmplitude", "Frequency", "Direction", "Id"])):
    sets = ET.parse(os.path.join(folder, series + ".pvd")).getroot().find("Collection").findall("DataSet")
    assert len(sets) == 11, len(sets)
    for i, ds in enumerate(sets):
        assert abs(float(ds.get("timestep")) - i / 10) < 1e-12
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(folder, ds.get("file")))
        reader.Update()
        data = reader.GetOutput()
        assert data.GetNumberOfPoints() > 0
        for name in arrays:
            assert data.GetPointData().GetArray(name) is not None, (series, name)
print("ok")
)";
    std::string pyOut;
    const std::string command = "/usr/bin/python3 '" + script + "' '" + out + "' 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) {
        pyOut.append(buffer, n);
    }
    EXPECT_EQ(::pclose(pipe), 0) << pyOut;
    EXPECT_EQ(pyOut, "ok\n");
}

/// Starts a run too long to finish, waits for a few complete frames, sends `signal`, and checks
/// the status and the series.
void interruptRun(const std::string& scenario, const std::string& out, int signal) {
    const pid_t child = test::startSeastate(
        {"run", "--scenario", scenario, "--out", out, "--frames", "1000000"}, {});
    ASSERT_GT(child, 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
        std::error_code error;
        if (fs::exists(fs::path(out) / "surface_000003.vtp", error)) {
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ASSERT_EQ(::kill(child, signal), 0);
    EXPECT_EQ(test::waitExit(child), 128 + signal);
    const std::size_t frames = expectValidSeries(out);
    EXPECT_GE(frames, 3U);
    EXPECT_LT(frames, 1000000U);
    // The tables are renamed at the end and hold whole frames: the last row is the last frame.
    const auto components = vis::test::readLines(fs::path(out) / "components.csv");
    ASSERT_GT(components.size(), 1U);
    EXPECT_NEAR(vis::test::parseRow(components.back())[0], static_cast<double>(frames - 1) / kFps,
                1e-9);
}

TEST_F(RunTest, SigintStopsAfterTheCurrentFrameWithStatus130) {
    interruptRun(scenarioPath, out, SIGINT);
}

TEST_F(RunTest, SigtermStopsWithStatus143) {
    interruptRun(scenarioPath, out, SIGTERM);
}

TEST_F(RunTest, ANonEmptyFolderNeedsForce) {
    fs::create_directories(out);
    std::ofstream(fs::path(out) / "notes.txt") << "x";
    std::string err;
    EXPECT_EQ(run({"run", "--scenario", scenarioPath, "--out", out, "--frames", "1"}, &err), 2);
    EXPECT_NE(err.find("--force"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(fs::path(out) / "surface.pvd"));
    EXPECT_EQ(run({"run", "--scenario", scenarioPath, "--out", out, "--frames", "2", "--force"}),
              0);
    EXPECT_EQ(expectValidSeries(out), 2U);
}

TEST_F(RunTest, TheDefaultCompressionIsLz4AndEveryOneCanBeChosen) {
    std::string text = kRunScenario;
    const std::string setting = R"(, "compression": "lz4")";
    text.erase(text.find(setting), setting.size());
    const std::string path = writeScenario(scratch, text);
    const auto compressor = [&](const std::vector<std::string>& extra) {
        std::vector<std::string> arguments{"run", "--scenario", path, "--out",
                                           out,   "--frames",   "1",  "--force"};
        arguments.insert(arguments.end(), extra.begin(), extra.end());
        EXPECT_EQ(run(arguments), 0);
        const std::string head = fileBytes(fs::path(out) / frameName("surface", 0)).substr(0, 400);
        const auto at = head.find("compressor=\"");
        return at == std::string::npos ? std::string("none")
                                       : head.substr(at + 12, head.find('"', at + 12) - at - 12);
    };
    EXPECT_EQ(compressor({}), "vtkLZ4DataCompressor");
    EXPECT_EQ(compressor({"--compression", "zlib"}), "vtkZLibDataCompressor");
    EXPECT_EQ(compressor({"--compression", "none"}), "none");
}

TEST_F(RunTest, BadOptionsAreUsageErrors) {
    std::string err;
    EXPECT_EQ(
        run({"run", "--scenario", scenarioPath, "--out", out, "--arrays", "Height,Foam"}, &err), 2);
    EXPECT_NE(err.find("Foam"), std::string::npos) << err;
    EXPECT_EQ(
        run({"run", "--scenario", scenarioPath, "--out", out, "--frames", "2", "--duration", "1"}),
        2);
    EXPECT_EQ(run({"run", "--scenario", scenarioPath, "--out", out, "--compression", "bz2"}), 2);
    EXPECT_EQ(run({"run", "--scenario", scenarioPath, "--out", out, "--fps", "0"}), 2);
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(RunTest, AnUnwritableFolderIsAnErrorWithStatus1) {
    fs::create_directories(out);
    test::ProcessOptions options;
    if (::geteuid() == 0) {
        options.asNobody = true; // root writes anywhere: run as nobody instead
    } else {
        ::chmod(out.c_str(), 0555);
    }
    std::string err;
    EXPECT_EQ(
        run({"run", "--scenario", scenarioPath, "--out", out, "--frames", "2"}, &err, options), 1);
    EXPECT_NE(err.find("Permission denied"), std::string::npos) << err;
    ::chmod(out.c_str(), 0755);
    EXPECT_TRUE(fs::is_empty(out));
}

// A file-size limit fails writes with EFBIG like a full disk: components.csv grows by about
// 25 kB a frame and reaches 200 kB after a few frames, each frame file being smaller.
TEST_F(RunTest, AFullDiskIsAnErrorWithStatus1AndAValidSeries) {
    test::ProcessOptions options;
    options.fileSizeLimit = 200UL * 1024;
    std::string err;
    EXPECT_EQ(
        run({"run", "--scenario", scenarioPath, "--out", out, "--frames", "1000"}, &err, options),
        1);
    EXPECT_NE(err.find("File too large"), std::string::npos) << err;
    const std::size_t frames = expectValidSeries(out);
    EXPECT_GE(frames, 1U);
    EXPECT_LT(frames, 1000U);
    const auto spectrum = vis::test::readLines(fs::path(out) / "spectrum.csv");
    ASSERT_GT(spectrum.size(), 1U);
    EXPECT_NEAR(vis::test::parseRow(spectrum.back())[0], static_cast<double>(frames - 1) / kFps,
                1e-9);
}

// A limit below the size of one surface frame: the first frame file fails (VTK 9.1's own file
// writer would crash here; SeaState writes VTK's output itself).
TEST_F(RunTest, AFrameLargerThanTheSpaceLeftIsAnErrorWithStatus1) {
    test::ProcessOptions options;
    options.fileSizeLimit = 16UL * 1024;
    std::string err;
    EXPECT_EQ(run({"run", "--scenario", scenarioPath, "--out", out, "--frames", "5", "--arrays",
                   "all", "--compression", "none"},
                  &err, options),
              1);
    EXPECT_NE(err.find("surface_000000.vtp: File too large"), std::string::npos) << err;
    EXPECT_EQ(expectValidSeries(out), 0U);
}

// A real ENOSPC on a small tmpfs, when this user may mount one (root on most CI machines).
TEST_F(RunTest, ARealFullFileSystemIsAnErrorWithStatus1AndAValidSeries) {
    const fs::path mount = scratch.path() / "small";
    fs::create_directories(mount);
    const std::string command =
        "mount -t tmpfs -o size=1m tmpfs '" + mount.string() + "' 2>/dev/null";
    if (::geteuid() != 0 || std::system(command.c_str()) != 0) {
        GTEST_SKIP() << "cannot mount a tmpfs here; the file-size-limit test covers write errors";
    }
    std::string err;
    const std::string target = (mount / "out").string();
    const int status =
        run({"run", "--scenario", scenarioPath, "--out", target, "--frames", "1000"}, &err);
    EXPECT_EQ(status, 1);
    EXPECT_NE(err.find("No space left on device"), std::string::npos) << err;
    const std::size_t frames = expectValidSeries(target);
    EXPECT_LT(frames, 1000U);
    std::system(("umount '" + mount.string() + "'").c_str());
}

} // namespace
} // namespace seastate

namespace seastate {
namespace {

/// Rest positions of a surface file (x, z of RestPosition) as sorted pairs.
std::vector<std::pair<float, float>> restPositions(const fs::path& file) {
    auto data = readVtp(file);
    vtkDataArray* rest = data->GetPointData()->GetArray("RestPosition");
    std::vector<std::pair<float, float>> positions;
    if (rest == nullptr) {
        return positions;
    }
    for (vtkIdType i = 0; i < rest->GetNumberOfTuples(); ++i) {
        positions.emplace_back(static_cast<float>(rest->GetComponent(i, 0)),
                               static_cast<float>(rest->GetComponent(i, 2)));
    }
    std::sort(positions.begin(), positions.end());
    return positions;
}

TEST_F(RunTest, GridOptionsOverrideTheScenariosGrid) {
    // --cells 8 --levels 1 --spacing 2: one level of 9 x 9 vertices, 2 m apart (ViewGrid.h).
    std::string err;
    ASSERT_EQ(run({"run", "--scenario", scenarioPath, "--out", out, "--frames", "2", "--cells", "8",
                   "--levels", "1", "--spacing", "2", "--arrays", "RestPosition,Height"},
                  &err),
              0)
        << err;
    const auto rest = restPositions(fs::path(out) / frameName("surface", 0));
    ASSERT_EQ(rest.size(), 81U);
    EXPECT_EQ(rest.back().first - rest.front().first, 16.0F); // 8 cells of 2 m
    EXPECT_EQ(readVtp(fs::path(out) / frameName("surface", 0))->GetNumberOfPolys(), 2 * 8 * 8);
    // Two levels of 8 cells: (M+1)^2 + (L-1)(3 M^2 / 4 + M) = 81 + 56 vertices.
    const std::string two = (scratch.path() / "two").string();
    ASSERT_EQ(run({"run", "--scenario", scenarioPath, "--out", two, "--frames", "1", "--cells", "8",
                   "--levels", "2"},
                  &err),
              0)
        << err;
    EXPECT_EQ(readVtp(fs::path(two) / frameName("surface", 0))->GetNumberOfPoints(), 137);
}

TEST_F(RunTest, TheGridFollowsAGaleAndTheSeriesSaysWhereItsSpacingChanged) {
    // calm-to-gale, a frame every 10 s to 100 s: the spacing grows with the sea, each frame's
    // GridSpacingTime says when its spacing was chosen, and the grid (128 cells, 3 levels: 512
    // finest cells across) covers two peak wavelengths of the wind at every frame.
    const std::string scenario = SEASTATE_SOURCE_DIR "/data/scenarios/calm-to-gale.json";
    std::string err;
    ASSERT_EQ(run({"run", "--scenario", scenario, "--out", out, "--fps", "0.1", "--to", "100",
                   "--arrays", "none"},
                  &err),
              0)
        << err;
    EXPECT_EQ(err, "");
    const auto entries = vis::test::readPvd(fs::path(out) / "surface.pvd");
    ASSERT_EQ(entries.size(), 11U);
    double previousTime = -1.0;
    double previousSpacing = 0.0;
    int changes = 0;
    for (const auto& [t, file] : entries) {
        const auto data = readVtp(fs::path(out) / file);
        vtkFieldData* fd = data->GetFieldData();
        ASSERT_NE(fd->GetArray("GridSpacing"), nullptr);
        const double spacing = fd->GetArray("GridSpacing")->GetTuple1(0);
        const double since = fd->GetArray("GridSpacingTime")->GetTuple1(0);
        EXPECT_LE(since, t);
        if (previousTime >= 0.0 && spacing != previousSpacing) {
            EXPECT_GT(since, previousTime) << "t = " << t; // the change is dated inside the gap
            ++changes;
        }
        const double u = t <= 10.0 ? 3.0 : t >= 70.0 ? 20.0 : 3.0 + 17.0 * (t - 10.0) / 60.0;
        const double wp = std::pow(4.0 * 0.74 / 5.0, 0.25) * 9.8 / u;
        EXPECT_GE(512.0 * spacing, 2.0 * 2.0 * M_PI * 9.8 / (wp * wp)) << "t = " << t;
        previousTime = t;
        previousSpacing = spacing;
    }
    EXPECT_GE(changes, 2);
}

TEST_F(RunTest, AFixedGridStaysWhereTheViewpointStarts) {
    // The scenario's viewpoint moves 40 m in x and 20 m in z during the run: the grid follows it
    // unless --fixed-grid holds it at the start (0, 0).
    std::string err;
    const std::vector<std::string> grid{"--cells",   "8", "--levels", "2",
                                        "--spacing", "1", "--arrays", "RestPosition"};
    std::vector<std::string> fixed{"run", "--scenario", scenarioPath, "--out", out, "--fixed-grid"};
    fixed.insert(fixed.end(), grid.begin(), grid.end());
    ASSERT_EQ(run(fixed, &err), 0) << err;
    const auto first = restPositions(fs::path(out) / frameName("surface", 0));
    ASSERT_FALSE(first.empty());
    for (int i = 1; i < kFrames; ++i) {
        EXPECT_EQ(restPositions(fs::path(out) / frameName("surface", static_cast<std::size_t>(i))),
                  first)
            << "frame " << i;
    }
    // Centred at the start: the outer level spans 16 m, from -8 to 8 (levels snap to 2 s_i).
    EXPECT_EQ(first.front().first, -8.0F);
    EXPECT_EQ(first.back().first, 8.0F);

    const std::string moving = (scratch.path() / "moving").string();
    std::vector<std::string> follow{"run", "--scenario", scenarioPath, "--out", moving};
    follow.insert(follow.end(), grid.begin(), grid.end());
    ASSERT_EQ(run(follow, &err), 0) << err;
    EXPECT_EQ(restPositions(fs::path(moving) / frameName("surface", 0)), first);
    EXPECT_NE(restPositions(fs::path(moving) / frameName("surface", kFrames - 1)), first);
}

TEST_F(RunTest, BadGridOptionsAreUsageErrorsNamingTheOption) {
    const std::string none = (scratch.path() / "none").string();
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"--cells", "7"}, "--cells: expected an even integer in [8, 4096], found 7"},
        {{"--cells", "5000"}, "--cells: expected an even integer in [8, 4096]"},
        {{"--levels", "0"}, "--levels: expected"},
        {{"--spacing", "1e-5"}, "--spacing: expected 0 (automatic) or a spacing"},
        {{"--cells", "4096", "--levels", "16"}, "--cells/--levels: expected a grid"},
        {{"--threads", "0"}, "--threads must be an integer in [1, 256] (got 0)"},
    };
    for (const auto& [options, message] : cases) {
        std::vector<std::string> arguments{"run", "--scenario", scenarioPath, "--out", none};
        arguments.insert(arguments.end(), options.begin(), options.end());
        std::string err;
        EXPECT_EQ(run(arguments, &err), 2) << options.front();
        EXPECT_NE(err.find(message), std::string::npos) << err;
        EXPECT_FALSE(fs::exists(none));
    }
}

TEST_F(RunTest, OneAndTwoThreadsWriteTheSameBytes) {
    // One thread writes each frame itself; two have two writer threads, several frames in flight.
    std::string err;
    const std::string one = (scratch.path() / "one").string();
    const std::string two = (scratch.path() / "two").string();
    for (const auto& [folder, threads] : {std::pair{one, "1"}, std::pair{two, "2"}}) {
        ASSERT_EQ(run({"run", "--scenario", scenarioPath, "--out", folder, "--frames", "8",
                       "--threads", threads},
                      &err),
                  0)
            << err;
    }
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(two)) {
        ++files;
        const fs::path same = fs::path(one) / entry.path().filename();
        ASSERT_TRUE(fs::exists(same)) << same;
        EXPECT_EQ(fileBytes(entry.path()), fileBytes(same)) << entry.path().filename();
    }
    EXPECT_EQ(static_cast<std::size_t>(
                  std::distance(fs::directory_iterator(one), fs::directory_iterator())),
              files);
    EXPECT_EQ(files, 2U * 8U + 4U); // 8 surface and component files, 2 indexes, 2 tables
}

TEST_F(RunTest, OneThreadWritesTheSameBytes) {
    std::string err;
    ASSERT_EQ(run({"run", "--scenario", scenarioPath, "--out", out, "--frames", "3"}, &err), 0)
        << err;
    const std::string single = (scratch.path() / "single").string();
    ASSERT_EQ(
        run({"run", "--scenario", scenarioPath, "--out", single, "--frames", "3", "--threads", "1"},
            &err),
        0)
        << err;
    for (const auto& entry : fs::directory_iterator(out)) {
        EXPECT_EQ(fileBytes(entry.path()), fileBytes(fs::path(single) / entry.path().filename()))
            << entry.path().filename();
    }
}

} // namespace
} // namespace seastate
