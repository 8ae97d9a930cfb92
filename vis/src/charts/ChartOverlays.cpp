// The spectrum, amplitude and Hs charts, in vtkContextActors on renderer layers 1 and 2 of their
// own window, over an opaque background.
#include "charts/ChartStyle.h"
#include "scene/CachedLayerPass.h"

#include <seastate/core/common/Angles.h>
#include <seastate/vis/charts/ChartOverlays.h>

#include <vtkAxis.h>
#include <vtkBlockItem.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDefaultPass.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotArea.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace seastate::vis {
namespace {

using core::kPi;

// Tick intervals of the value axes: at most this many, round (niceTicks).
constexpr int kValueIntervals = 4;
// Height of a chart's title band above its chart (pixels).
constexpr float kTitleHeight = 36.0F; // two lines
// The spectrum chart's plots, in the order buildSpectrumChart adds them: the cells' steps, the
// previous and target curves, the band's edges and the peak.
constexpr vtkIdType kPeakPlot = 4;
// Decades a log spectrum axis spans below its top.
constexpr double kLogDecades = 4.0;

vtkSmartPointer<vtkTable> makeTable(std::initializer_list<const char*> columns) {
    auto table = vtkSmartPointer<vtkTable>::New();
    for (const char* name : columns) {
        auto column = vtkSmartPointer<vtkDoubleArray>::New();
        column->SetName(name);
        table->AddColumn(column);
    }
    return table;
}

// Resizes every column of `table` to `rows` (keeping the arrays, so nothing is reallocated once
// the size has been reached).
void setRows(vtkTable* table, vtkIdType rows) {
    table->SetNumberOfRows(rows);
}

void setValue(vtkTable* table, vtkIdType row, int column, double value) {
    static_cast<vtkDoubleArray*>(table->GetColumn(column))->SetValue(row, value);
}

void styleChart(vtkChartXY* chart, const char* xTitle, const char* yTitle) {
    chart->SetAutoSize(false);
    chart->SetTitle(""); // the title is a block of its own above the chart (layout)
    // vtkChartXY offsets its own background from the chart's rectangle; a block item behind the
    // chart (see ChartOverlays::layout) gives the backdrop instead.
    chart->GetBackgroundBrush()->SetColorF(1.0, 1.0, 1.0, 0.0);
    // Room above the plot for the top tick's label, right of it for the last tick's.
    chart->SetHiddenAxisBorder(12);
    detail::styleAxis(chart->GetAxis(vtkAxis::BOTTOM), xTitle);
    detail::styleAxis(chart->GetAxis(vtkAxis::LEFT), yTitle);
    chart->SetShowLegend(true);
    vtkChartLegend* legend = chart->GetLegend();
    // 9 points, short symbols and little padding: with 10 points and VTK's 25 px symbols the
    // legend took 40 % of a chart in a 1024 px window; now at most about a quarter.
    legend->GetLabelProperties()->SetFontSize(9);
    legend->SetSymbolWidth(14.0F);
    legend->SetPadding(3.0F);
    legend->GetBrush()->SetColorF(1.0, 1.0, 1.0, 1.0);
    // Outside the data area, right of it: the chart narrows its plot to make room.
    legend->SetInline(false);
    legend->SetHorizontalAlignment(vtkChartLegend::RIGHT);
    legend->SetVerticalAlignment(vtkChartLegend::TOP);
}

// Round ticks from 0 (or lo) to the first tick at or above hi, labelled with %g; returns the top.
double setRoundTicks(vtkAxis* axis, double lo, double hi) {
    if (!(hi > lo)) {
        hi = lo + 1.0;
    }
    const std::vector<double> ticks = niceTicks(lo, hi, kValueIntervals);
    auto positions = vtkSmartPointer<vtkDoubleArray>::New();
    auto labels = vtkSmartPointer<vtkStringArray>::New();
    for (const double t : ticks) {
        positions->InsertNextValue(t);
        char text[32];
        std::snprintf(text, sizeof text, "%g", t);
        labels->InsertNextValue(text);
    }
    axis->SetBehavior(vtkAxis::FIXED);
    axis->SetRange(ticks.front(), ticks.back());
    axis->SetCustomTickPositions(positions, labels);
    return ticks.back();
}

// Decade ticks (10^k, labelled 1e-3 ...) over [lo, hi] of a log axis; returns the top.
double setDecadeTicks(vtkAxis* axis, double lo, double hi) {
    const std::vector<double> ticks = decadeTicks(lo, hi);
    auto positions = vtkSmartPointer<vtkDoubleArray>::New();
    auto labels = vtkSmartPointer<vtkStringArray>::New();
    for (const double t : ticks) {
        // A log axis places its ticks in its scaled coordinates, log10 of the value.
        positions->InsertNextValue(std::log10(t));
        char text[32];
        std::snprintf(text, sizeof text, "%g", t);
        labels->InsertNextValue(text);
    }
    axis->SetBehavior(vtkAxis::FIXED);
    axis->SetUnscaledRange(ticks.front(), ticks.back());
    axis->SetCustomTickPositions(positions, labels);
    return ticks.back();
}

void fixRange(vtkAxis* axis, double lo, double hi) {
    axis->SetBehavior(vtkAxis::FIXED);
    if (!(hi > lo)) {
        hi = lo + 1.0;
    }
    axis->SetRange(lo, hi);
}

bool sameData(const SpectrumChartData& a, const SpectrumChartData& b) {
    const auto sameCells = [](const std::vector<SpectrumCell>& x,
                              const std::vector<SpectrumCell>& y) {
        return std::equal(x.begin(), x.end(), y.begin(), y.end(), [](const auto& c, const auto& d) {
            return c.low == d.low && c.high == d.high && c.density == d.density;
        });
    };
    return a.w == b.w && a.target == b.target && a.previous == b.previous &&
           sameCells(a.cells, b.cells) && a.bandMin == b.bandMin && a.bandMax == b.bandMax &&
           a.peak == b.peak && a.hs == b.hs && a.hsTarget == b.hsTarget && a.tp == b.tp;
}

bool sameData(const AmplitudeChartData& a, const AmplitudeChartData& b) {
    return a.id == b.id && a.w == b.w && a.theta == b.theta && a.relative == b.relative &&
           a.dw == b.dw && a.amplitude == b.amplitude && a.target == b.target;
}

} // namespace

