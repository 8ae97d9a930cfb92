// Fills the component vertices and their arrays for one frame.
#include "datasets/ComponentPoints.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>

namespace seastate::vis::detail {
namespace {

constexpr const char* kArrayNames[] = {"Amplitude", "TargetAmplitude", "Frequency", "Direction"};

} // namespace

ComponentPoints::ComponentPoints() {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    m_polyData->SetPoints(points);
    vtkNew<vtkCellArray> vertices;
    vertices->Use32BitStorage();
    m_polyData->SetVerts(vertices);
    for (const char* name : kArrayNames) {
        vtkNew<vtkDoubleArray> array;
        array->SetName(name);
        m_polyData->GetPointData()->AddArray(array);
    }
    vtkNew<vtkTypeInt64Array> id;
    id->SetName("Id");
    m_polyData->GetPointData()->AddArray(id);
    m_polyData->GetPointData()->SetActiveScalars("Amplitude");
    for (const char* name : {"Time", "TimeValue"}) {
        vtkNew<vtkDoubleArray> time;
        time->SetName(name);
        time->SetNumberOfValues(1);
        m_polyData->GetFieldData()->AddArray(time);
    }
}

void ComponentPoints::update(double time, const std::vector<ComponentRow>& rows) {
    const auto n = static_cast<vtkIdType>(rows.size());
    vtkPoints* points = m_polyData->GetPoints();
    points->SetNumberOfPoints(n);
    vtkPointData* pointData = m_polyData->GetPointData();
    auto* amplitude = vtkDoubleArray::SafeDownCast(pointData->GetArray("Amplitude"));
    auto* target = vtkDoubleArray::SafeDownCast(pointData->GetArray("TargetAmplitude"));
    auto* frequency = vtkDoubleArray::SafeDownCast(pointData->GetArray("Frequency"));
    auto* direction = vtkDoubleArray::SafeDownCast(pointData->GetArray("Direction"));
    auto* id = vtkTypeInt64Array::SafeDownCast(pointData->GetArray("Id"));
    for (vtkDataArray* array :
         {static_cast<vtkDataArray*>(amplitude), static_cast<vtkDataArray*>(target),
          static_cast<vtkDataArray*>(frequency), static_cast<vtkDataArray*>(direction),
          static_cast<vtkDataArray*>(id)}) {
        array->SetNumberOfTuples(n);
    }
    vtkNew<vtkTypeInt32Array> offsets;
    vtkNew<vtkTypeInt32Array> connectivity;
    offsets->SetNumberOfValues(n + 1);
    connectivity->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i) {
        const ComponentRow& row = rows[static_cast<std::size_t>(i)];
        points->SetPoint(i, row.kx, 0.0, row.kz);
        amplitude->SetValue(i, row.amplitude);
        target->SetValue(i, row.target);
        frequency->SetValue(i, row.w);
        direction->SetValue(i, row.theta);
        id->SetValue(i, row.id);
        offsets->SetValue(i, static_cast<std::int32_t>(i));
        connectivity->SetValue(i, static_cast<std::int32_t>(i));
    }
    offsets->SetValue(n, static_cast<std::int32_t>(n));
    m_polyData->GetVerts()->SetData(offsets, connectivity);
    for (const char* name : {"Time", "TimeValue"}) {
        vtkDataArray* field = m_polyData->GetFieldData()->GetArray(name);
        vtkDoubleArray::SafeDownCast(field)->SetValue(0, time);
        field->Modified();
    }
    // SetValue leaves an array's time stamp, and so its cached range (the RangeMin and RangeMax
    // the XML writer prints), as it was.
    for (vtkDataArray* array :
         {static_cast<vtkDataArray*>(amplitude), static_cast<vtkDataArray*>(target),
          static_cast<vtkDataArray*>(frequency), static_cast<vtkDataArray*>(direction),
          static_cast<vtkDataArray*>(id)}) {
        array->Modified();
    }
    points->Modified();
    m_polyData->Modified();
}

} // namespace seastate::vis::detail
