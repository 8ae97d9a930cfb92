// The directional chart of the live components, in a vtkChartXY whose axes are laid on a square.
#include "charts/ChartStyle.h"

#include <seastate/core/common/Angles.h>
#include <seastate/vis/charts/ChartMath.h>
#include <seastate/vis/charts/DirectionChart.h>

#include <vtkAxis.h>
#include <vtkBlockItem.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkRect.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace seastate::vis {
namespace {

using core::kPi;
constexpr int kRingIntervals = 4;     // at most this many rings, at round w
constexpr int kRingSegments = 72;     // each ring drawn as this many chords
constexpr float kTitleHeight = 36.0F; // two lines, as the other charts' titles
// Room around the square plot (pixels): tick labels and axis titles left and below, the legend
// right, half a tick label above.
constexpr float kLeftRoom = 52.0F;
constexpr float kBottomRoom = 36.0F;
constexpr float kRightRoom = 125.0F;
constexpr float kTopRoom = 8.0F;
constexpr const char* kTitle = "Directions\nmarker size: amplitude, in thirds of the largest";

vtkSmartPointer<vtkTable> xyTable(const char* yName) {
    auto table = vtkSmartPointer<vtkTable>::New();
    for (const char* name : {"x", yName}) {
        auto column = vtkSmartPointer<vtkDoubleArray>::New();
        column->SetName(name);
        table->AddColumn(column);
    }
    return table;
}

void setPoint(vtkTable* table, vtkIdType row, double x, double y) {
    static_cast<vtkDoubleArray*>(table->GetColumn(0))->SetValue(row, x);
    static_cast<vtkDoubleArray*>(table->GetColumn(1))->SetValue(row, y);
}

vtkPlotPoints* addPoints(vtkChartXY* chart, vtkTable* table, const char* label,
                         const std::array<unsigned char, 3>& colour, int style, float size) {
    auto* plot = static_cast<vtkPlotPoints*>(chart->AddPlot(vtkChart::POINTS));
    plot->SetInputData(table, 0, 1);
    plot->SetColor(colour[0], colour[1], colour[2], 255);
    plot->SetLabel(label);
    plot->SetMarkerStyle(style);
    plot->SetMarkerSize(size);
    return plot;
}

void styleAxis(vtkAxis* axis, const char* title) {
    detail::styleAxis(axis, title);
    axis->SetBehavior(vtkAxis::FIXED);
}

// Ticks at -radius .. radius where the rings cross the axis, labelled with the signed value of
// the axis's quantity there: `sign` times the plotted coordinate (-1 on the vertical axis, which
// is drawn with +z down).
void setRingTicks(vtkAxis* axis, const std::vector<double>& rings, double radius, double sign) {
    auto positions = vtkSmartPointer<vtkDoubleArray>::New();
    auto labels = vtkSmartPointer<vtkStringArray>::New();
    const auto add = [&](double value) {
        positions->InsertNextValue(value);
        char text[32];
        const double shown = sign * value;
        std::snprintf(text, sizeof text, "%g", shown == 0.0 ? 0.0 : shown); // no "-0"
        labels->InsertNextValue(text);
    };
    for (auto r = rings.rbegin(); r != rings.rend(); ++r) {
        add(-*r);
    }
    add(0.0);
    for (const double r : rings) {
        add(r);
    }
    axis->SetRange(-radius, radius);
    axis->SetCustomTickPositions(positions, labels);
}

bool sameData(const AmplitudeChartData& a, const AmplitudeChartData& b) {
    return a.id == b.id && a.w == b.w && a.theta == b.theta && a.k == b.k &&
           a.amplitude == b.amplitude && a.target == b.target;
}

} // namespace