double amplitudeChartX(double w, double dw, double relative) {
    return w + 0.8 * dw * (relative / kPi);
}

ChartOverlays::ChartOverlays()
    : m_spectrumChart(vtkSmartPointer<vtkChartXY>::New()),
      m_amplitudeChart(vtkSmartPointer<vtkChartXY>::New()),
      m_historyChart(vtkSmartPointer<vtkChartXY>::New()),
      m_background(vtkSmartPointer<vtkRenderer>::New()) {
    m_background->SetLayer(0);
    m_background->SetBackground(0.93, 0.94, 0.96);
    m_background->InteractiveOff();
    for (std::size_t l = 0; l < m_renderers.size(); ++l) {
        m_renderers[l] = vtkSmartPointer<vtkRenderer>::New();
        m_actors[l] = vtkSmartPointer<vtkContextActor>::New();
        m_passes[l] = vtkSmartPointer<detail::CachedLayerPass>::New();
        m_renderers[l]->SetLayer(static_cast<int>(l) + 1);
        m_renderers[l]->InteractiveOff();
        m_renderers[l]->AddActor(m_actors[l]);
        m_passes[l]->setDelegate(vtkSmartPointer<vtkDefaultPass>::New());
        m_renderers[l]->SetPass(m_passes[l]);
    }
    const std::array<std::size_t, 3> layerOf{kChartLayer, kChartLayer, kStripLayer};
    const std::array<vtkChartXY*, 3> charts{m_spectrumChart, m_amplitudeChart, m_historyChart};
    const std::array<const char*, 3> titles{
        "Spectrum\n", "Component amplitudes\ndirections spread in bin", "Hs (m)\ntarget dashed"};
    for (std::size_t i = 0; i < m_backdrops.size(); ++i) {
        auto& backdrop = m_backdrops[i];
        backdrop = vtkSmartPointer<vtkBlockItem>::New();
        backdrop->GetBrush()->SetColorF(1.0, 1.0, 1.0, 1.0); // opaque
        backdrop->GetPen()->SetColorF(0.55, 0.6, 0.7, 1.0);
        backdrop->GetMouseOverBrush()->SetColorF(1.0, 1.0, 1.0, 1.0);
        m_actors[layerOf[i]]->GetScene()->AddItem(backdrop);
        auto& title = m_titles[i];
        title = vtkSmartPointer<vtkBlockItem>::New();
        title->SetLabel(titles[i]);
        title->GetBrush()->SetColorF(1.0, 1.0, 1.0, 0.0);
        title->GetMouseOverBrush()->SetColorF(1.0, 1.0, 1.0, 0.0);
        title->GetPen()->SetLineType(vtkPen::NO_PEN);
        vtkTextProperty* text = title->GetLabelProperties();
        text->SetFontSize(12);
        text->SetBold(true);
        text->SetColor(0.0, 0.0, 0.0);
        text->SetJustificationToCentered();
        text->SetVerticalJustificationToCentered();
        m_actors[layerOf[i]]->GetScene()->AddItem(title);
    }
    for (std::size_t i = 0; i < charts.size(); ++i) {
        m_actors[layerOf[i]]->GetScene()->AddItem(charts[i]);
    }
    buildSpectrumChart();
    buildAmplitudeChart();
    buildHistoryChart();
    layout(1280, 260);
}

