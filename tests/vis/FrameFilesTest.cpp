// Tests the pieces of a parallel export: frames whose files another writer (FrameFilesWriter)
// wrote are listed byte for byte as if the export had written them, a source's StopExport ends
// the export like a stop request, and a surface cut into row pieces covers every triangle once,
// with the pieces sharing only their edge vertices, in a .pvtp that VTK reads back whole.
#include "ExportTestUtil.h"
#include "TestMesh.h"
#include "datasets/SurfacePieces.h"

#include <seastate/vis/export/FrameFiles.h>
#include <seastate/vis/export/ParallelExport.h>

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkXMLPPolyDataReader.h>

#include <fstream>
#include <iterator>
#include <map>
#include <set>

namespace seastate::vis {
namespace {

namespace fs = std::filesystem;

/// Frame `index` of a 9 x 9 lattice at t = 0.25 index into `frame`.
void fillFrame(const test::Lattice& mesh, long long index, ExportFrame& frame) {
    frame.surface.setMesh(mesh.restX, mesh.restZ, mesh.triangles);
    frame.info = FrameInfo{};
    frame.info.time = 0.25 * static_cast<double>(index);
    test::fillOutput(frame.surface.output(), mesh, frame.info.time);
    frame.surface.update(frame.info);
    frame.components.assign(1, ComponentRow{index, 0.5, 0.0, 0.02, 0.0, 0.1, 0.1});
    frame.spectrum.assign(1, SpectrumRow{0.5, 1.0, 0.9});
}

std::string bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

ExportOptions options(const test::ScratchDir& dir) {
    ExportOptions o;
    o.directory = dir.str();
    o.compression = Compression::Lz4;
    return o;
}

TEST(FrameFilesWriter, ExternalFramesAreListedAsIfWrittenByTheExport) {
    const test::Lattice mesh = test::makeLattice(9, 9, 1.0);
    test::ScratchDir whole;
    {
        ParallelExport exporter(options(whole), kAllSurfaceArrays, 2);
        ASSERT_TRUE(
            exporter.run(4, [&](long long i, ExportFrame& frame) { fillFrame(mesh, i, frame); })
                .failure.empty());
    }
    // Odd frames come from another writer; the export only lists them.
    test::ScratchDir shared;
    ParallelExport exporter(options(shared), kAllSurfaceArrays, 2);
    FrameFilesWriter other(options(shared));
    ExportFrame scratch(kAllSurfaceArrays);
    const ExportResult result = exporter.run(4, [&](long long i, ExportFrame& frame) {
        if (i % 2 == 1) {
            fillFrame(mesh, i, scratch);
            other.write(static_cast<std::size_t>(i), scratch.info, scratch.surface,
                        scratch.components);
            other.sync(static_cast<std::size_t>(i));
        }
        fillFrame(mesh, i, frame);
        frame.external = i % 2 == 1;
    });
    ASSERT_TRUE(result.failure.empty()) << result.failure;
    EXPECT_EQ(result.frames, 4U);
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(whole.path())) {
        EXPECT_EQ(bytes(entry.path()), bytes(shared.path() / entry.path().filename()))
            << entry.path().filename();
        ++files;
    }
    EXPECT_EQ(files, 12U); // 2 indexes, 2 tables, 4 frames of 2 files
    EXPECT_TRUE(test::temporaries(shared.path()).empty());
    other.discard(3);
    EXPECT_FALSE(fs::exists(shared.path() / frameFileName("surface", 3)));
}

TEST(ParallelExport, ASourcesStopExportEndsItAsAStopRequest) {
    const test::Lattice mesh = test::makeLattice(9, 9, 1.0);
    test::ScratchDir dir;
    ParallelExport exporter(options(dir), kArrayHeight, 2);
    const ExportResult result = exporter.run(10, [&](long long i, ExportFrame& frame) {
        if (i == 3) {
            throw StopExport();
        }
        fillFrame(mesh, i, frame);
    });
    EXPECT_TRUE(result.failure.empty()) << result.failure;
    EXPECT_TRUE(result.stopped);
    EXPECT_EQ(result.frames, 3U);
    EXPECT_EQ(test::readPvd(dir.path() / "surface.pvd").size(), 3U);
    EXPECT_TRUE(test::temporaries(dir.path()).empty());
}

/// The triangles of a poly data as sets of rest positions (x, z), which identify vertices
/// across pieces.
std::multiset<std::vector<std::pair<double, double>>> restTriangles(vtkPolyData* data) {
    vtkDataArray* rest = data->GetPointData()->GetArray("RestPosition");
    std::multiset<std::vector<std::pair<double, double>>> triangles;
    vtkNew<vtkIdList> cell;
    for (vtkIdType t = 0; t < data->GetNumberOfPolys(); ++t) {
        data->GetPolys()->GetCellAtId(t, cell);
        std::vector<std::pair<double, double>> corners;
        for (vtkIdType k = 0; k < 3; ++k) {
            corners.emplace_back(rest->GetComponent(cell->GetId(k), 0),
                                 rest->GetComponent(cell->GetId(k), 2));
        }
        triangles.insert(corners);
    }
    return triangles;
}

TEST(SurfacePiece, RowPiecesCoverEveryTriangleOnceAndShareOnlyEdgeRows) {
    const test::Lattice mesh = test::makeLattice(9, 9, 1.0); // 8 x 8 cells, 128 triangles
    ExportFrame frame(kAllSurfaceArrays);
    fillFrame(mesh, 2, frame);
    vtkPolyData* whole = frame.surface.polyData();
    constexpr int kPieces = 3;
    std::multiset<std::vector<std::pair<double, double>>> covered;
    std::map<std::pair<double, double>, int> piecesOfVertex;
    for (int p = 0; p < kPieces; ++p) {
        detail::SurfacePiece piece(p, kPieces);
        vtkPolyData* data = piece.extract(frame.surface);
        const auto triangles = restTriangles(data);
        EXPECT_NEAR(static_cast<double>(triangles.size()), 128.0 / kPieces, 1.0);
        covered.insert(triangles.begin(), triangles.end());
        vtkDataArray* rest = data->GetPointData()->GetArray("RestPosition");
        vtkDataArray* height = data->GetPointData()->GetArray("Height");
        vtkDataArray* wholeRest = whole->GetPointData()->GetArray("RestPosition");
        for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
            const std::pair<double, double> at{rest->GetComponent(i, 0), rest->GetComponent(i, 2)};
            ++piecesOfVertex[at];
            // The same vertex of the whole surface: every value copied bit for bit.
            for (vtkIdType j = 0; j < whole->GetNumberOfPoints(); ++j) {
                if (wholeRest->GetComponent(j, 0) == at.first &&
                    wholeRest->GetComponent(j, 2) == at.second) {
                    EXPECT_EQ(height->GetTuple1(i),
                              whole->GetPointData()->GetArray("Height")->GetTuple1(j));
                    double a[3];
                    double b[3];
                    data->GetPoint(i, a);
                    whole->GetPoint(j, b);
                    EXPECT_EQ(std::vector<double>(a, a + 3), std::vector<double>(b, b + 3));
                }
            }
        }
    }
    EXPECT_EQ(covered, restTriangles(whole));
    EXPECT_EQ(piecesOfVertex.size(), 81U); // every vertex is in some piece
    std::set<double> sharedRows;
    for (const auto& [at, count] : piecesOfVertex) {
        EXPECT_LE(count, 2);
        if (count == 2) {
            sharedRows.insert(at.second);
        }
    }
    EXPECT_FALSE(sharedRows.empty());
    EXPECT_THROW(detail::SurfacePiece(3, 3), std::invalid_argument);
}