DirectionChart::DirectionChart()
    : m_chart(vtkSmartPointer<vtkChartXY>::New()), m_title(vtkSmartPointer<vtkBlockItem>::New()),
      m_grid(xyTable("grid")), m_windRay(xyTable("wind")) {
    m_chart->SetLayoutStrategy(vtkChart::AXES_TO_RECT); // the square of layout() is the plot
    m_chart->SetTitle("");
    m_chart->SetInteractive(false); // no panning or zooming away from the equal scales
    m_chart->GetBackgroundBrush()->SetColorF(1.0, 1.0, 1.0, 0.0);
    // As seen from above (docs/directions.md): +x (east) to the right, +z (south) down, so theta
    // turns clockwise and 90 deg points down, as in the 3D view's top preset and the dial.
    styleAxis(m_chart->GetAxis(vtkAxis::BOTTOM), "w cos theta (rad/s), +x (east) right");
    styleAxis(m_chart->GetAxis(vtkAxis::LEFT), "w sin theta (rad/s), +z (south) down");
    m_chart->SetShowLegend(true);
    vtkChartLegend* legend = m_chart->GetLegend();
    legend->GetLabelProperties()->SetFontSize(10);
    legend->GetBrush()->SetColorF(1.0, 1.0, 1.0, 1.0);
    // Placed by layout() right of the square (the chart would put it over the plot, whose axes
    // fill the chart's rectangle).
    legend->SetInline(false);
    legend->SetHorizontalAlignment(vtkChartLegend::CUSTOM);
    legend->SetVerticalAlignment(vtkChartLegend::CUSTOM);

    auto* grid = static_cast<vtkPlotLine*>(m_chart->AddPlot(vtkChart::LINE));
    grid->SetInputData(m_grid, 0, 1);
    grid->SetPolyLine(false); // pairs of rows are separate segments
    grid->SetColor(200, 205, 215, 255);
    grid->SetWidth(1.0F);
    grid->SetLegendVisibility(false);
    vtkPlot* wind = m_chart->AddPlot(vtkChart::LINE);
    wind->SetInputData(m_windRay, 0, 1);
    wind->SetColor(40, 40, 40, 255);
    wind->SetWidth(2.5F);
    wind->SetLabel("wind");
    // Under the markers, a little longer than each: the arms of the "+" show around the marker,
    // which keeps its colour.
    for (std::size_t m = 0; m < static_cast<std::size_t>(kSizeClasses); ++m) {
        const bool listed = m == 1;
        m_targets[m] = xyTable(listed ? "target > 0" : "");
        m_targetPlots[m] = addPoints(m_chart, m_targets[m], listed ? "target > 0" : "",
                                     {70, 70, 70}, vtkPlotPoints::PLUS, kMarkerSizes[m] + 6.0F);
        m_targetPlots[m]->SetLegendVisibility(listed);
    }
    for (std::size_t s = 0; s < kComponentStates; ++s) {
        for (std::size_t m = 0; m < static_cast<std::size_t>(kSizeClasses); ++m) {
            // One legend entry per state; the other plots have no label (a plot without one
            // would be listed under its column's name).
            const bool listed = m == 1;
            m_tables[s][m] = xyTable(listed ? kStateLabels[s] : "");
            vtkPlotPoints* plot = addPoints(m_chart, m_tables[s][m], listed ? kStateLabels[s] : "",
                                            kStateColours[s], kStateMarkers[s], kMarkerSizes[m]);
            plot->SetLegendVisibility(listed);
            m_plots[s][m] = plot;
        }
    }

    m_title->SetLabel(kTitle);
    m_title->GetBrush()->SetColorF(1.0, 1.0, 1.0, 0.0);
    m_title->GetMouseOverBrush()->SetColorF(1.0, 1.0, 1.0, 0.0);
    m_title->GetPen()->SetLineType(vtkPen::NO_PEN);
    vtkTextProperty* text = m_title->GetLabelProperties();
    text->SetFontSize(12);
    text->SetBold(true);
    text->SetColor(0.0, 0.0, 0.0);
    text->SetJustificationToCentered();
    text->SetVerticalJustificationToCentered();
    m_title->SetInteractive(false);

    fillComponents(); // none yet: the rings of radius 1 and the wind ray, so every line has points
    layout(400, 300);
}