ChartOverlays::~ChartOverlays() = default;

void ChartOverlays::attach(vtkRenderWindow* window) {
    window->SetNumberOfLayers(3);
    window->AddRenderer(m_background);
    for (auto& renderer : m_renderers) {
        window->AddRenderer(renderer);
    }
}

std::array<vtkRenderer*, 2> ChartOverlays::renderers() const {
    return {m_renderers[0], m_renderers[1]};
}
vtkChartXY* ChartOverlays::spectrumChart() const {
    return m_spectrumChart;
}
vtkChartXY* ChartOverlays::amplitudeChart() const {
    return m_amplitudeChart;
}
vtkChartXY* ChartOverlays::historyChart() const {
    return m_historyChart;
}
int ChartOverlays::chartRenders() const {
    return m_passes[0]->delegateRenders() + m_passes[1]->delegateRenders();
}
double ChartOverlays::chartRenderSeconds() const {
    return m_passes[0]->delegateSeconds() + m_passes[1]->delegateSeconds();
}

void ChartOverlays::chartsChanged() {
    // Regions of a layer must not overlap (an overlap would be composited twice).
    const auto region = [](const vtkRectf& r) {
        const auto x = static_cast<int>(std::floor(r.GetX()));
        const auto y = static_cast<int>(std::floor(r.GetY()));
        return std::array<int, 4>{x, y, static_cast<int>(std::ceil(r.GetX() + r.GetWidth())) - x,
                                  static_cast<int>(std::ceil(r.GetY() + r.GetHeight())) - y};
    };
    std::vector<std::array<int, 4>> charts;
    if (m_spectrumVisible) {
        charts.push_back(region(m_panels[0]));
    }
    std::vector<std::array<int, 4>> strip;
    if (m_amplitudesVisible) {
        charts.push_back(region(m_panels[1]));
        strip.push_back(region(m_panels[2]));
    }
    m_passes[kChartLayer]->setRegions(std::move(charts));
    m_passes[kStripLayer]->setRegions(std::move(strip));
    for (auto& pass : m_passes) {
        pass->invalidate();
    }
    ++m_generation;
}