TEST(SurfacePiece, AParallelSeriesReadsBackAsTheWholeSurface) {
    const test::Lattice mesh = test::makeLattice(9, 9, 1.0);
    test::ScratchDir dir;
    ExportOptions o = options(dir);
    o.surfacePieces = 2;
    ParallelExport exporter(o, kAllSurfaceArrays, 1);
    FrameFilesWriter other(o, 1);
    EXPECT_THROW(FrameFilesWriter(o, 0), std::invalid_argument); // piece 0 is the export's
    ExportFrame scratch(kAllSurfaceArrays);
    const ExportResult result = exporter.run(2, [&](long long i, ExportFrame& frame) {
        fillFrame(mesh, i, scratch);
        other.write(static_cast<std::size_t>(i), scratch.info, scratch.surface, scratch.components);
        fillFrame(mesh, i, frame);
    });
    ASSERT_TRUE(result.failure.empty()) << result.failure;
    const auto entries = test::readPvd(dir.path() / "surface.pvd");
    ASSERT_EQ(entries.size(), 2U);
    EXPECT_EQ(entries[1].second, "surface_000001.pvtp");
    vtkNew<vtkXMLPPolyDataReader> reader;
    reader->SetFileName((dir.path() / entries[1].second).c_str());
    reader->Update();
    EXPECT_EQ(reader->GetNumberOfPieces(), 2);
    ExportFrame reference(kAllSurfaceArrays);
    fillFrame(mesh, 1, reference);
    EXPECT_EQ(restTriangles(reader->GetOutput()), restTriangles(reference.surface.polyData()));
    EXPECT_TRUE(fs::exists(dir.path() / "surface_000001_0.vtp"));
    EXPECT_TRUE(fs::exists(dir.path() / "surface_000001_1.vtp"));
    EXPECT_TRUE(test::temporaries(dir.path()).empty());
}

} // namespace
} // namespace seastate::vis
