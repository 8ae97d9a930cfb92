// The gauge charts: elevation over time and Welch spectra against the target, in vtkChartXY.
#include "charts/ChartStyle.h"

#include <seastate/vis/charts/GaugeCharts.h>
#include <seastate/vis/scene/RenderUtils.h>

#include <vtkAxis.h>
#include <vtkCharArray.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkRect.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seastate::vis {
namespace {

vtkSmartPointer<vtkTable> twoColumns(const char* x, const char* y, const std::vector<double>& xs,
                                     const std::vector<double>& ys, std::size_t from) {
    auto table = vtkSmartPointer<vtkTable>::New();
    auto xColumn = vtkSmartPointer<vtkDoubleArray>::New();
    xColumn->SetName(x);
    auto yColumn = vtkSmartPointer<vtkDoubleArray>::New();
    yColumn->SetName(y);
    // A fold leaves a NaN: the line breaks there (the mask marks the valid points).
    auto valid = vtkSmartPointer<vtkCharArray>::New();
    valid->SetName("valid");
    const std::size_t n = std::min(xs.size(), ys.size());
    for (std::size_t i = from; i < n; ++i) {
        const bool ok = std::isfinite(ys[i]);
        xColumn->InsertNextValue(xs[i]);
        yColumn->InsertNextValue(ok ? ys[i] : 0.0);
        valid->InsertNextValue(ok ? 1 : 0);
    }
    table->AddColumn(xColumn);
    table->AddColumn(yColumn);
    table->AddColumn(valid);
    return table;
}

void style(vtkChartXY* chart, const char* title, const char* xTitle, const char* yTitle) {
    chart->SetAutoSize(false);
    chart->SetTitle(title);
    chart->GetTitleProperties()->SetFontSize(13);
    chart->GetTitleProperties()->SetBold(true);
    detail::styleAxis(chart->GetAxis(vtkAxis::BOTTOM), xTitle);
    detail::styleAxis(chart->GetAxis(vtkAxis::LEFT), yTitle);
    chart->SetShowLegend(true);
    chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
    chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
    chart->GetLegend()->GetLabelProperties()->SetFontSize(10);
}

vtkPlot* addLine(vtkChartXY* chart, vtkTable* table, const std::string& label,
                 std::array<unsigned char, 3> colour, float width) {
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    line->SetColor(colour[0], colour[1], colour[2], 255);
    line->SetWidth(width);
    line->SetLabel(label);
    if (auto* points = vtkPlotPoints::SafeDownCast(line)) {
        points->SetValidPointMaskName("valid");
        points->SetMarkerStyle(vtkPlotPoints::NONE);
    }
    return line;
}

} // namespace

std::array<unsigned char, 3> gaugeColour(std::size_t i) {
    // No red: the sea draws its folded crests in red, and a gauge must not look like one.
    static constexpr std::array<std::array<unsigned char, 3>, 8> kColours{{
        {55, 126, 184},  // blue
        {255, 127, 0},   // orange
        {77, 175, 74},   // green
        {152, 78, 163},  // purple
        {255, 221, 0},   // yellow
        {0, 160, 160},   // teal
        {247, 129, 191}, // pink
        {20, 20, 20},    // black
    }};
    return kColours[i % kColours.size()];
}

GaugeCharts::GaugeCharts()
    : m_elevation(vtkSmartPointer<vtkChartXY>::New()),
      m_spectrum(vtkSmartPointer<vtkChartXY>::New()) {
    style(m_elevation, "Gauge elevation", "t (s)", "eta (m)");
    style(m_spectrum, "Gauge spectrum (Welch) and target", "w (rad/s)", "S (m^2 s/rad)");
}

GaugeCharts::~GaugeCharts() = default;

vtkChartXY* GaugeCharts::elevationChart() const {
    return m_elevation;
}

vtkChartXY* GaugeCharts::spectrumChart() const {
    return m_spectrum;
}

void GaugeCharts::addTo(vtkContextScene* scene) {
    scene->AddItem(m_elevation);
    scene->AddItem(m_spectrum);
}

void GaugeCharts::layout(int width, int height) {
    const float half = static_cast<float>(width) / 2.0F;
    const auto h = static_cast<float>(height);
    m_elevation->SetSize(vtkRectf(0.0F, 0.0F, half, h));
    m_spectrum->SetSize(vtkRectf(half, 0.0F, half, h));
}