void ChartOverlays::buildSpectrumChart() {
    styleChart(m_spectrumChart, "w (rad/s)", "S (m^2 s/rad)");
    m_curves = makeTable({"w", "target S(w)", "previous S(w)"});
    m_steps = makeTable({"w", "base", "live sum a^2/(2 dw)"});
    m_bandMarks = makeTable({"x", "simulated band"});
    m_peakMark = makeTable({"x", "peak w_p"});

    auto* steps = static_cast<vtkPlotArea*>(m_spectrumChart->AddPlot(vtkChart::AREA));
    steps->SetInputData(m_steps);
    steps->SetInputArray(0, "w");
    steps->SetInputArray(1, "base");
    steps->SetInputArray(2, "live sum a^2/(2 dw)");
    steps->SetColor(70, 130, 220, 200);
    steps->SetLabel("live (cells)");

    vtkPlot* previous = m_spectrumChart->AddPlot(vtkChart::LINE);
    previous->SetInputData(m_curves, 0, 2);
    previous->SetColor(140, 140, 140, 255);
    previous->GetPen()->SetLineType(vtkPen::DASH_LINE);
    previous->SetWidth(2.0F);
    previous->SetLabel("before");

    vtkPlot* target = m_spectrumChart->AddPlot(vtkChart::LINE);
    target->SetInputData(m_curves, 0, 1);
    target->SetColor(20, 20, 20, 255);
    target->SetWidth(2.0F);
    target->SetLabel("target");

    vtkPlot* band = m_spectrumChart->AddPlot(vtkChart::LINE);
    band->SetInputData(m_bandMarks, 0, 1);
    band->SetColor(30, 150, 70, 255);
    band->GetPen()->SetLineType(vtkPen::DOT_LINE);
    band->SetWidth(1.5F);
    band->SetLabel("band");

    vtkPlot* peak = m_spectrumChart->AddPlot(vtkChart::LINE);
    peak->SetInputData(m_peakMark, 0, 1);
    peak->SetColor(220, 40, 40, 255);
    peak->SetWidth(1.5F);
    peak->SetLabel("peak w_p");
}

void ChartOverlays::buildAmplitudeChart() {
    styleChart(m_amplitudeChart, "w (rad/s)", "a (m)");
    m_targets = makeTable({"x", "target"});
    vtkPlot* targets = m_amplitudeChart->AddPlot(vtkChart::POINTS);
    targets->SetInputData(m_targets, 0, 1);
    targets->SetColor(0, 0, 0, 255);
    targets->SetLabel("target");
    static_cast<vtkPlotPoints*>(targets)->SetMarkerStyle(vtkPlotPoints::PLUS);
    static_cast<vtkPlotPoints*>(targets)->SetMarkerSize(7.0F);
    for (std::size_t s = 0; s < kStateColours.size(); ++s) {
        auto table = makeTable({"x", kStateLabels[s]});
        vtkPlot* plot = m_amplitudeChart->AddPlot(vtkChart::POINTS);
        plot->SetInputData(table, 0, 1);
        plot->SetColor(kStateColours[s][0], kStateColours[s][1], kStateColours[s][2], 255);
        plot->SetLabel(kStateLabels[s]);
        static_cast<vtkPlotPoints*>(plot)->SetMarkerStyle(kStateMarkers[s]);
        static_cast<vtkPlotPoints*>(plot)->SetMarkerSize(5.0F);
        m_stateTables.push_back(table);
    }
}

void ChartOverlays::buildHistoryChart() {
    styleChart(m_historyChart, "t (s)", "");
    m_historyChart->SetShowLegend(false);
    m_history = makeTable({"t", "Hs components", "Hs target"});
    vtkPlot* target = m_historyChart->AddPlot(vtkChart::LINE);
    target->SetInputData(m_history, 0, 2);
    target->SetColor(20, 20, 20, 255);
    target->GetPen()->SetLineType(vtkPen::DASH_LINE);
    target->SetWidth(2.0F);
    target->SetLabel("Hs target");
    vtkPlot* live = m_historyChart->AddPlot(vtkChart::LINE);
    live->SetInputData(m_history, 0, 1);
    live->SetColor(70, 130, 220, 255);
    live->SetWidth(2.0F);
    live->SetLabel("Hs components");
}

