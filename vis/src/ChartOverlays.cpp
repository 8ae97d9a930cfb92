// The spectrum, amplitude and Hs charts of the 3D view, in vtkContextActors on renderer layers 1
// and 2.
#include "CachedLayerPass.h"

#include <seastate/vis/ChartOverlays.h>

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
#include <vtkPlotBar.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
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

constexpr double kPi = 3.14159265358979323846;

// VTK's 2D device caches the textures of 50 strings; more strings on screen than that are
// re-rendered with FreeType every frame (measured: it doubled the overlays' cost). So the charts
// keep to about 40 strings: three ticks on value axes, no legend on the Hs strip.
constexpr int kValueTicks = 3;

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

void styleChart(vtkChartXY* chart, const char* title, const char* xTitle, const char* yTitle) {
    chart->SetAutoSize(false);
    chart->SetTitle(title);
    chart->GetTitleProperties()->SetFontSize(13);
    chart->GetTitleProperties()->SetBold(true);
    // vtkChartXY offsets its own background from the chart's rectangle; a block item behind the
    // chart (see ChartOverlays::layout) gives the backdrop instead.
    chart->GetBackgroundBrush()->SetColorF(1.0, 1.0, 1.0, 0.0);
    for (int axisIndex : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
        vtkAxis* axis = chart->GetAxis(axisIndex);
        axis->GetLabelProperties()->SetFontSize(11);
        axis->GetTitleProperties()->SetFontSize(11);
        axis->GetTitleProperties()->SetBold(false);
        axis->SetGridVisible(false);
    }
    chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(xTitle);
    chart->GetAxis(vtkAxis::LEFT)->SetTitle(yTitle);
    chart->GetAxis(vtkAxis::LEFT)->SetNumberOfTicks(kValueTicks);
    chart->SetShowLegend(true);
    chart->GetLegend()->GetLabelProperties()->SetFontSize(10);
    chart->GetLegend()->GetBrush()->SetColorF(1.0, 1.0, 1.0, 0.6);
    chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
    chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
}

void fixRange(vtkAxis* axis, double lo, double hi) {
    axis->SetBehavior(vtkAxis::FIXED);
    if (!(hi > lo)) {
        hi = lo + 1.0;
    }
    axis->SetRange(lo, hi);
}

// A "nice" upper axis bound at or above v: 1, 2 or 5 times a power of ten.
double niceCeil(double v) {
    if (!(v > 0.0) || !std::isfinite(v)) {
        return 1.0;
    }
    const double decade = std::pow(10.0, std::floor(std::log10(v)));
    for (const double step : {1.0, 2.0, 2.5, 5.0, 10.0}) {
        if (step * decade >= v) {
            return step * decade;
        }
    }
    return 10.0 * decade;
}

constexpr std::array<std::array<unsigned char, 3>, 4> kStateColours{{
    {{50, 100, 200}}, // steady: blue
    {{20, 160, 60}},  // growing: green
    {{235, 150, 20}}, // approaching: orange
    {{210, 30, 40}},  // dying: red
}};
constexpr std::array<const char*, 4> kStateLabels{"steady", "growing", "approaching", "dying"};

bool sameData(const SpectrumChartData& a, const SpectrumChartData& b) {
    return a.w == b.w && a.target == b.target && a.previous == b.previous && a.binW == b.binW &&
           a.effective == b.effective && a.barWidth == b.barWidth && a.bandMin == b.bandMin &&
           a.bandMax == b.bandMax && a.peak == b.peak && a.hs == b.hs && a.hsTarget == b.hsTarget &&
           a.tp == b.tp;
}

bool sameData(const AmplitudeChartData& a, const AmplitudeChartData& b) {
    return a.w == b.w && a.relative == b.relative && a.dw == b.dw && a.amplitude == b.amplitude &&
           a.target == b.target;
}

} // namespace

ComponentState classifyComponent(double amplitude, double target, double tolerance) {
    if (target <= 0.0) {
        return amplitude > 0.0 ? ComponentState::Dying : ComponentState::Steady;
    }
    if (std::abs(amplitude - target) <= tolerance) {
        return ComponentState::Steady;
    }
    return amplitude < target ? ComponentState::Growing : ComponentState::Approaching;
}

ChartOverlays::ChartOverlays()
    : m_spectrumChart(vtkSmartPointer<vtkChartXY>::New()),
      m_amplitudeChart(vtkSmartPointer<vtkChartXY>::New()),
      m_historyChart(vtkSmartPointer<vtkChartXY>::New()) {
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
    for (std::size_t i = 0; i < m_backdrops.size(); ++i) {
        auto& backdrop = m_backdrops[i];
        backdrop = vtkSmartPointer<vtkBlockItem>::New();
        backdrop->GetBrush()->SetColorF(1.0, 1.0, 1.0, 0.80);
        backdrop->GetPen()->SetColorF(0.55, 0.6, 0.7, 1.0);
        backdrop->GetMouseOverBrush()->SetColorF(1.0, 1.0, 1.0, 0.80);
        m_actors[layerOf[i]]->GetScene()->AddItem(backdrop);
    }
    for (std::size_t i = 0; i < charts.size(); ++i) {
        m_actors[layerOf[i]]->GetScene()->AddItem(charts[i]);
    }
    buildSpectrumChart();
    buildAmplitudeChart();
    buildHistoryChart();
    layout(1280, 800);
}

