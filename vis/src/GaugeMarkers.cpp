// The gauges' staffs on the sea and picking the surface.
#include <seastate/vis/GaugeCharts.h>
#include <seastate/vis/GaugeMarkers.h>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

namespace seastate::vis {

GaugeMarkers::GaugeMarkers()
    : m_lines(vtkSmartPointer<vtkPolyData>::New()), m_actor(vtkSmartPointer<vtkActor>::New()) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(m_lines);
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
    m_actor->SetMapper(mapper);
    m_actor->GetProperty()->SetLineWidth(4.0F);
    m_actor->GetProperty()->SetLighting(false);
    m_actor->PickableOff();
    setGauges({}, 1.0);
}

GaugeMarkers::~GaugeMarkers() = default;

vtkActor* GaugeMarkers::actor() const {
    return m_actor;
}

vtkPolyData* GaugeMarkers::polyData() const {
    return m_lines;
}

void GaugeMarkers::attach(vtkRenderer* renderer) {
    renderer->AddActor(m_actor);
}

void GaugeMarkers::setGauges(const std::vector<std::array<double, 2>>& positions,
                             double halfHeight) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colours->SetNumberOfComponents(3);
    colours->SetName("GaugeColour");
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const auto [x, z] = positions[i];
        const vtkIdType ends[2] = {points->InsertNextPoint(x, -halfHeight, z),
                                   points->InsertNextPoint(x, halfHeight, z)};
        lines->InsertNextCell(2, ends);
        const std::array<unsigned char, 3> colour = gaugeColour(i);
        colours->InsertNextTypedTuple(colour.data());
    }
    m_lines->SetPoints(points);
    m_lines->SetLines(lines);
    m_lines->GetCellData()->SetScalars(colours);
    m_actor->SetVisibility(positions.empty() ? 0 : 1);
}

std::optional<std::array<double, 3>> pickSurface(vtkRenderer* renderer, vtkActor* surface, double x,
                                                 double y) {
    auto picker = vtkSmartPointer<vtkCellPicker>::New();
    picker->SetTolerance(0.0005);
    picker->PickFromListOn();
    picker->AddPickList(surface);
    if (picker->Pick(x, y, 0.0, renderer) == 0) {
        return std::nullopt;
    }
    std::array<double, 3> point{};
    picker->GetPickPosition(point.data());
    return point;
}

} // namespace seastate::vis