void ChartOverlays::layout(int width, int height) {
    constexpr float kNarrowChart = 320.0F; // pixels
    const float w = static_cast<float>(std::max(width, 100));
    const float h = static_cast<float>(std::max(height, 60));
    const float margin = 4.0F;
    // Shares of the width: the spectrum and the amplitudes (each with its legend) the most, the
    // strip (no legend) the least.
    std::array<float, 3> share{0.40F, 0.42F, 0.18F};
    if (!m_amplitudesVisible) {
        share = {1.0F, 0.0F, 0.0F};
    } else if (!m_spectrumVisible) {
        share = {0.0F, 0.6F, 0.4F};
    }
    if (m_alone >= 0) {
        share = {0.0F, 0.0F, 0.0F};
        share.at(static_cast<std::size_t>(m_alone)) = 1.0F;
        for (std::size_t i = 0; i < share.size(); ++i) {
            const bool shown = share[i] > 0.0F;
            (i == 0   ? m_spectrumChart
             : i == 1 ? m_amplitudeChart
                      : m_historyChart)
                ->SetVisible(shown);
            m_backdrops[i]->SetVisible(shown);
            m_titles[i]->SetVisible(shown);
        }
    }
    const std::array<vtkChartXY*, 3> charts{m_spectrumChart, m_amplitudeChart, m_historyChart};
    float x = margin;
    const float usable = w - margin * 4.0F;
    for (std::size_t i = 0; i < charts.size(); ++i) {
        const float cw = std::max(share[i] * usable, 1.0F);
        const vtkRectf panel(x, margin, cw, h - 2.0F * margin);
        m_panels[i] = panel;
        m_backdrops[i]->SetDimensions(panel.GetX(), panel.GetY(), panel.GetWidth(),
                                      panel.GetHeight());
        m_titles[i]->SetDimensions(panel.GetX(), panel.GetY() + panel.GetHeight() - kTitleHeight,
                                   panel.GetWidth(), kTitleHeight);
        charts[i]->SetSize(vtkRectf(panel.GetX(), panel.GetY(), panel.GetWidth(),
                                    std::max(panel.GetHeight() - kTitleHeight, 1.0F)));
        // A point smaller on a narrow chart (a 1024 px window), so that the legend stays about a
        // quarter of it.
        charts[i]->GetLegend()->GetLabelProperties()->SetFontSize(cw < kNarrowChart ? 8 : 9);
        if (share[i] > 0.0F) {
            x += cw + margin;
        }
    }
    m_viewWidth = w;
    m_viewHeight = h;
    chartsChanged();
}

void ChartOverlays::setSpectrumVisible(bool visible) {
    if (visible == m_spectrumVisible) {
        return;
    }
    m_spectrumVisible = visible;
    m_spectrumChart->SetVisible(visible);
    m_backdrops[0]->SetVisible(visible);
    m_titles[0]->SetVisible(visible);
    layout(static_cast<int>(m_viewWidth), static_cast<int>(m_viewHeight));
}

void ChartOverlays::setAmplitudesVisible(bool visible) {
    if (visible == m_amplitudesVisible) {
        return;
    }
    m_amplitudesVisible = visible;
    m_amplitudeChart->SetVisible(visible);
    m_historyChart->SetVisible(visible);
    for (std::size_t i : {1, 2}) {
        m_backdrops[i]->SetVisible(visible);
        m_titles[i]->SetVisible(visible);
    }
    layout(static_cast<int>(m_viewWidth), static_cast<int>(m_viewHeight));
}

void ChartOverlays::setSpectrumLogScale(bool log) {
    if (log == m_logScale) {
        return;
    }
    m_logScale = log;
    m_spectrumChart->GetAxis(vtkAxis::LEFT)->SetLogScale(log);
    if (m_hasSpectrum) {
        fillSpectrum();
    }
}

void ChartOverlays::setSpectrumAxis(SpectrumAxis axis) {
    if (axis == m_axis) {
        return;
    }
    m_axis = axis;
    if (m_hasSpectrum) {
        fillSpectrum();
    }
}

void ChartOverlays::setSpectrum(const SpectrumChartData& data) {
    if (m_hasSpectrum && sameData(data, m_spectrum)) {
        return;
    }
    m_spectrum = data;
    m_hasSpectrum = true;
    fillSpectrum();
}