ChartOverlays::~ChartOverlays() = default;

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
    // Margins for the backdrops' outlines. The charts of the top row share one band across the
    // whole view, as a title wider than its chart overhangs it. Regions of a layer must not
    // overlap (an overlap would be composited twice).
    constexpr float kMargin = 3.0F;
    const auto band = [&](float x0, float y0, float x1, float y1) {
        const auto x = static_cast<int>(std::floor(x0));
        const auto y = static_cast<int>(std::floor(y0));
        return std::array<int, 4>{x, y, static_cast<int>(std::ceil(x1)) - x,
                                  static_cast<int>(std::ceil(y1)) - y};
    };
    std::vector<std::array<int, 4>> top;
    if (m_spectrumVisible || m_amplitudesVisible) {
        top.push_back(band(0.0F, m_rects[0].GetY() - kMargin, m_viewWidth, m_viewHeight));
    }
    std::vector<std::array<int, 4>> strip;
    if (m_amplitudesVisible) {
        const vtkRectf& r = m_rects[2];
        strip.push_back(band(r.GetX() - kMargin, r.GetY() - kMargin,
                             r.GetX() + r.GetWidth() + kMargin,
                             r.GetY() + r.GetHeight() + kMargin));
    }
    m_passes[kChartLayer]->setRegions(std::move(top));
    m_passes[kStripLayer]->setRegions(std::move(strip));
    for (auto& pass : m_passes) {
        pass->invalidate();
    }
}

void ChartOverlays::buildSpectrumChart() {
    styleChart(m_spectrumChart, "Spectrum", "w (rad/s)", "S (m^2 s/rad)");
    m_curves = makeTable({"w", "target S(w)", "previous S(w)"});
    m_bars = makeTable({"w_i", "live sum a^2/(2 dw)"});
    m_bandMarks = makeTable({"x", "simulated band"});
    m_peakMark = makeTable({"x", "peak w_p"});

    vtkPlot* bars = m_spectrumChart->AddPlot(vtkChart::BAR);
    bars->SetInputData(m_bars, 0, 1);
    bars->SetColor(70, 130, 220, 200);
    bars->SetLabel("live sum a^2/(2 dw)");

    vtkPlot* previous = m_spectrumChart->AddPlot(vtkChart::LINE);
    previous->SetInputData(m_curves, 0, 2);
    previous->SetColor(140, 140, 140, 255);
    previous->GetPen()->SetLineType(vtkPen::DASH_LINE);
    previous->SetWidth(2.0F);
    previous->SetLabel("previous wind");

    vtkPlot* target = m_spectrumChart->AddPlot(vtkChart::LINE);
    target->SetInputData(m_curves, 0, 1);
    target->SetColor(20, 20, 20, 255);
    target->SetWidth(2.0F);
    target->SetLabel("target S(w)");

    vtkPlot* band = m_spectrumChart->AddPlot(vtkChart::LINE);
    band->SetInputData(m_bandMarks, 0, 1);
    band->SetColor(30, 150, 70, 255);
    band->GetPen()->SetLineType(vtkPen::DOT_LINE);
    band->SetWidth(1.5F);
    band->SetLabel("simulated band");

    vtkPlot* peak = m_spectrumChart->AddPlot(vtkChart::LINE);
    peak->SetInputData(m_peakMark, 0, 1);
    peak->SetColor(220, 40, 40, 255);
    peak->SetWidth(1.5F);
    peak->SetLabel("peak w_p");
}

void ChartOverlays::buildAmplitudeChart() {
    styleChart(m_amplitudeChart, "Component amplitudes", "w (rad/s), directions spread in bin",
               "a (m)");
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
        static_cast<vtkPlotPoints*>(plot)->SetMarkerStyle(vtkPlotPoints::CIRCLE);
        static_cast<vtkPlotPoints*>(plot)->SetMarkerSize(5.0F);
        m_stateTables.push_back(table);
    }
}

void ChartOverlays::buildHistoryChart() {
    styleChart(m_historyChart, "Hs (m), target dashed", "t (s)", "");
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
    const float w = static_cast<float>(std::max(width, 100));
    const float h = static_cast<float>(std::max(height, 100));
    const float margin = 8.0F;
    const float chartWidth = std::min(0.40F * w, 520.0F);
    const float chartHeight = std::min(0.36F * h, 300.0F);
    const float stripHeight = std::min(0.22F * h, 180.0F);
    // Context coordinates start at the bottom left.
    const std::array<vtkRectf, 3> rects{
        vtkRectf(margin, h - margin - chartHeight, chartWidth, chartHeight),
        vtkRectf(w - margin - chartWidth, h - margin - chartHeight, chartWidth, chartHeight),
        vtkRectf(w - margin - chartWidth, h - 2.0F * margin - chartHeight - stripHeight, chartWidth,
                 stripHeight)};
    const std::array<vtkChartXY*, 3> charts{m_spectrumChart, m_amplitudeChart, m_historyChart};
    for (std::size_t i = 0; i < charts.size(); ++i) {
        charts[i]->SetSize(rects[i]);
        const vtkRectf& r = rects[i];
        m_backdrops[i]->SetDimensions(r.GetX(), r.GetY(), r.GetWidth(), r.GetHeight());
    }
    m_rects = rects;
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
    chartsChanged();
}