DirectionChart::~DirectionChart() = default;

vtkChartXY* DirectionChart::chart() const {
    return m_chart;
}

vtkPlot* DirectionChart::statePlot(ComponentState state, int size) const {
    return m_plots.at(static_cast<std::size_t>(state)).at(static_cast<std::size_t>(size));
}

vtkPlot* DirectionChart::targetPlot(int size) const {
    return m_targetPlots.at(static_cast<std::size_t>(size));
}

const char* DirectionChart::title() const {
    return kTitle;
}

void DirectionChart::addTo(vtkContextScene* scene) {
    scene->AddItem(m_title);
    scene->AddItem(m_chart);
}

void DirectionChart::layout(int width, int height) {
    const auto w = static_cast<float>(std::max(width, 100));
    const auto h = static_cast<float>(std::max(height, 80));
    m_title->SetDimensions(0.0F, h - kTitleHeight, w, kTitleHeight);
    const float side = std::max(
        std::min(w - kLeftRoom - kRightRoom, h - kTitleHeight - kTopRoom - kBottomRoom), 20.0F);
    // The square, its labels and its legend centred across the view.
    const float x = std::max(0.5F * (w - kLeftRoom - side - kRightRoom), 0.0F) + kLeftRoom;
    const float y = std::max(kBottomRoom, 0.5F * (h - kTitleHeight - side));
    const vtkRectf plot(std::round(x), std::round(y), std::round(side), std::round(side));
    m_chart->SetSize(plot);
    // Its bottom left corner: level with the plot's bottom, clear of its right tick label.
    m_chart->GetLegend()->SetPoint(plot.GetX() + plot.GetWidth() + 16.0F, plot.GetY());
    ++m_generation;
}

std::array<double, 2> DirectionChart::position(const AmplitudeChartData& data, std::size_t c) {
    return {data.w[c] * std::cos(data.theta[c]), -data.w[c] * std::sin(data.theta[c])};
}

int DirectionChart::sizeClass(double amplitude, double largest) {
    if (!(largest > 0.0)) {
        return 0;
    }
    const int size = static_cast<int>(std::ceil(kSizeClasses * amplitude / largest)) - 1;
    return std::clamp(size, 0, kSizeClasses - 1);
}

void DirectionChart::fillGrid(double radius) {
    const std::vector<double> ticks = niceTicks(0.0, radius, kRingIntervals);
    const std::vector<double> rings(ticks.begin() + 1, ticks.end());
    m_radius = rings.empty() ? 1.0 : rings.back();
    const vtkIdType ringRows =
        2 * static_cast<vtkIdType>(kRingSegments) * static_cast<vtkIdType>(rings.size());
    m_grid->SetNumberOfRows(ringRows + 8); // and the 4 lines of the 8 spokes
    vtkIdType row = 0;
    for (const double r : rings) {
        for (int i = 0; i < kRingSegments; ++i) {
            const double a0 = 2.0 * kPi * i / kRingSegments;
            const double a1 = 2.0 * kPi * (i + 1) / kRingSegments;
            setPoint(m_grid, row++, r * std::cos(a0), r * std::sin(a0));
            setPoint(m_grid, row++, r * std::cos(a1), r * std::sin(a1));
        }
    }
    for (int i = 0; i < 4; ++i) {
        const double a = kPi * i / 4.0;
        setPoint(m_grid, row++, -m_radius * std::cos(a), -m_radius * std::sin(a));
        setPoint(m_grid, row++, m_radius * std::cos(a), m_radius * std::sin(a));
    }
    m_grid->Modified();
    setRingTicks(m_chart->GetAxis(vtkAxis::BOTTOM), rings, m_radius, 1.0);
    setRingTicks(m_chart->GetAxis(vtkAxis::LEFT), rings, m_radius, -1.0);
}

