// Builds and updates the surface vtkPolyData in place from the evaluator's float buffers.
#include <seastate/vis/datasets/SurfacePolyData.h>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeUInt64Array.h>

#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>

namespace seastate::vis {

struct SurfacePolyData::Impl {
    vtkNew<vtkPolyData> polyData;
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> triangles;
    vtkNew<vtkTypeInt32Array> offsets;
    vtkNew<vtkTypeInt32Array> connectivity;
    std::vector<std::uint32_t> triangleIndices; // last topology, to skip rebuilding it

    vtkNew<vtkFloatArray> displacement, height, horizontal, jacobian, normals, rest;

    vtkNew<vtkDoubleArray> time, timeValue, windSpeed, windDirection, hsNow, hsTarget;
    vtkNew<vtkIntArray> seaStateClass, componentCount, depthLimited;
    vtkNew<vtkDoubleArray> hsOverDepth;
    vtkNew<vtkDoubleArray> gridSpacing, gridSpacingTime;
    vtkNew<vtkTypeUInt64Array> seed;
    vtkNew<vtkStringArray> version;
};

namespace {

/// VTK reports a failed allocation only in its log and keeps the array's old size; writing the
/// new size through its pointer would then crash. Make it the out-of-memory error it is.
void requireTuples(vtkDataArray* array, vtkIdType count) {
    if (array->GetNumberOfTuples() != count) {
        throw std::bad_alloc();
    }
}

void nameVector(vtkFloatArray* array, const char* name) {
    array->SetName(name);
    array->SetNumberOfComponents(3);
}

template <typename Array>
void addField(vtkFieldData* fields, Array* array, const char* name) {
    array->SetName(name);
    array->SetNumberOfValues(1);
    fields->AddArray(array);
}

} // namespace

SurfacePolyData::SurfacePolyData(unsigned arrays)
    : m_impl(std::make_unique<Impl>()), m_arrays(arrays) {
    if ((arrays & ~static_cast<unsigned>(kAllSurfaceArrays)) != 0U) {
        throw std::invalid_argument("SurfacePolyData: arrays has unknown flags (" +
                                    std::to_string(arrays) + ")");
    }
    Impl& d = *m_impl;
    d.points->SetDataTypeToFloat();
    d.polyData->SetPoints(d.points);
    d.triangles->Use32BitStorage();
    d.polyData->SetPolys(d.triangles);

    nameVector(d.displacement, "Displacement");
    d.height->SetName("Height");
    d.horizontal->SetName("HorizontalDisplacement");
    d.jacobian->SetName("Jacobian");
    nameVector(d.normals, "Normals");
    nameVector(d.rest, "RestPosition");
    vtkPointData* pointData = d.polyData->GetPointData();
    if ((arrays & kArrayDisplacement) != 0U) {
        pointData->AddArray(d.displacement);
    }
    if ((arrays & kArrayHeight) != 0U) {
        pointData->AddArray(d.height);
        pointData->SetActiveScalars("Height");
    }
    if ((arrays & kArrayHorizontalDisplacement) != 0U) {
        pointData->AddArray(d.horizontal);
    }
    if ((arrays & kArrayJacobian) != 0U) {
        pointData->AddArray(d.jacobian);
    }
    if ((arrays & kArrayNormals) != 0U) {
        pointData->SetNormals(d.normals);
    }
    if ((arrays & kArrayRestPosition) != 0U) {
        pointData->AddArray(d.rest);
    }

    vtkFieldData* fields = d.polyData->GetFieldData();
    addField(fields, d.time.Get(), "Time");
    addField(fields, d.timeValue.Get(), "TimeValue"); // VTK's readers take this as the time step
    addField(fields, d.windSpeed.Get(), "WindSpeed");
    addField(fields, d.windDirection.Get(), "WindDirection");
    addField(fields, d.seaStateClass.Get(), "SeaStateClass");
    addField(fields, d.hsNow.Get(), "HsNow");
    addField(fields, d.hsTarget.Get(), "HsTarget");
    addField(fields, d.seed.Get(), "Seed");
    addField(fields, d.componentCount.Get(), "ComponentCount");
    addField(fields, d.version.Get(), "SeaStateVersion");
    d.version->SetValue(0, SEASTATE_VERSION);
}

SurfacePolyData::~SurfacePolyData() = default;

vtkPolyData* SurfacePolyData::polyData() const {
    return m_impl->polyData;
}

unsigned SurfacePolyData::evaluatorFields() const {
    return evaluatorFieldsFor(m_arrays);
}

void SurfacePolyData::setGrid(const core::ViewGrid& grid) {
    setMesh(grid.restX(), grid.restZ(), grid.triangles());
}

void SurfacePolyData::setMesh(const std::vector<double>& restX, const std::vector<double>& restZ,
                              const std::vector<std::uint32_t>& triangles) {
    const std::size_t n = restX.size();
    if (restZ.size() != n) {
        throw std::invalid_argument("SurfacePolyData::setMesh: restX and restZ differ in size (" +
                                    std::to_string(n) + " vs " + std::to_string(restZ.size()) +
                                    ")");
    }
    if (triangles.size() % 3 != 0) {
        throw std::invalid_argument("SurfacePolyData::setMesh: triangles must hold 3 indices each");
    }
    if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) ||
        triangles.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
        throw std::invalid_argument(
            "SurfacePolyData::setMesh: more than 2^31 - 1 vertices or indices");
    }
    for (const std::uint32_t index : triangles) {
        if (index >= n) {
            throw std::invalid_argument("SurfacePolyData::setMesh: triangle index " +
                                        std::to_string(index) + " is not below the vertex count " +
                                        std::to_string(n));
        }
    }
    Impl& d = *m_impl;
    const auto count = static_cast<vtkIdType>(n);
    const bool resized = n != m_vertexCount || m_dx.empty();
    if (resized) {
        m_vertexCount = n;
        const unsigned fields = evaluatorFields();
        const bool normals = (fields & core::kNormals) != 0U;
        const bool jacobian = (fields & core::kJacobian) != 0U;
        m_dx.assign(n, 0.0F);
        m_dy.assign(n, 0.0F);
        m_dz.assign(n, 0.0F);
        m_nx.assign(normals ? n : 0, 0.0F);
        m_ny.assign(normals ? n : 0, 0.0F);
        m_nz.assign(normals ? n : 0, 0.0F);
        m_jacobian.assign(jacobian ? n : 0, 1.0F);
        m_output = core::SurfaceOutput{m_dx.data(),
                                       m_dy.data(),
                                       m_dz.data(),
                                       normals ? m_nx.data() : nullptr,
                                       normals ? m_ny.data() : nullptr,
                                       normals ? m_nz.data() : nullptr,
                                       jacobian ? m_jacobian.data() : nullptr};
        d.points->SetNumberOfPoints(count);
        d.displacement->SetNumberOfTuples(count);
        d.horizontal->SetNumberOfTuples(count);
        d.normals->SetNumberOfTuples(count);
        d.rest->SetNumberOfTuples(count);
        // Height and Jacobian are the evaluator's own buffers: no copy per frame.
        d.height->SetArray(m_dy.data(), count, 1);
        if (jacobian) {
            d.jacobian->SetArray(m_jacobian.data(), count, 1);
        } else {
            d.jacobian->SetNumberOfTuples(count);
        }
        for (vtkDataArray* array :
             {d.points->GetData(), static_cast<vtkDataArray*>(d.displacement),
              static_cast<vtkDataArray*>(d.horizontal), static_cast<vtkDataArray*>(d.normals),
              static_cast<vtkDataArray*>(d.rest), static_cast<vtkDataArray*>(d.jacobian)}) {
            requireTuples(array, count);
        }
    }
    float* rest = d.rest->GetPointer(0);
    auto* points = static_cast<float*>(d.points->GetVoidPointer(0));
    for (std::size_t i = 0; i < n; ++i) {
        rest[3 * i] = static_cast<float>(restX[i]);
        rest[3 * i + 1] = 0.0F;
        rest[3 * i + 2] = static_cast<float>(restZ[i]);
        points[3 * i] = rest[3 * i];
        points[3 * i + 1] = 0.0F;
        points[3 * i + 2] = rest[3 * i + 2];
    }
    d.rest->Modified();
    d.points->Modified();

    if (resized || triangles != d.triangleIndices) {
        d.triangleIndices = triangles;
        const auto triangleCount = static_cast<vtkIdType>(triangles.size() / 3);
        d.offsets->SetNumberOfValues(triangleCount + 1);
        d.connectivity->SetNumberOfValues(static_cast<vtkIdType>(triangles.size()));
        requireTuples(d.offsets, triangleCount + 1);
        requireTuples(d.connectivity, static_cast<vtkIdType>(triangles.size()));
        for (vtkIdType c = 0; c <= triangleCount; ++c) {
            d.offsets->SetValue(c, static_cast<std::int32_t>(3 * c));
        }
        for (std::size_t i = 0; i < triangles.size(); ++i) {
            d.connectivity->SetValue(static_cast<vtkIdType>(i),
                                     static_cast<std::int32_t>(triangles[i]));
        }
        d.triangles->SetData(d.offsets, d.connectivity);
        d.triangles->Modified();
    }
    d.polyData->Modified();
}