void ChartOverlays::setAmplitudesVisible(bool visible) {
    if (visible == m_amplitudesVisible) {
        return;
    }
    m_amplitudesVisible = visible;
    m_amplitudeChart->SetVisible(visible);
    m_historyChart->SetVisible(visible);
    m_backdrops[1]->SetVisible(visible);
    m_backdrops[2]->SetVisible(visible);
    chartsChanged();
}

void ChartOverlays::setSpectrum(const SpectrumChartData& data) {
    if (m_hasSpectrum && sameData(data, m_spectrum)) {
        return;
    }
    m_spectrum = data;
    m_hasSpectrum = true;
    const auto samples = static_cast<vtkIdType>(data.w.size());
    setRows(m_curves, samples);
    double yMax = 0.0;
    for (vtkIdType i = 0; i < samples; ++i) {
        const auto u = static_cast<std::size_t>(i);
        const double target = u < data.target.size() ? data.target[u] : 0.0;
        // Without a transition the previous curve is drawn under the target, hidden by it.
        const double previous = u < data.previous.size() ? data.previous[u] : target;
        setValue(m_curves, i, 0, data.w[u]);
        setValue(m_curves, i, 1, target);
        setValue(m_curves, i, 2, previous);
        yMax = std::max({yMax, target, previous});
    }
    const auto bins = static_cast<vtkIdType>(std::min(data.binW.size(), data.effective.size()));
    setRows(m_bars, bins);
    for (vtkIdType i = 0; i < bins; ++i) {
        const auto u = static_cast<std::size_t>(i);
        setValue(m_bars, i, 0, data.binW[u]);
        setValue(m_bars, i, 1, data.effective[u]);
        yMax = std::max(yMax, data.effective[u]);
    }
    const double top = niceCeil(1.1 * yMax);
    setRows(m_bandMarks, 4);
    const std::array<double, 4> bandX{data.bandMin, data.bandMin, data.bandMax, data.bandMax};
    const std::array<double, 4> bandY{0.0, top, top, 0.0};
    for (vtkIdType i = 0; i < 4; ++i) {
        setValue(m_bandMarks, i, 0, bandX[static_cast<std::size_t>(i)]);
        setValue(m_bandMarks, i, 1, bandY[static_cast<std::size_t>(i)]);
    }
    setRows(m_peakMark, 2);
    setValue(m_peakMark, 0, 0, data.peak);
    setValue(m_peakMark, 0, 1, 0.0);
    setValue(m_peakMark, 1, 0, data.peak);
    setValue(m_peakMark, 1, 1, top);
    for (vtkTable* table : {m_curves.Get(), m_bars.Get(), m_bandMarks.Get(), m_peakMark.Get()}) {
        table->Modified();
    }
    static_cast<vtkPlotBar*>(m_spectrumChart->GetPlot(0))
        ->SetWidth(static_cast<float>(0.8 * data.barWidth));
    const double wTop = data.w.empty() ? 1.0 : data.w.back();
    fixRange(m_spectrumChart->GetAxis(vtkAxis::BOTTOM), 0.0, wTop);
    fixRange(m_spectrumChart->GetAxis(vtkAxis::LEFT), 0.0, top);

    char title[160];
    if (data.tp > 0.0) {
        std::snprintf(title, sizeof title, "Spectrum   Hs %.2f m (target %.2f m)   Tp %.1f s",
                      data.hs, data.hsTarget, data.tp);
    } else {
        std::snprintf(title, sizeof title, "Spectrum   Hs %.2f m (target %.2f m)   calm", data.hs,
                      data.hsTarget);
    }
    m_spectrumChart->SetTitle(title);
    m_passes[kChartLayer]->invalidate();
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
        // 1 % of the target, or 1e-6 m for vanishing ones, counts as arrived: below what the chart
        // can show.
        const double tolerance = std::max(1e-6, 0.01 * data.target[c]);
        const auto state =
            static_cast<int>(classifyComponent(data.amplitude[c], data.target[c], tolerance));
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
        // Directions spread across 80 % of the frequency bin, so each component has its own column.
        const double x = data.w[c] + 0.8 * data.dw[c] * (data.relative[c] / kPi);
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
    fixRange(m_amplitudeChart->GetAxis(vtkAxis::BOTTOM), std::max(0.0, xMin), xMax);
    fixRange(m_amplitudeChart->GetAxis(vtkAxis::LEFT), 0.0, niceCeil(1.1 * aMax));
    m_passes[kChartLayer]->invalidate();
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
    fixRange(m_historyChart->GetAxis(vtkAxis::LEFT), 0.0, niceCeil(1.1 * yMax));
    m_passes[kStripLayer]->invalidate();
}

} // namespace seastate::vis
