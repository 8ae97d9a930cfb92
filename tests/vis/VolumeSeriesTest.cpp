// The kinematics volume series: frames read back with VTK's vtkXMLStructuredGridReader and
// compared with core, the .pvd lists each frame with its time, inline binary (no appended data),
// and the folder safety of the surface export.
#include "ExportTestUtil.h"

#include <seastate/core/evaluation/KinematicsVolume.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/vis/export/ExportWriter.h>
#include <seastate/vis/export/VolumeSeries.h>

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLStructuredGridReader.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

namespace seastate::vis {
namespace {

namespace fs = std::filesystem;
using test::readLines;
using test::readPvd;
using test::ScratchDir;

core::Kinematics theSea() {
    core::SeaParams p;
    p.windSpeed = 9.0;
    p.directions = 6;
    p.depth = 25.0;
    core::KinematicsParams k;
    k.depth = 25.0;
    return core::Kinematics(core::buildComponents(p).components, k);
}

core::VolumeGrid theGrid() {
    core::VolumeGrid g;
    g.x0 = -20.0;
    g.z0 = -10.0;
    g.lengthX = 60.0;
    g.lengthZ = 40.0;
    g.depth = 25.0;
    g.cellsX = 6;
    g.cellsY = 4;
    g.cellsZ = 5;
    return g;
}

/// |a - b| within float rounding of the larger magnitude (values are stored as Float32).
void expectFloatClose(double stored, double exact, const char* what) {
    const double tolerance = 2.0 * std::numeric_limits<float>::epsilon() *
                             std::max({std::abs(exact), std::abs(stored), 1e-30});
    EXPECT_NEAR(stored, exact, tolerance) << what;
}

} // namespace

TEST(VolumeSeries, FramesReadBackWithVtkEqualCore) {
    ScratchDir scratch;
    const std::string out = (scratch.path() / "volume").string();
    const core::Kinematics sea = theSea();
    const core::VolumeGrid grid = theGrid();
    const std::vector<double> times{0.0, 0.5, 1.0};
    for (const Compression compression : {Compression::Lz4, Compression::Zlib, Compression::None}) {
        VolumeSeriesOptions o;
        o.directory = out;
        o.compression = compression;
        o.force = true;
        o.durable = false;
        VolumeSeriesWriter writer(o);
        for (const double t : times) {
            writer.writeFrame(t, core::sampleVolume(sea, grid, t));
        }
        const auto entries = readPvd(fs::path(out) / "volume.pvd");
        ASSERT_EQ(entries.size(), times.size());
        for (std::size_t f = 0; f < times.size(); ++f) {
            EXPECT_EQ(entries[f].first, times[f]);
            EXPECT_EQ(entries[f].second, volumeFrameName(f));
            const fs::path file = fs::path(out) / entries[f].second;
            // Inline binary: ParaView 5.11 on Debian 12 cannot read appended data.
            std::ifstream in(file);
            const std::string text((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
            EXPECT_EQ(text.find("AppendedData"), std::string::npos);
            EXPECT_NE(text.find("format=\"binary\""), std::string::npos);
            vtkNew<vtkXMLStructuredGridReader> reader;
            reader->SetFileName(file.string().c_str());
            reader->Update();
            ASSERT_EQ(reader->GetErrorCode(), 0UL) << file;
            vtkStructuredGrid* data = reader->GetOutput();
            int dims[3];
            data->GetDimensions(dims);
            EXPECT_EQ(dims[0], 7);
            EXPECT_EQ(dims[1], 5);
            EXPECT_EQ(dims[2], 6);
            const core::VolumeFrame expected = core::sampleVolume(sea, grid, times[f]);
            ASSERT_EQ(data->GetNumberOfPoints(), 210);
            vtkDataArray* velocity = data->GetPointData()->GetArray("Velocity");
            vtkDataArray* acceleration = data->GetPointData()->GetArray("Acceleration");
            vtkDataArray* pressure = data->GetPointData()->GetArray("DynamicPressure");
            ASSERT_NE(velocity, nullptr);
            ASSERT_NE(acceleration, nullptr);
            ASSERT_NE(pressure, nullptr);
            EXPECT_EQ(velocity->GetNumberOfComponents(), 3);
            EXPECT_DOUBLE_EQ(data->GetFieldData()->GetArray("TimeValue")->GetTuple1(0), times[f]);
            EXPECT_DOUBLE_EQ(data->GetFieldData()->GetArray("Time")->GetTuple1(0), times[f]);
            for (vtkIdType p = 0; p < data->GetNumberOfPoints(); ++p) {
                double point[3];
                data->GetPoint(p, point);
                const auto i = static_cast<std::size_t>(p);
                for (int c = 0; c < 3; ++c) {
                    expectFloatClose(point[c], expected.positions[3 * i + c], "position");
                    expectFloatClose(velocity->GetComponent(p, c), expected.velocity[3 * i + c],
                                     "velocity");
                    expectFloatClose(acceleration->GetComponent(p, c),
                                     expected.acceleration[3 * i + c], "acceleration");
                }
                expectFloatClose(pressure->GetTuple1(p), expected.pressure[i], "pressure");
                // And core's values are the kinematics at the stored point (x fastest, then y).
                const core::KinematicsSample s =
                    sea.atPoint(expected.positions[3 * i], expected.positions[3 * i + 1],
                                expected.positions[3 * i + 2], times[f]);
                EXPECT_EQ(s.velocity[1], expected.velocity[3 * i + 1]);
            }
            // The top layer is the surface: point (i, 4, k) at the elevation of column (i, k).
            double top[3];
            data->GetPoint(4 * 7 + 3, top); // i = 3, j = 4, k = 0
            expectFloatClose(top[1], expected.elevation[3], "top");
        }
    }
}

TEST(VolumeSeries, KeepsTheFolderSafetyOfTheSurfaceExport) {
    ScratchDir scratch;
    const fs::path out = scratch.path() / "series";
    fs::create_directories(out);
    std::ofstream(out / "notes.txt") << "mine\n";
    VolumeSeriesOptions o;
    o.directory = out.string();
    o.durable = false;
    EXPECT_THROW(checkVolumeFolder(o), DirectoryNotEmpty);
    EXPECT_THROW(VolumeSeriesWriter{o}, DirectoryNotEmpty);
    o.force = true;
    {
        VolumeSeriesWriter writer(o);
        writer.writeFrame(0.0, core::sampleVolume(theSea(), theGrid(), 0.0));
        writer.writeFrame(1.0, core::sampleVolume(theSea(), theGrid(), 1.0));
    }
    // A later forced run removes the earlier frames, never somebody else's file.
    {
        VolumeSeriesWriter writer(o);
        writer.writeFrame(0.0, core::sampleVolume(theSea(), theGrid(), 0.0));
    }
    EXPECT_TRUE(fs::exists(out / "notes.txt"));
    EXPECT_TRUE(fs::exists(out / volumeFrameName(0)));
    EXPECT_FALSE(fs::exists(out / volumeFrameName(1)));
    EXPECT_EQ(readPvd(out / "volume.pvd").size(), 1U);
    // An entry with a series name that is not a regular file is neither followed nor removed.
    fs::create_directory_symlink(scratch.path(), out / volumeFrameName(5));
    EXPECT_THROW(checkVolumeFolder(o), ForeignFile);
    EXPECT_THROW(VolumeSeriesWriter{o}, ForeignFile);
    EXPECT_TRUE(fs::is_symlink(out / volumeFrameName(5)));
    // A file where the folder should be.
    o.directory = (out / "notes.txt").string();
    EXPECT_THROW(checkVolumeFolder(o), NotAFolder);
    EXPECT_THROW(VolumeSeriesWriter{o}, NotAFolder);
    EXPECT_EQ(readLines(out / "notes.txt").size(), 1U);
}

} // namespace seastate::vis
