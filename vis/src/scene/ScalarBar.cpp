// The scalar bar's look and its round labels.
#include "scene/ScalarBar.h"

#include <seastate/vis/charts/ChartMath.h>

#include <vtkCoordinate.h>
#include <vtkDoubleArray.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkScalarsToColors.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace seastate::vis::detail {
namespace {

// The bar's box in normalized view coordinates: bottom centre; the title sits just above it.
constexpr double kLeft = 0.32;
constexpr double kBottom = 0.012;
constexpr double kWidth = 0.36;
constexpr double kHeight = 0.085;

void styleText(vtkTextProperty* text) {
    text->SetColor(0.05, 0.05, 0.10);
    text->SetFontSize(13);
    text->ShadowOff();
    text->ItalicOff();
}

} // namespace

ScalarBar::ScalarBar()
    : m_bar(vtkSmartPointer<vtkScalarBarActor>::New()),
      m_title(vtkSmartPointer<vtkTextActor>::New()) {
    m_bar->SetOrientationToHorizontal();
    m_bar->SetPosition(kLeft, kBottom);
    m_bar->SetWidth(kWidth);
    m_bar->SetHeight(kHeight);
    m_bar->SetBarRatio(0.45);
    m_bar->SetTextPositionToPrecedeScalarBar(); // labels under the colours
    m_bar->SetTextPad(2);
    m_bar->SetLabelFormat("%g");
    m_bar->UnconstrainedFontSizeOn();
    m_bar->DrawBackgroundOn();
    m_bar->GetBackgroundProperty()->SetColor(1.0, 1.0, 1.0);
    m_bar->GetBackgroundProperty()->SetOpacity(0.85);
    m_bar->DrawFrameOn();
    m_bar->GetFrameProperty()->SetColor(0.55, 0.6, 0.7);
    m_bar->SetTitle("");
    styleText(m_bar->GetLabelTextProperty());
    styleText(m_bar->GetTitleTextProperty());

    vtkTextProperty* text = m_title->GetTextProperty();
    styleText(text);
    text->BoldOn();
    text->SetJustificationToCentered();
    text->SetVerticalJustificationToBottom();
    text->SetBackgroundColor(1.0, 1.0, 1.0);
    text->SetBackgroundOpacity(0.85);
    text->FrameOn();
    text->SetFrameColor(0.55, 0.6, 0.7);
    m_title->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    m_title->SetPosition(kLeft + 0.5 * kWidth, kBottom + kHeight + 0.004);
}

ScalarBar::~ScalarBar() = default;

void ScalarBar::addTo(vtkRenderer* renderer) {
    renderer->AddActor2D(m_bar);
    renderer->AddActor2D(m_title);
}

void ScalarBar::setTitle(const std::string& title) {
    m_title->SetInput((" " + title + " ").c_str());
}

void ScalarBar::setVisible(bool visible) {
    m_bar->SetVisibility(visible);
    m_title->SetVisibility(visible);
}

void ScalarBar::setTable(vtkScalarsToColors* table, double lo, double hi) {
    m_bar->SetLookupTable(table);
    auto labels = vtkSmartPointer<vtkDoubleArray>::New();
    for (const double value : niceTicks(lo, hi, 6, true)) {
        labels->InsertNextValue(value);
    }
    m_bar->SetUseCustomLabels(true);
    m_bar->SetCustomLabels(labels);
}

} // namespace seastate::vis::detail
