// The wind arrow and the scale bar of the 3D view.
#include "scene/SceneMarkers.h"

#include <seastate/core/common/Angles.h>
#include <seastate/vis/scene/ScaleBar.h>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkArrowSource.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace seastate::vis {
namespace {

using core::kPi;
constexpr double kBarMaxFraction = 0.18; // longest bar, of the viewport's width
constexpr double kBarRightMargin = 0.03; // fraction of the width
constexpr double kBarBottom = 30.0;      // pixels above the viewport's bottom

} // namespace

double roundScaleLength(double maxLength) {
    if (!std::isfinite(maxLength) || maxLength <= 0.0) {
        return 0.0;
    }
    const double decade = std::pow(10.0, std::floor(std::log10(maxLength)));
    for (const double step : {5.0, 2.0, 1.0}) {
        if (step * decade <= maxLength * (1.0 + 1e-12)) {
            return step * decade;
        }
    }
    return decade; // log10 rounding put maxLength just under the decade
}

SceneMarkers::SceneMarkers(vtkRenderer* renderer)
    : m_renderer(renderer), m_arrow(vtkSmartPointer<vtkActor>::New()),
      m_arrowTransform(vtkSmartPointer<vtkTransform>::New()),
      m_bar(vtkSmartPointer<vtkActor2D>::New()), m_barPoints(vtkSmartPointer<vtkPoints>::New()),
      m_label(vtkSmartPointer<vtkTextActor>::New()),
      m_arrowLabel(vtkSmartPointer<vtkTextActor>::New()) {
    vtkNew<vtkArrowSource> source; // along +x from 0 to 1
    source->SetTipLength(0.3);
    source->SetTipRadius(0.12);
    source->SetShaftRadius(0.05);
    source->SetTipResolution(24);
    source->SetShaftResolution(12);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(source->GetOutputPort());
    m_arrow->SetMapper(mapper);
    m_arrow->SetUserTransform(m_arrowTransform);
    vtkProperty* property = m_arrow->GetProperty();
    property->SetColor(1.0, 0.82, 0.15);
    property->SetAmbient(0.35);
    property->SetDiffuse(0.7);
    property->SetSpecular(0.3);
    property->SetSpecularPower(30.0);
    m_arrow->VisibilityOff();
    m_arrow->PickableOff();
    renderer->AddActor(m_arrow);

    // The bar: a line with a tick at each end, in display pixels.
    m_barPoints->SetNumberOfPoints(6);
    vtkNew<vtkCellArray> lines;
    for (const vtkIdType pair : {0, 2, 4}) {
        const vtkIdType ids[2] = {pair, pair + 1};
        lines->InsertNextCell(2, ids);
    }
    vtkNew<vtkPolyData> bar;
    bar->SetPoints(m_barPoints);
    bar->SetLines(lines);
    vtkNew<vtkCoordinate> display;
    display->SetCoordinateSystemToDisplay();
    vtkNew<vtkPolyDataMapper2D> barMapper;
    barMapper->SetInputData(bar);
    barMapper->SetTransformCoordinate(display);
    m_bar->SetMapper(barMapper);
    m_bar->GetProperty()->SetColor(0.05, 0.05, 0.10);
    m_bar->GetProperty()->SetLineWidth(2.0);
    renderer->AddActor2D(m_bar);
    vtkTextProperty* text = m_label->GetTextProperty();
    text->SetColor(0.05, 0.05, 0.10);
    text->SetFontSize(13);
    text->SetJustificationToCentered();
    text->SetVerticalJustificationToBottom();
    text->ShadowOff();
    text->BoldOn();
    renderer->AddActor2D(m_label);
    vtkTextProperty* arrowText = m_arrowLabel->GetTextProperty();
    arrowText->SetColor(0.05, 0.05, 0.10);
    arrowText->SetBackgroundColor(1.0, 1.0, 1.0);
    arrowText->SetBackgroundOpacity(0.6);
    arrowText->SetFontSize(13);
    arrowText->SetJustificationToLeft();
    arrowText->SetVerticalJustificationToCentered();
    arrowText->BoldOn();
    m_arrowLabel->VisibilityOff();
    m_arrowLabel->PickableOff();
    renderer->AddActor2D(m_arrowLabel);
}

void SceneMarkers::setArrowLabel(const std::string& label) {
    m_arrowText = label;
    m_arrowLabel->SetInput(label.c_str());
}

bool SceneMarkers::arrowOnScreen(double tail[2], double tip[2]) const {
    tail[0] = m_tail[0];
    tail[1] = m_tail[1];
    tip[0] = m_tip[0];
    tip[1] = m_tip[1];
    return arrowVisible();
}