void GaugeCharts::setData(const GaugeChartData& data) {
    m_data = data;
    m_elevation->ClearPlots();
    m_spectrum->ClearPlots();
    double wTop = data.w.empty() ? 3.0 : data.w.back();
    for (std::size_t g = 0; g < data.gauges.size(); ++g) {
        const GaugeChartData::Gauge& gauge = data.gauges[g];
        const auto first = static_cast<std::size_t>(
            std::lower_bound(gauge.t.begin(), gauge.t.end(), data.now - kShownSeconds) -
            gauge.t.begin());
        // A line needs two points: a gauge just placed has its first sample only.
        if (gauge.t.size() >= first + 2) {
            addLine(m_elevation, twoColumns("t", "eta", gauge.t, gauge.eta, first), gauge.label,
                    gaugeColour(g), 1.5F);
        }
        if (gauge.w.size() >= 3) { // drawn from the second frequency on
            const std::array<unsigned char, 3> colour = gaugeColour(g);
            if (gauge.densityLow.size() == gauge.w.size() &&
                gauge.densityHigh.size() == gauge.w.size()) {
                auto band = vtkSmartPointer<vtkTable>::New();
                for (const auto& [name, values] : {std::pair{"w", &gauge.w},
                                                   {"low", &gauge.densityLow},
                                                   {"high", &gauge.densityHigh}}) {
                    auto column = vtkSmartPointer<vtkDoubleArray>::New();
                    column->SetName(name);
                    for (std::size_t i = 1; i < values->size(); ++i) {
                        column->InsertNextValue((*values)[i]);
                    }
                    band->AddColumn(column);
                }
                vtkPlot* area = m_spectrum->AddPlot(vtkChart::AREA);
                area->SetInputData(band);
                area->SetInputArray(0, "w");
                area->SetInputArray(1, "low");
                area->SetInputArray(2, "high");
                area->SetColor(colour[0], colour[1], colour[2], 50);
                area->SetLabel(gauge.label + ": 90 % band");
            }
            vtkPlot* line = addLine(
                m_spectrum, twoColumns("w", "S", gauge.w, gauge.density, 1),
                gauge.resolved ? gauge.label : gauge.label + " (not yet resolved)", colour, 1.5F);
            if (!gauge.resolved) {
                line->GetPen()->SetLineType(vtkPen::DOT_LINE);
            }
        }
    }
    if (!data.w.empty()) {
        vtkPlot* target = addLine(m_spectrum, twoColumns("w", "S", data.w, data.target, 0),
                                  "target S(w)", {20, 20, 20}, 2.0F);
        target->GetPen()->SetLineType(vtkPen::DASH_LINE);
    }
    vtkAxis* time = m_elevation->GetAxis(vtkAxis::BOTTOM);
    time->SetBehavior(vtkAxis::FIXED);
    time->SetRange(std::max(0.0, data.now - kShownSeconds), std::max(data.now, 1.0));
    vtkAxis* w = m_spectrum->GetAxis(vtkAxis::BOTTOM);
    w->SetBehavior(vtkAxis::FIXED);
    w->SetRange(0.0, wTop);
    m_elevation->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::AUTO);
    m_spectrum->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::AUTO);
    m_elevation->RecalculateBounds();
    m_spectrum->RecalculateBounds();
}

ChartTable GaugeCharts::shownTable(int chart) const {
    if (chart != 0 && chart != 1) {
        throw std::invalid_argument("gauge chart " + std::to_string(chart) + ": not 0 or 1");
    }
    std::vector<NamedSeries> series;
    std::vector<std::string> notes;
    for (std::size_t g = 0; g < m_data.gauges.size(); ++g) {
        const GaugeChartData::Gauge& gauge = m_data.gauges[g];
        const std::string n = std::to_string(g + 1);
        notes.push_back("gauge " + gauge.label);
        if (chart == 0) {
            NamedSeries s{"eta_" + n + " (m)", {}, {}};
            for (std::size_t i = 0; i < gauge.t.size(); ++i) {
                if (gauge.t[i] >= m_data.now - kShownSeconds && gauge.t[i] <= m_data.now) {
                    s.x.push_back(gauge.t[i]);
                    s.y.push_back(gauge.eta[i]);
                }
            }
            series.push_back(std::move(s));
        } else {
            series.push_back({"S_" + n + " (m^2 s/rad)", gauge.w, gauge.density});
        }
    }
    if (chart == 1) {
        series.push_back({"target S (m^2 s/rad)", m_data.w, m_data.target});
        notes.emplace_back("the target has its own w: nan where a curve has no point");
    }
    ChartTable table = joinSeries(chart == 0 ? "Gauge elevation" : "Gauge spectra (Welch)",
                                  chart == 0 ? "t (s)" : "w (rad/s)", series);
    table.notes = std::move(notes);
    return table;
}

} // namespace seastate::vis