void SurfacePolyData::update(const FrameInfo& info) {
    Impl& d = *m_impl;
    const std::size_t n = m_vertexCount;
    const float* rest = d.rest->GetPointer(0);
    auto* points = static_cast<float*>(d.points->GetVoidPointer(0));
    float* displacement = d.displacement->GetPointer(0);
    float* horizontal = d.horizontal->GetPointer(0);
    for (std::size_t i = 0; i < n; ++i) {
        points[3 * i] = rest[3 * i] + m_dx[i];
        points[3 * i + 1] = m_dy[i];
        points[3 * i + 2] = rest[3 * i + 2] + m_dz[i];
        displacement[3 * i] = m_dx[i];
        displacement[3 * i + 1] = m_dy[i];
        displacement[3 * i + 2] = m_dz[i];
        horizontal[i] = std::sqrt(m_dx[i] * m_dx[i] + m_dz[i] * m_dz[i]);
    }
    if (!m_nx.empty()) {
        float* normals = d.normals->GetPointer(0);
        for (std::size_t i = 0; i < n; ++i) {
            normals[3 * i] = m_nx[i];
            normals[3 * i + 1] = m_ny[i];
            normals[3 * i + 2] = m_nz[i];
        }
    }
    d.points->GetData()->Modified();
    for (vtkFloatArray* array : {d.displacement.Get(), d.height.Get(), d.horizontal.Get(),
                                 d.jacobian.Get(), d.normals.Get()}) {
        array->Modified();
    }
    d.time->SetValue(0, info.time);
    d.timeValue->SetValue(0, info.time);
    d.windSpeed->SetValue(0, info.windSpeed);
    d.windDirection->SetValue(0, info.windDirectionDeg);
    d.seaStateClass->SetValue(0, info.seaStateClass);
    d.hsNow->SetValue(0, info.hsNow);
    d.hsTarget->SetValue(0, info.hsTarget);
    d.seed->SetValue(0, info.seed);
    d.componentCount->SetValue(0, info.componentCount);
    if (info.finiteDepth) {
        // Only on finite depth, so deep-water exports keep their field data as before.
        if (d.polyData->GetFieldData()->GetArray("DepthLimited") == nullptr) {
            addField(d.polyData->GetFieldData(), d.depthLimited.Get(), "DepthLimited");
            addField(d.polyData->GetFieldData(), d.hsOverDepth.Get(), "HsOverDepth");
        }
        d.depthLimited->SetValue(0, info.depthLimited ? 1 : 0);
        d.hsOverDepth->SetValue(0, info.hsOverDepth);
    }
    if (info.gridSpacing > 0.0) {
        if (d.polyData->GetFieldData()->GetArray("GridSpacing") == nullptr) {
            addField(d.polyData->GetFieldData(), d.gridSpacing.Get(), "GridSpacing");
            addField(d.polyData->GetFieldData(), d.gridSpacingTime.Get(), "GridSpacingTime");
        }
        d.gridSpacing->SetValue(0, info.gridSpacing);
        d.gridSpacingTime->SetValue(0, info.gridSpacingTime);
    }
    d.version->SetValue(0, info.version.empty() ? std::string(SEASTATE_VERSION) : info.version);
    // SetValue leaves an array's time stamp, and so the range cached for it (which the XML writer
    // prints as RangeMin and RangeMax), as it was.
    vtkFieldData* fields = d.polyData->GetFieldData();
    for (int i = 0; i < fields->GetNumberOfArrays(); ++i) {
        fields->GetAbstractArray(i)->Modified();
    }
    d.polyData->GetFieldData()->Modified();
    d.points->Modified();
    d.polyData->Modified();
}

const float* SurfacePolyData::restPositions() const {
    return m_impl->rest->GetPointer(0);
}

} // namespace seastate::vis
