// The gauges' staffs on the sea and picking the surface.
#include <seastate/vis/charts/GaugeCharts.h>
#include <seastate/vis/scene/GaugeMarkers.h>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <string>

namespace seastate::vis {

GaugeMarkers::GaugeMarkers()
    : m_lines(vtkSmartPointer<vtkPolyData>::New()), m_actor(vtkSmartPointer<vtkActor>::New()) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(m_lines);
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
    m_actor->SetMapper(mapper);
    m_actor->GetProperty()->SetLineWidth(kStaffWidth);
    m_actor->GetProperty()->SetRenderLinesAsTubes(true);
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
    m_renderer = renderer;
    for (const auto& label : m_labels) {
        renderer->AddActor(label);
    }
}

const std::vector<vtkSmartPointer<vtkBillboardTextActor3D>>& GaugeMarkers::labels() const {
    return m_labels;
}

void GaugeMarkers::setGauges(const std::vector<std::array<double, 2>>& positions,
                             double halfHeight) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colours->SetNumberOfComponents(3);
    colours->SetName("GaugeColour");
    if (m_renderer != nullptr) {
        for (const auto& label : m_labels) {
            m_renderer->RemoveActor(label);
        }
    }
    m_labels.clear();
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const auto [x, z] = positions[i];
        // A staff from below the troughs to well above the crests, so that it stands out of the
        // sea seen from any side, with the gauge's number at its top.
        const double top = kStaffTop * halfHeight;
        const vtkIdType ends[2] = {points->InsertNextPoint(x, -halfHeight, z),
                                   points->InsertNextPoint(x, top, z)};
        lines->InsertNextCell(2, ends);
        const std::array<unsigned char, 3> colour = gaugeColour(i);
        colours->InsertNextTypedTuple(colour.data());
        auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
        label->SetInput(std::to_string(i + 1).c_str());
        label->SetPosition(x, top, z);
        label->SetDisplayOffset(0, 6);
        label->PickableOff();
        vtkTextProperty* text = label->GetTextProperty();
        text->SetFontSize(18);
        text->SetBold(true);
        text->SetColor(colour[0] / 255.0, colour[1] / 255.0, colour[2] / 255.0);
        text->SetBackgroundColor(1.0, 1.0, 1.0);
        text->SetBackgroundOpacity(0.8);
        text->SetJustificationToCentered();
        text->SetVerticalJustificationToBottom();
        if (m_renderer != nullptr) {
            m_renderer->AddActor(label);
        }
        m_labels.push_back(label);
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