void DirectionChart::setData(const AmplitudeChartData& data, double windDirection) {
    if (m_hasData && windDirection == m_wind && sameData(data, m_data)) {
        return;
    }
    m_data = data;
    m_wind = windDirection;
    m_hasData = true;
    fillComponents();
    ++m_generation;
}

void DirectionChart::fillComponents() {
    const AmplitudeChartData& data = m_data;
    const std::size_t n = data.w.size();
    double wMax = 0.0;
    double aMax = 0.0;
    for (std::size_t c = 0; c < n; ++c) {
        wMax = std::max(wMax, data.w[c]);
        aMax = std::max(aMax, data.amplitude[c]);
    }
    fillGrid(wMax > 0.0 ? wMax : 1.0);
    std::array<std::array<vtkIdType, kSizeClasses>, kComponentStates> rows{};
    for (auto& state : m_tables) {
        for (auto& table : state) {
            table->SetNumberOfRows(static_cast<vtkIdType>(n)); // at most; trimmed below
        }
    }
    std::array<vtkIdType, kSizeClasses> targets{};
    for (auto& table : m_targets) {
        table->SetNumberOfRows(static_cast<vtkIdType>(n));
    }
    for (std::size_t c = 0; c < n; ++c) {
        const auto state =
            static_cast<std::size_t>(componentState(data.amplitude[c], data.target[c]));
        const auto size = static_cast<std::size_t>(sizeClass(data.amplitude[c], aMax));
        const std::array<double, 2> p = position(data, c);
        setPoint(m_tables[state][size], rows[state][size]++, p[0], p[1]);
        if (data.target[c] > 0.0) {
            setPoint(m_targets[size], targets[size]++, p[0], p[1]);
        }
    }
    for (std::size_t s = 0; s < kComponentStates; ++s) {
        for (std::size_t m = 0; m < static_cast<std::size_t>(kSizeClasses); ++m) {
            m_tables[s][m]->SetNumberOfRows(rows[s][m]);
            m_tables[s][m]->Modified();
        }
    }
    for (std::size_t m = 0; m < static_cast<std::size_t>(kSizeClasses); ++m) {
        m_targets[m]->SetNumberOfRows(targets[m]);
        m_targets[m]->Modified();
    }
    m_windRay->SetNumberOfRows(2);
    setPoint(m_windRay, 0, 0.0, 0.0);
    setPoint(m_windRay, 1, m_radius * std::cos(m_wind), -m_radius * std::sin(m_wind)); // +z down
    m_windRay->Modified();
}

ChartTable DirectionChart::shownTable() const {
    ChartTable table;
    table.title = "Directions";
    const double windDeg = std::fmod(std::fmod(m_wind * 180.0 / kPi, 360.0) + 360.0, 360.0);
    char wind[64];
    std::snprintf(wind, sizeof wind, "wind toward %.1f deg", windDeg);
    std::string states = "state:";
    for (std::size_t s = 0; s < kComponentStates; ++s) {
        states += (s > 0 ? ", " : " ") + std::to_string(s) + " " + kStateLabels[s];
    }
    table.notes = {"theta: propagation direction from +x (east) toward +z (south), clockwise seen "
                   "from above (docs/directions.md)",
                   wind, states};
    table.columns = {"id",         "w (rad/s)", "theta (deg)", "kx (rad/m)",
                     "kz (rad/m)", "a (m)",     "target (m)",  "state"};
    for (std::size_t c = 0; c < m_data.w.size(); ++c) {
        const double theta = m_data.theta[c];
        const double k = c < m_data.k.size() ? m_data.k[c] : std::nan("");
        const double id = c < m_data.id.size() ? static_cast<double>(m_data.id[c]) : std::nan("");
        table.rows.push_back(
            {id, m_data.w[c], std::fmod(std::fmod(theta * 180.0 / kPi, 360.0) + 360.0, 360.0),
             k * std::cos(theta), k * std::sin(theta), m_data.amplitude[c], m_data.target[c],
             static_cast<double>(componentState(m_data.amplitude[c], m_data.target[c]))});
    }
    return table;
}

} // namespace seastate::vis