void ChartOverlays::fillSpectrum() {
    const SpectrumChartData& data = m_spectrum;
    const SpectrumOnAxis shownData = spectrumOnAxis(data, m_axis);
    double yMax = 0.0;
    for (const std::vector<double>* curve :
         {&shownData.target, &shownData.previous, &shownData.steps.y}) {
        for (const double v : *curve) {
            yMax = std::max(yMax, v);
        }
    }
    vtkAxis* yAxis = m_spectrumChart->GetAxis(vtkAxis::LEFT);
    double bottom = 0.0;
    double top = 0.0;
    if (m_logScale) {
        // Decades from kLogDecades below the top; zeros are drawn just under the axis' bottom.
        const double upper = yMax > 0.0 ? std::pow(10.0, std::ceil(std::log10(yMax))) : 1.0;
        top = setDecadeTicks(yAxis, upper * std::pow(10.0, -kLogDecades), upper);
        bottom = top * std::pow(10.0, -kLogDecades);
    } else {
        top = setRoundTicks(yAxis, 0.0, yMax > 0.0 ? yMax : 1.0);
    }
    const double floor = m_logScale ? 0.5 * bottom : 0.0;
    const auto shown = [floor](double v) { return std::max(v, floor); };

    const auto samples = static_cast<vtkIdType>(shownData.x.size());
    setRows(m_curves, samples);
    for (vtkIdType i = 0; i < samples; ++i) {
        const auto u = static_cast<std::size_t>(i);
        // Without a transition the previous curve is drawn under the target, hidden by it.
        const double target = shownData.target[u];
        const double previous = shownData.previous.empty() ? target : shownData.previous[u];
        setValue(m_curves, i, 0, shownData.x[u]);
        setValue(m_curves, i, 1, shown(target));
        setValue(m_curves, i, 2, shown(previous));
    }
    const StepOutline& steps = shownData.steps;
    const auto corners = static_cast<vtkIdType>(steps.x.size());
    setRows(m_steps, corners);
    for (vtkIdType i = 0; i < corners; ++i) {
        const auto u = static_cast<std::size_t>(i);
        setValue(m_steps, i, 0, steps.x[u]);
        setValue(m_steps, i, 1, shown(0.0));
        setValue(m_steps, i, 2, shown(steps.y[u]));
    }
    const double low = shown(bottom);
    setRows(m_bandMarks, 4);
    const std::array<double, 4> bandX{shownData.bandLow, shownData.bandLow, shownData.bandHigh,
                                      shownData.bandHigh};
    const std::array<double, 4> bandY{low, top, top, low};
    for (vtkIdType i = 0; i < 4; ++i) {
        setValue(m_bandMarks, i, 0, bandX[static_cast<std::size_t>(i)]);
        setValue(m_bandMarks, i, 1, bandY[static_cast<std::size_t>(i)]);
    }
    setRows(m_peakMark, 2);
    setValue(m_peakMark, 0, 0, shownData.peak);
    setValue(m_peakMark, 0, 1, low);
    setValue(m_peakMark, 1, 0, shownData.peak);
    setValue(m_peakMark, 1, 1, top);
    for (vtkTable* table : {m_curves.Get(), m_steps.Get(), m_bandMarks.Get(), m_peakMark.Get()}) {
        table->Modified();
    }
    vtkAxis* xAxis = m_spectrumChart->GetAxis(vtkAxis::BOTTOM);
    setRoundTicks(xAxis, 0.0, shownData.xTop);
    xAxis->SetTitle(spectrumAxisTitle(m_axis));
    yAxis->SetTitle(spectrumDensityTitle(m_axis));
    static constexpr std::array<const char*, 3> kPeakLabels{"peak w_p", "peak f_p", "peak T_p"};
    m_spectrumChart->GetPlot(kPeakPlot)->SetLabel(kPeakLabels.at(static_cast<std::size_t>(m_axis)));

    m_titles[0]->SetLabel("Spectrum\n" + hsSummary(data));
    m_passes[kChartLayer]->invalidate();
    ++m_generation;
}