double SceneMarkers::arrowLength(double speed, double distance) {
    return 0.012 * std::clamp(speed, 0.0, 30.0) * distance;
}

void SceneMarkers::setWind(double speed, double direction) {
    m_speed = speed;
    m_direction = direction;
}

void SceneMarkers::update(double viewX, double viewZ) {
    vtkCamera* camera = m_renderer->GetActiveCamera();
    const double distance = camera->GetDistance();
    m_arrowLength = arrowLength(m_speed, distance);
    m_arrow->SetVisibility(m_arrowLength > 0.0);
    const double dx = std::cos(m_direction);
    const double dz = std::sin(m_direction);
    // Centred on the viewpoint, above the crests by a tenth of its length.
    m_arrowTransform->Identity();
    m_arrowTransform->Translate(viewX - 0.5 * m_arrowLength * dx, 0.1 * m_arrowLength + 1.0,
                                viewZ - 0.5 * m_arrowLength * dz);
    m_arrowTransform->RotateY(-m_direction * 180.0 / kPi); // +x turned toward +z
    m_arrowTransform->Scale(m_arrowLength, m_arrowLength, m_arrowLength);
    // The arrow's ends on screen, and its label just past the tip.
    const double above = 0.1 * m_arrowLength + 1.0;
    const double ends[2][3] = {
        {viewX - 0.5 * m_arrowLength * dx, above, viewZ - 0.5 * m_arrowLength * dz},
        {viewX + 0.5 * m_arrowLength * dx, above, viewZ + 0.5 * m_arrowLength * dz}};
    for (int e = 0; e < 2; ++e) {
        m_renderer->SetWorldPoint(ends[e][0], ends[e][1], ends[e][2], 1.0);
        m_renderer->WorldToDisplay();
        double display[3];
        m_renderer->GetDisplayPoint(display);
        double* out = e == 0 ? m_tail : m_tip;
        out[0] = display[0];
        out[1] = display[1];
    }
    m_arrowLabel->SetVisibility(m_arrowLength > 0.0 && !m_arrowText.empty());
    m_arrowLabel->SetDisplayPosition(static_cast<int>(m_tip[0] + 8.0), static_cast<int>(m_tip[1]));

    // Metres per pixel at the focal point: the view's height there over its height in pixels.
    const int* size = m_renderer->GetSize();
    const int* origin = m_renderer->GetOrigin();
    if (size[0] <= 0 || size[1] <= 0) {
        return;
    }
    const double viewHeight =
        camera->GetParallelProjection() != 0
            ? 2.0 * camera->GetParallelScale()
            : 2.0 * distance * std::tan(0.5 * camera->GetViewAngle() * kPi / 180.0);
    const double metresPerPixel = viewHeight / size[1];
    m_scaleLength = roundScaleLength(kBarMaxFraction * size[0] * metresPerPixel);
    const double pixels = m_scaleLength / metresPerPixel;
    const double right = origin[0] + size[0] * (1.0 - kBarRightMargin);
    const double left = right - pixels;
    const double y = origin[1] + kBarBottom;
    m_barPoints->SetPoint(0, left, y, 0.0);
    m_barPoints->SetPoint(1, right, y, 0.0);
    m_barPoints->SetPoint(2, left, y - 5.0, 0.0);
    m_barPoints->SetPoint(3, left, y + 5.0, 0.0);
    m_barPoints->SetPoint(4, right, y - 5.0, 0.0);
    m_barPoints->SetPoint(5, right, y + 5.0, 0.0);
    m_barPoints->Modified();
    m_label->SetInput(scaleLabel().c_str());
    m_label->SetDisplayPosition(static_cast<int>(0.5 * (left + right)), static_cast<int>(y + 6.0));
}

void SceneMarkers::arrow(double direction[3], double& length) const {
    // The actor's +x axis, as its matrix maps it, on the sea plane.
    vtkNew<vtkMatrix4x4> matrix;
    m_arrow->GetMatrix(matrix);
    const double x = matrix->GetElement(0, 0);
    const double y = matrix->GetElement(1, 0);
    const double z = matrix->GetElement(2, 0);
    const double norm = std::sqrt(x * x + y * y + z * z);
    direction[0] = norm > 0.0 ? x / norm : 0.0;
    direction[1] = norm > 0.0 ? y / norm : 0.0;
    direction[2] = norm > 0.0 ? z / norm : 0.0;
    length = norm;
}

bool SceneMarkers::arrowVisible() const {
    return m_arrow->GetVisibility() != 0;
}

std::string SceneMarkers::scaleLabel() const {
    std::ostringstream text;
    if (m_scaleLength >= 1000.0) {
        text << m_scaleLength / 1000.0 << " km";
    } else {
        text << m_scaleLength << " m";
    }
    return text.str();
}

} // namespace seastate::vis
