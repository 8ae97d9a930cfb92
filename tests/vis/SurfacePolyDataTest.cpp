// Tests that SurfacePolyData carries the evaluator's values in the documented arrays, updates
// them in place and reallocates only when the grid changes size.
#include "TestMesh.h"

#include <seastate/vis/datasets/SurfacePolyData.h>

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <cmath>

namespace seastate::vis {
namespace {

FrameInfo sampleInfo(double t) {
    FrameInfo info;
    info.time = t;
    info.windSpeed = 10.0;
    info.windDirectionDeg = 30.0;
    info.seaStateClass = 4;
    info.hsNow = 2.1;
    info.hsTarget = 2.2;
    info.seed = 0xFFFFFFFFFFFFFFFFULL; // the largest seed must survive as uint64
    info.componentCount = 320;
    info.version = "9.9.9";
    return info;
}

TEST(SurfacePolyData, ArraysHoldTheEvaluatorValues) {
    const test::Lattice mesh = test::makeLattice(5, 4, 2.0);
    SurfacePolyData surface;
    surface.setMesh(mesh.restX, mesh.restZ, mesh.triangles);
    ASSERT_EQ(surface.vertexCount(), 20U);
    test::fillOutput(surface.output(), mesh, 1.5);
    surface.update(sampleInfo(1.5));

    vtkPolyData* data = surface.polyData();
    ASSERT_EQ(data->GetNumberOfPoints(), 20);
    ASSERT_EQ(data->GetNumberOfPolys(), 24);
    vtkPointData* pd = data->GetPointData();
    for (const char* name : {"Displacement", "Height", "HorizontalDisplacement", "Jacobian",
                             "Normals", "RestPosition"}) {
        ASSERT_NE(pd->GetArray(name), nullptr) << name;
    }
    EXPECT_EQ(pd->GetNormals(), pd->GetArray("Normals"));
    const core::SurfaceOutput& out = surface.output();
    for (vtkIdType i = 0; i < 20; ++i) {
        const auto u = static_cast<std::size_t>(i);
        double p[3];
        data->GetPoint(i, p);
        // Points are float: rest + dx rounds once, to half an ulp of |x| <= 8.3 m (about 5e-7 m).
        EXPECT_NEAR(p[0], mesh.restX[u] + out.dx[u], 1e-6);
        EXPECT_EQ(p[1], static_cast<double>(out.dy[u]));
        EXPECT_NEAR(p[2], mesh.restZ[u] + out.dz[u], 1e-6);
        EXPECT_EQ(pd->GetArray("Height")->GetTuple1(i), static_cast<double>(out.dy[u]));
        EXPECT_EQ(pd->GetArray("Jacobian")->GetTuple1(i), static_cast<double>(out.jacobian[u]));
        const double* d = pd->GetArray("Displacement")->GetTuple3(i);
        EXPECT_EQ(d[0], static_cast<double>(out.dx[u]));
        EXPECT_EQ(d[1], static_cast<double>(out.dy[u]));
        EXPECT_EQ(d[2], static_cast<double>(out.dz[u]));
        // One float rounding of a sqrt: relative 2^-24 of a value below 0.4 m.
        EXPECT_NEAR(pd->GetArray("HorizontalDisplacement")->GetTuple1(i),
                    std::hypot(out.dx[u], out.dz[u]), 1e-7);
        const double* n = pd->GetArray("Normals")->GetTuple3(i);
        EXPECT_EQ(n[0], static_cast<double>(out.nx[u]));
        EXPECT_EQ(n[2], static_cast<double>(out.nz[u]));
        const double* r = pd->GetArray("RestPosition")->GetTuple3(i);
        EXPECT_EQ(r[0], mesh.restX[u]); // lattice values are exact in float
        EXPECT_EQ(r[1], 0.0);
        EXPECT_EQ(r[2], mesh.restZ[u]);
    }
    vtkFieldData* fd = data->GetFieldData();
    EXPECT_EQ(fd->GetArray("Time")->GetTuple1(0), 1.5);
    EXPECT_EQ(fd->GetArray("WindSpeed")->GetTuple1(0), 10.0);
    EXPECT_EQ(fd->GetArray("WindDirection")->GetTuple1(0), 30.0);
    EXPECT_EQ(fd->GetArray("SeaStateClass")->GetTuple1(0), 4.0);
    EXPECT_EQ(fd->GetArray("HsNow")->GetTuple1(0), 2.1);
    EXPECT_EQ(fd->GetArray("HsTarget")->GetTuple1(0), 2.2);
    EXPECT_EQ(fd->GetArray("ComponentCount")->GetTuple1(0), 320.0);
    auto* seed = fd->GetArray("Seed");
    ASSERT_NE(seed, nullptr);
    EXPECT_EQ(seed->GetDataType(), VTK_TYPE_UINT64);
    auto* version = vtkStringArray::SafeDownCast(fd->GetAbstractArray("SeaStateVersion"));
    ASSERT_NE(version, nullptr);
    EXPECT_EQ(version->GetValue(0), "9.9.9");
}

TEST(SurfacePolyData, UpdatesInPlaceAndMarksModified) {
    const test::Lattice mesh = test::makeLattice(6, 6, 1.0);
    SurfacePolyData surface;
    surface.setMesh(mesh.restX, mesh.restZ, mesh.triangles);
    test::fillOutput(surface.output(), mesh, 0.0);
    surface.update(sampleInfo(0.0));
    vtkPolyData* data = surface.polyData();
    double range[2];
    data->GetFieldData()->GetArray("Time")->GetRange(range, 0); // cached, as a writer does
    const void* points = data->GetPoints()->GetVoidPointer(0);
    const void* height = data->GetPointData()->GetArray("Height")->GetVoidPointer(0);
    const vtkMTimeType before = data->GetMTime();

    test::fillOutput(surface.output(), mesh, 2.0);
    surface.update(sampleInfo(2.0));
    EXPECT_GT(data->GetMTime(), before);
    EXPECT_EQ(data->GetPoints()->GetVoidPointer(0), points);
    EXPECT_EQ(data->GetPointData()->GetArray("Height")->GetVoidPointer(0), height);
    EXPECT_EQ(data->GetFieldData()->GetArray("Time")->GetTuple1(0), 2.0);
    // The ranges the XML writer prints (RangeMin, RangeMax) follow every field's new value.
    for (int i = 0; i < data->GetFieldData()->GetNumberOfArrays(); ++i) {
        vtkDataArray* field = data->GetFieldData()->GetArray(i);
        if (field != nullptr) {
            field->GetRange(range, 0);
            EXPECT_EQ(range[0], field->GetTuple1(0)) << field->GetName();
        }
    }
    data->GetFieldData()->GetArray("Time")->GetRange(range, 0);
    EXPECT_EQ(range[1], 2.0);

    // The same size of grid at another place keeps the buffers; only rest positions change.
    test::Lattice moved = mesh;
    for (double& x : moved.restX) {
        x += 64.0;
    }
    surface.setMesh(moved.restX, moved.restZ, moved.triangles);
    EXPECT_EQ(surface.output().dy, static_cast<float*>(const_cast<void*>(height)));
    EXPECT_EQ(data->GetPointData()->GetArray("RestPosition")->GetTuple3(0)[0], 64.0);
}

TEST(SurfacePolyData, OnlySelectedArraysAreWrittenAndEvaluated) {
    const test::Lattice mesh = test::makeLattice(3, 3, 1.0);
    SurfacePolyData surface(kArrayHeight);
    surface.setMesh(mesh.restX, mesh.restZ, mesh.triangles);
    EXPECT_EQ(surface.evaluatorFields(), unsigned{core::kDisplacement});
    EXPECT_EQ(surface.output().nx, nullptr);
    EXPECT_EQ(surface.output().jacobian, nullptr);
    test::fillOutput(surface.output(), mesh, 0.5);
    surface.update(sampleInfo(0.5));
    vtkPointData* pd = surface.polyData()->GetPointData();
    EXPECT_EQ(pd->GetNumberOfArrays(), 1);
    EXPECT_NE(pd->GetArray("Height"), nullptr);
    EXPECT_EQ(pd->GetNormals(), nullptr);
    // Points still move: they need the displacement whatever the arrays.
    EXPECT_NEAR(surface.polyData()->GetPoint(4)[0], 1.0 + surface.output().dx[4], 1e-6);
}

TEST(SurfacePolyData, RejectsInconsistentMeshes) {
    SurfacePolyData surface;
    EXPECT_THROW(surface.setMesh({0.0, 1.0}, {0.0}, {}), std::invalid_argument);
    EXPECT_THROW(surface.setMesh({0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}, {0, 1}), std::invalid_argument);
    EXPECT_THROW(surface.setMesh({0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}, {0, 1, 3}),
                 std::invalid_argument);
    EXPECT_THROW(SurfacePolyData(1U << 10U), std::invalid_argument);
}

TEST(SurfacePolyData, DepthFieldsOnlyOnFiniteDepth) {
    const test::Lattice mesh = test::makeLattice(6, 6, 1.0);
    SurfacePolyData surface;
    surface.setMesh(mesh.restX, mesh.restZ, mesh.triangles);
    test::fillOutput(surface.output(), mesh, 0.0);
    surface.update(sampleInfo(0.0));
    vtkFieldData* fd = surface.polyData()->GetFieldData();
    EXPECT_EQ(fd->GetArray("DepthLimited"), nullptr); // deep water: the fields as before
    FrameInfo info = sampleInfo(1.0);
    info.finiteDepth = true;
    info.depthLimited = true;
    info.hsOverDepth = 0.53;
    surface.update(info);
    ASSERT_NE(fd->GetArray("DepthLimited"), nullptr);
    EXPECT_EQ(fd->GetArray("DepthLimited")->GetTuple1(0), 1.0);
    EXPECT_EQ(fd->GetArray("HsOverDepth")->GetTuple1(0), 0.53);
    info.depthLimited = false;
    surface.update(info);
    EXPECT_EQ(fd->GetArray("DepthLimited")->GetTuple1(0), 0.0);
}

} // namespace
} // namespace seastate::vis