void ChartOverlays::setAmplitudes(const AmplitudeChartData& data) {
    if (m_hasAmplitudes && sameData(data, m_amplitudes)) {
        return;
    }
    m_amplitudes = data;
    m_hasAmplitudes = true;
    const std::size_t n = data.w.size();
    std::array<vtkIdType, 4> counts{};
    m_plotOrder.assign(n, 0);
    m_plotRow.assign(n, 0);
    double aMax = 0.0;
    for (std::size_t c = 0; c < n; ++c) {
        const auto state = static_cast<int>(componentState(data.amplitude[c], data.target[c]));
        m_plotOrder[c] = state;
        m_plotRow[c] = static_cast<int>(counts[static_cast<std::size_t>(state)]++);
        aMax = std::max({aMax, data.amplitude[c], data.target[c]});
    }
    for (std::size_t s = 0; s < m_stateTables.size(); ++s) {
        setRows(m_stateTables[s], counts[s]);
    }
    setRows(m_targets, static_cast<vtkIdType>(n));
    double xMin = 1e300;
    double xMax = 0.0;
    for (std::size_t c = 0; c < n; ++c) {
        const double x = amplitudeChartX(data.w[c], data.dw[c], data.relative[c]);
        vtkTable* table = m_stateTables[static_cast<std::size_t>(m_plotOrder[c])];
        setValue(table, m_plotRow[c], 0, x);
        setValue(table, m_plotRow[c], 1, data.amplitude[c]);
        setValue(m_targets, static_cast<vtkIdType>(c), 0, x);
        setValue(m_targets, static_cast<vtkIdType>(c), 1, data.target[c]);
        xMin = std::min(xMin, data.w[c] - data.dw[c]);
        xMax = std::max(xMax, data.w[c] + data.dw[c]);
    }
    for (auto& table : m_stateTables) {
        table->Modified();
    }
    m_targets->Modified();
    if (n == 0) {
        xMin = 0.0;
        xMax = 1.0;
    }
    setRoundTicks(m_amplitudeChart->GetAxis(vtkAxis::BOTTOM), std::max(0.0, xMin), xMax);
    setRoundTicks(m_amplitudeChart->GetAxis(vtkAxis::LEFT), 0.0, aMax > 0.0 ? aMax : 1.0);
    m_passes[kChartLayer]->invalidate();
    ++m_generation;
}

std::vector<double> ChartOverlays::plottedAmplitudes() const {
    std::vector<double> values(m_plotOrder.size());
    for (std::size_t c = 0; c < values.size(); ++c) {
        vtkTable* table = m_stateTables[static_cast<std::size_t>(m_plotOrder[c])];
        values[c] = table->GetValue(m_plotRow[c], 1).ToDouble();
    }
    return values;
}

void ChartOverlays::setHistory(const HsHistoryData& data) {
    if (m_hasHistory && data.t == m_historyData.t && data.hs == m_historyData.hs &&
        data.hsTarget == m_historyData.hsTarget) {
        return;
    }
    m_historyData = data;
    m_hasHistory = true;
    const auto samples = static_cast<vtkIdType>(data.t.size());
    // A single sample is drawn as a flat segment (a line needs two points).
    const vtkIdType n = samples == 1 ? 2 : samples;
    setRows(m_history, n);
    double yMax = 0.0;
    for (vtkIdType i = 0; i < n; ++i) {
        const auto u = static_cast<std::size_t>(std::min(i, samples - 1));
        setValue(m_history, i, 0, data.t[u]);
        setValue(m_history, i, 1, data.hs[u]);
        setValue(m_history, i, 2, data.hsTarget[u]);
        yMax = std::max({yMax, data.hs[u], data.hsTarget[u]});
    }
    m_history->Modified();
    const double t1 = n > 0 ? data.t.back() : 1.0;
    const double t0 = n > 0 ? data.t.front() : 0.0;
    fixRange(m_historyChart->GetAxis(vtkAxis::BOTTOM), t0, std::max(t1, t0 + 1.0));
    setRoundTicks(m_historyChart->GetAxis(vtkAxis::LEFT), 0.0, yMax > 0.0 ? yMax : 1.0);
    m_passes[kStripLayer]->invalidate();
    ++m_generation;
}

} // namespace seastate::vis
