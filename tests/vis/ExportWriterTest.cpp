// Tests the export folder: frames read back with VTK's XML readers, the .pvd lists every frame with
// its time, the tables hold one block of rows per frame, and failures leave a valid series.
#include "ExportTestUtil.h"
#include "FileSizeLimit.h"
#include "TestMesh.h"

#include <seastate/core/common/Compass.h>
#include <seastate/vis/export/ExportWriter.h>

#include <gtest/gtest.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <unistd.h>

namespace seastate::vis {
namespace {

namespace fs = std::filesystem;
using test::readVtp;

std::vector<ComponentRow> componentRows(double t) {
    std::vector<ComponentRow> rows;
    for (int i = 0; i < 5; ++i) {
        ComponentRow row;
        row.id = 10 + i;
        row.w = 0.5 + 0.1 * i;
        row.theta = -0.5 + 0.25 * i;
        row.kx = row.w * row.w / 9.8 * std::cos(row.theta);
        row.kz = row.w * row.w / 9.8 * std::sin(row.theta);
        row.amplitude = 0.1 * (i + 1) + 0.01 * t;
        row.target = 0.1 * (i + 1);
        rows.push_back(row);
    }
    return rows;
}

std::vector<SpectrumRow> spectrumRows(double t) {
    return {{0.5, 1.0, 0.9 + t}, {0.6, 0.8, 0.7 + t}, {0.7, 0.5, 0.5}};
}

/// Writes `frames` frames at t = 0.25 i to `dir`; without `rows` the tables get no rows.
void writeRun(const std::string& dir, int frames, Compression compression,
              const test::Lattice& mesh, bool force = false, bool rows = true) {
    ExportOptions options;
    options.directory = dir;
    options.compression = compression;
    options.force = force;
    ExportWriter writer(options);
    SurfacePolyData surface;
    surface.setMesh(mesh.restX, mesh.restZ, mesh.triangles);
    for (int i = 0; i < frames; ++i) {
        const double t = 0.25 * i;
        test::fillOutput(surface.output(), mesh, t);
        FrameInfo info;
        info.time = t;
        info.windSpeed = 10.0;
        surface.update(info);
        writer.writeFrame(info, surface, rows ? componentRows(t) : std::vector<ComponentRow>{},
                          rows ? spectrumRows(t) : std::vector<SpectrumRow>{});
    }
    writer.finish();
    EXPECT_EQ(writer.frameCount(), static_cast<std::size_t>(frames));
}

/// Runs `write` in a child process whose files may not grow past `bytes` (FileSizeLimit.h).
/// Returns the child's exit status: 3 when `write` threw WriteError, 0 when it returned; -1 when
/// the child could not start or did not exit.
template <typename Write>
int exitStatusUnderFileSizeLimit(rlim_t bytes, Write write) {
    return test::exitStatusUnderFileSizeLimit(bytes, [&] {
        try {
            write();
        } catch (const WriteError& error) {
            std::fprintf(stderr, "%s\n", error.what());
            return 3;
        }
        return 0;
    });
}

class ExportWriterCompression : public ::testing::TestWithParam<Compression> {};

TEST_P(ExportWriterCompression, FilesNameVtksOwnCompressor) {
    // A reader instantiates the class the file names: it must be VTK's, not SeaState's checked one.
    test::ScratchDir dir;
    writeRun(dir.str(), 1, GetParam(), test::makeLattice(3, 3, 1.0));
    const std::vector<std::string> lines =
        test::readLines(dir.path() / frameFileName("surface", 0));
    ASSERT_GE(lines.size(), 2U);
    const char* expected = GetParam() == Compression::Zlib  ? "compressor=\"vtkZLibDataCompressor\""
                           : GetParam() == Compression::Lz4 ? "compressor=\"vtkLZ4DataCompressor\""
                                                            : nullptr;
    if (expected != nullptr) {
        EXPECT_NE(lines[1].find(expected), std::string::npos) << lines[1];
    } else {
        EXPECT_EQ(lines[1].find("compressor="), std::string::npos) << lines[1];
    }
}

TEST_P(ExportWriterCompression, FramesReadBackExactly) {
    test::ScratchDir dir;
    const test::Lattice mesh = test::makeLattice(9, 7, 1.5);
    writeRun(dir.str(), 3, GetParam(), mesh);

    const auto entries = test::readPvd(dir.path() / "surface.pvd");
    ASSERT_EQ(entries.size(), 3U);
    for (std::size_t f = 0; f < entries.size(); ++f) {
        const double t = 0.25 * static_cast<double>(f);
        EXPECT_EQ(entries[f].first, t);
        EXPECT_EQ(entries[f].second, frameFileName("surface", f));
        auto data = readVtp(dir.path() / entries[f].second);
        ASSERT_EQ(data->GetNumberOfPoints(), 63);
        ASSERT_EQ(data->GetNumberOfPolys(), 96);
        // The expected values are recomputed the way the writer got them: float buffers.
        SurfacePolyData expected;
        expected.setMesh(mesh.restX, mesh.restZ, mesh.triangles);
        test::fillOutput(expected.output(), mesh, t);
        expected.update(FrameInfo{});
        for (const char* name : {"Displacement", "Height", "HorizontalDisplacement", "Jacobian",
                                 "Normals", "RestPosition"}) {
            vtkDataArray* read = data->GetPointData()->GetArray(name);
            vtkDataArray* want = expected.polyData()->GetPointData()->GetArray(name);
            ASSERT_NE(read, nullptr) << name;
            ASSERT_EQ(read->GetNumberOfComponents(), want->GetNumberOfComponents()) << name;
            for (vtkIdType i = 0; i < 63; ++i) {
                for (int c = 0; c < read->GetNumberOfComponents(); ++c) {
                    // Binary float blocks are lossless: the same bits come back.
                    ASSERT_EQ(read->GetComponent(i, c), want->GetComponent(i, c)) << name << i;
                }
            }
        }
        EXPECT_EQ(data->GetFieldData()->GetArray("Time")->GetTuple1(0), t);
    }
    EXPECT_TRUE(test::temporaries(dir.path()).empty());

    const auto components = test::readPvd(dir.path() / "components.pvd");
    ASSERT_EQ(components.size(), 3U);
    auto points = readVtp(dir.path() / components[2].second);
    ASSERT_EQ(points->GetNumberOfPoints(), 5);
    EXPECT_EQ(points->GetNumberOfVerts(), 5);
    const auto rows = componentRows(0.5);
    for (vtkIdType i = 0; i < 5; ++i) {
        const ComponentRow& row = rows[static_cast<std::size_t>(i)];
        EXPECT_EQ(points->GetPoint(i)[0], row.kx);
        EXPECT_EQ(points->GetPoint(i)[2], row.kz);
        EXPECT_EQ(points->GetPointData()->GetArray("Amplitude")->GetTuple1(i), row.amplitude);
        EXPECT_EQ(points->GetPointData()->GetArray("TargetAmplitude")->GetTuple1(i), row.target);
        EXPECT_EQ(points->GetPointData()->GetArray("Frequency")->GetTuple1(i), row.w);
        EXPECT_EQ(points->GetPointData()->GetArray("Direction")->GetTuple1(i), row.theta);
        EXPECT_EQ(points->GetPointData()->GetArray("Id")->GetTuple1(i),
                  static_cast<double>(row.id));
    }
}

INSTANTIATE_TEST_SUITE_P(AllCompressions, ExportWriterCompression,
                         ::testing::Values(Compression::Zlib, Compression::Lz4, Compression::None));

TEST(ExportWriter, TablesHoldOneBlockOfRowsPerFrame) {
    test::ScratchDir dir;
    writeRun(dir.str(), 4, Compression::Lz4, test::makeLattice(3, 3, 1.0));
    const auto spectrum = test::readLines(dir.path() / "spectrum.csv");
    ASSERT_EQ(spectrum.size(), 1U + 4U * 3U);
    EXPECT_EQ(spectrum[0], "t (s),w (rad/s),S_target (m^2 s/rad),S_effective (m^2 s/rad)");
    const auto row = test::parseRow(spectrum[1 + 3 * 2 + 1]); // frame 2, second frequency
    ASSERT_EQ(row.size(), 4U);
    EXPECT_EQ(row[0], 0.5);
    EXPECT_EQ(row[1], 0.6);
    EXPECT_EQ(row[2], 0.8);
    EXPECT_NEAR(row[3], 1.2, 1e-12); // printed with 12 significant digits

    const auto components = test::readLines(dir.path() / "components.csv");
    ASSERT_EQ(components.size(), 1U + 4U * 5U);
    EXPECT_EQ(components[0], "t (s),id,w (rad/s),theta_deg (deg),kx (rad/m),kz (rad/m),"
                             "amplitude (m),target (m)");
    const auto c = test::parseRow(components[1 + 5 * 3 + 4]); // frame 3, last component
    const ComponentRow want = componentRows(0.75)[4];
    ASSERT_EQ(c.size(), 8U);
    EXPECT_EQ(c[0], 0.75);
    EXPECT_EQ(c[1], 14.0);
    // 12 significant digits: relative error below 5e-12.
    for (const auto& [got, expected] : {std::pair{c[2], want.w},
                                        {c[3], core::wrapDegrees(core::radToDeg(want.theta))},
                                        {c[4], want.kx},
                                        {c[5], want.kz},
                                        {c[6], want.amplitude},
                                        {c[7], want.target}}) {
        EXPECT_NEAR(got, expected, 5e-12 * std::abs(expected));
    }
}

TEST(ExportWriter, RefusesANonEmptyFolderUnlessForced) {
    test::ScratchDir dir;
    { std::ofstream(dir.path() / "notes.txt") << "keep me\n"; }
    const test::Lattice mesh = test::makeLattice(3, 3, 1.0);
    ExportOptions options;
    options.directory = dir.str();
    EXPECT_THROW(ExportWriter{options}, DirectoryNotEmpty);

    writeRun(dir.str(), 5, Compression::Zlib, mesh, true);
    writeRun(dir.str(), 2, Compression::Zlib, mesh, true);
    // The second run replaced the first one's frames; other files stay.
    EXPECT_TRUE(fs::exists(dir.path() / "notes.txt"));
    EXPECT_EQ(test::readPvd(dir.path() / "surface.pvd").size(), 2U);
    EXPECT_FALSE(fs::exists(dir.path() / frameFileName("surface", 2)));
    EXPECT_FALSE(fs::exists(dir.path() / frameFileName("components", 4)));
}

TEST(ExportWriter, ForceRemovesOnlyRegularSeriesFilesAndRefusesPlantedLinks) {
    test::ScratchDir dir;
    const test::Lattice mesh = test::makeLattice(3, 3, 1.0);
    writeRun(dir.str(), 3, Compression::Lz4, mesh, true);
    // Leftovers of a killed run: a frame nobody lists and a temporary of each kind.
    for (const char* name :
         {"surface_000007.vtp", "components_000007.vtp", "surface_000003.vtp.Ab3dE9.tmp",
          "spectrum.csv.zZ09aa.tmp", "surface.pvd.tmp"}) {
        std::ofstream(dir.path() / name) << "left over\n";
    }
    fs::create_directory(dir.path() / "surface_000009.vtp.tmp.d"); // not a series name
    writeRun(dir.str(), 1, Compression::Lz4, mesh, true);
    std::vector<std::string> left;
    for (const auto& entry : fs::directory_iterator(dir.path())) {
        left.push_back(entry.path().filename().string());
    }
    std::sort(left.begin(), left.end());
    EXPECT_EQ(left, (std::vector<std::string>{
                        "components.csv", "components.pvd", "components_000000.vtp", "spectrum.csv",
                        "surface.pvd", "surface_000000.vtp", "surface_000009.vtp.tmp.d"}));

    // A symlink with a series name is neither followed nor removed, with or without force.
    const fs::path target = dir.path() / "surface_000009.vtp.tmp.d" / "precious";
    std::ofstream(target) << "precious\n";
    fs::create_symlink(target, dir.path() / "surface_000001.vtp");
    ExportOptions options;
    options.directory = dir.str();
    options.force = true;
    EXPECT_THROW(ExportWriter{options}, ForeignFile);
    EXPECT_TRUE(fs::is_symlink(dir.path() / "surface_000001.vtp"));
    EXPECT_EQ(test::readPvd(dir.path() / "surface.pvd").size(), 1U); // the series is untouched
    std::ifstream in(target);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "precious\n");
}

TEST(ExportWriter, CreatesMissingFoldersAndRejectsFiles) {
    test::ScratchDir dir;
    writeRun((dir.path() / "a" / "b").string(), 1, Compression::None, test::makeLattice(2, 2, 1.0));
    EXPECT_EQ(test::readPvd(dir.path() / "a" / "b" / "surface.pvd").size(), 1U);
    { std::ofstream(dir.path() / "file") << "x"; }
    ExportOptions options;
    options.directory = (dir.path() / "file").string();
    EXPECT_THROW(ExportWriter{options}, NotAFolder);
    options.directory = (dir.path() / "file" / "sub").string();
    EXPECT_THROW(ExportWriter{options}, WriteError);
}

// A file-size limit makes every write past it fail (EFBIG), like a full disk.
TEST(ExportWriter, AFullDiskLeavesAValidSeriesAndNoTemporaries) {
    test::ScratchDir dir;
    const test::Lattice mesh = test::makeLattice(10, 10, 1.0);
    // A frame file is about 10 kB; components.csv grows by about 400 bytes a frame and reaches the
    // limit after some 60 frames.
    ASSERT_EQ(exitStatusUnderFileSizeLimit(
                  24UL * 1024, [&] { writeRun(dir.str(), 100000, Compression::None, mesh); }),
              3);
    EXPECT_TRUE(test::temporaries(dir.path()).empty());
    const auto entries = test::readPvd(dir.path() / "surface.pvd");
    ASSERT_GT(entries.size(), 0U);
    for (const auto& [time, file] : entries) {
        auto data = readVtp(dir.path() / file);
        EXPECT_EQ(data->GetNumberOfPoints(), 100) << file;
    }
    // No frame file beyond the listed ones, and tables of whole frames only.
    EXPECT_FALSE(fs::exists(dir.path() / frameFileName("surface", entries.size())));
    const auto spectrum = test::readLines(dir.path() / "spectrum.csv");
    EXPECT_EQ((spectrum.size() - 1) % 3, 0U);
    EXPECT_GE((spectrum.size() - 1) / 3, entries.size());
}

// Two workers write frames 0 and 1 in either order; commits must come in frame order, and a
// refused commit removes that frame's files.
TEST(ExportWriter, FramesWrittenByWorkersAreListedInOrder) {
    test::ScratchDir dir;
    const test::Lattice mesh = test::makeLattice(5, 5, 1.0);
    ExportOptions options;
    options.directory = dir.str();
    options.compression = Compression::Lz4;
    ExportWriter writer(options);
    FrameFileWriter first(options.compression, options.compressionLevel);
    FrameFileWriter second(options.compression, options.compressionLevel);
    SurfacePolyData a;
    SurfacePolyData b;
    for (SurfacePolyData* surface : {&a, &b}) {
        surface->setMesh(mesh.restX, mesh.restZ, mesh.triangles);
    }
    FrameInfo infoA;
    FrameInfo infoB;
    infoA.time = 0.0;
    infoB.time = 0.5;
    test::fillOutput(a.output(), mesh, infoA.time);
    test::fillOutput(b.output(), mesh, infoB.time);
    a.update(infoA);
    b.update(infoB);
    writer.writeFrameFiles(second, 1, infoB, b, componentRows(infoB.time));
    writer.writeFrameFiles(first, 0, infoA, a, componentRows(infoA.time));
    EXPECT_THROW(writer.commitFrame(1, infoB, componentRows(infoB.time), spectrumRows(infoB.time)),
                 WriteError);
    EXPECT_FALSE(fs::exists(dir.path() / frameFileName("surface", 1)));
    writer.commitFrame(0, infoA, componentRows(infoA.time), spectrumRows(infoA.time));
    writer.writeFrameFiles(second, 1, infoB, b, componentRows(infoB.time));
    writer.commitFrame(1, infoB, componentRows(infoB.time), spectrumRows(infoB.time));
    writer.finish();
    const auto entries = test::readPvd(dir.path() / "surface.pvd");
    ASSERT_EQ(entries.size(), 2U);
    EXPECT_EQ(entries[1].first, 0.5);
    EXPECT_EQ(
        readVtp(dir.path() / entries[1].second)->GetFieldData()->GetArray("Time")->GetTuple1(0),
        0.5);
    EXPECT_EQ(test::readLines(dir.path() / "spectrum.csv").size(), 1U + 2U * 3U);
}

// Without table rows only the .pvd files grow (about 100 bytes a frame): the limit makes the index
// rewrite fail, on the syncer thread, after some 70 frames (a frame file is below 8 kB).
TEST(ExportWriter, AFailedIndexWriteKeepsTheLastIndexAndRemovesUnlistedFrames) {
    test::ScratchDir dir;
    const test::Lattice mesh = test::makeLattice(4, 4, 1.0);
    ASSERT_EQ(exitStatusUnderFileSizeLimit(
                  10UL * 1024,
                  [&] { writeRun(dir.str(), 100000, Compression::None, mesh, false, false); }),
              3);
    EXPECT_TRUE(test::temporaries(dir.path()).empty());
    const auto entries = test::readPvd(dir.path() / "surface.pvd");
    // The index trails the frames by however many the sync thread has not committed yet, and a
    // busy machine can let many pile up before the one index write that fails: only "at least
    // one complete frame is listed" is certain.
    ASSERT_GE(entries.size(), 1U);
    EXPECT_EQ(test::readPvd(dir.path() / "components.pvd").size(), entries.size());
    for (const auto& [time, file] : entries) {
        ASSERT_TRUE(fs::exists(dir.path() / file)) << file;
    }
    EXPECT_FALSE(fs::exists(dir.path() / frameFileName("surface", entries.size())));
    EXPECT_FALSE(fs::exists(dir.path() / frameFileName("components", entries.size())));
}

} // namespace
} // namespace seastate::vis
