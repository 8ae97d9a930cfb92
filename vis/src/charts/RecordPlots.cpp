// The two charts of seastate stats --plot, drawn by vtkChartXY in an offscreen context view.
#include <seastate/core/common/Limits.h>
#include <seastate/vis/charts/RecordPlots.h>
#include <seastate/vis/scene/RenderUtils.h>

#include <vtkAxis.h>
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
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace seastate::vis {
namespace {

constexpr unsigned char kBlue[3] = {31, 119, 180};
constexpr unsigned char kBlack[3] = {20, 20, 20};
constexpr unsigned char kGrey[3] = {90, 90, 90};
constexpr unsigned char kGreen[3] = {44, 160, 44};

/// A table of named columns of equal length.
vtkSmartPointer<vtkTable>
makeTable(const std::vector<std::pair<const char*, std::vector<double>>>& columns) {
    auto table = vtkSmartPointer<vtkTable>::New();
    for (const auto& [name, values] : columns) {
        vtkNew<vtkDoubleArray> column;
        column->SetName(name);
        column->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
        for (std::size_t i = 0; i < values.size(); ++i) {
            column->SetValue(static_cast<vtkIdType>(i), values[i]);
        }
        table->AddColumn(column);
    }
    return table;
}

vtkPlot* addLine(vtkChartXY* chart, vtkTable* table, int y, const unsigned char rgb[3],
                 float width) {
    vtkPlot* plot = chart->AddPlot(vtkChart::LINE);
    plot->SetInputData(table, 0, y);
    plot->SetColor(rgb[0], rgb[1], rgb[2], 255);
    plot->SetWidth(width);
    return plot;
}

/// "%.3g" of a value.
std::string threeDigits(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

/// The titles, fonts and legend of a record chart.
void styleChart(vtkChartXY* chart, const char* title, const char* xTitle, const char* yTitle) {
    chart->SetTitle(title);
    chart->GetTitleProperties()->SetFontSize(18);
    chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(xTitle);
    chart->GetAxis(vtkAxis::LEFT)->SetTitle(yTitle);
    for (const int axis : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
        chart->GetAxis(axis)->GetTitleProperties()->SetFontSize(15);
        chart->GetAxis(axis)->GetLabelProperties()->SetFontSize(13);
    }
    chart->SetShowLegend(true);
    chart->GetLegend()->GetLabelProperties()->SetFontSize(13);
}

/// Renders `chart` alone on `view`'s white page and writes it to `path`.
void renderChart(vtkContextView* view, vtkChartXY* chart, const std::string& path) {
    view->GetScene()->ClearItems();
    view->GetScene()->AddItem(chart);
    writePng(captureImage(view->GetRenderWindow()), path);
}

} // namespace

vtkSmartPointer<vtkChartXY> makeRecordSpectrumChart(const core::RecordStatistics& s,
                                                    const RecordTarget* target) {
    if (s.frequency.empty() || s.frequency.size() != s.density.size()) {
        throw std::runtime_error("the record has no spectrum to plot");
    }
    auto spectrum = vtkSmartPointer<vtkChartXY>::New();
    double peak = 0.0;
    for (const double value : s.density) {
        peak = std::max(peak, value);
    }
    // The chi-square band first (behind), then the estimate.
    if (s.densityLow.size() == s.density.size() && s.densityHigh.size() == s.density.size()) {
        const std::string label = threeDigits(100.0 * core::limits::kSpectrumConfidence) +
                                  " % band (" + threeDigits(s.dof) + " dof)";
        const auto band = makeTable(
            {{"f (Hz)", s.frequency}, {"low", s.densityLow}, {label.c_str(), s.densityHigh}});
        vtkPlot* area = spectrum->AddPlot(vtkChart::AREA);
        area->SetInputData(band);
        area->SetInputArray(0, "f (Hz)");
        area->SetInputArray(1, "low");
        area->SetInputArray(2, label.c_str());
        area->SetColor(kBlue[0], kBlue[1], kBlue[2], 60);
        area->SetLabel(label);
    }
    const auto welch = makeTable({{"f (Hz)", s.frequency}, {"Welch S(f)", s.density}});
    addLine(spectrum, welch, 1, kBlue, 2.0F);
    // The sea's target, dashed, as the GUI's gauge spectra draw it.
    if (target != nullptr && !target->frequency.empty() &&
        target->frequency.size() == target->density.size()) {
        const std::string label = target->label.empty() ? "target S(f)" : target->label;
        const auto curve =
            makeTable({{"f (Hz)", target->frequency}, {label.c_str(), target->density}});
        vtkPlot* line = addLine(spectrum, curve, 1, kBlack, 2.0F);
        line->GetPen()->SetLineType(vtkPen::DASH_LINE);
        for (const double value : target->density) {
            peak = std::max(peak, value);
        }
    }
    // Up to where the density has fallen below 1 % of its peak for good (the tail to the Nyquist
    // frequency is empty and would squeeze the sea into a corner), with a margin.
    double fMax = s.frequency.back();
    for (std::size_t i = s.density.size(); i-- > 0;) {
        if (s.density[i] > 0.01 * peak) {
            fMax = std::min(s.frequency.back(), 1.5 * s.frequency[i]);
            break;
        }
    }
    spectrum->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
    spectrum->GetAxis(vtkAxis::BOTTOM)->SetRange(0.0, fMax);
    if (s.tpResolved) {
        const double fp = s.tp > 0.0 ? 1.0 / s.tp : 0.0;
        const auto tp = makeTable({{"f", {fp, fp}}, {"peak (Tp)", {0.0, peak}}});
        addLine(spectrum, tp, 1, kGrey, 1.0F);
    }
    const std::string spectrumTitle =
        "Welch spectrum: Hm0 " + threeDigits(s.hm0) + " m, " +
        (s.tpResolved
             ? "Tp " + threeDigits(s.tp) + " s"
             : std::string("Tp not resolved (record under ") +
                   threeDigits(core::limits::kResolvedRecordPeakPeriods) + " peak periods)") +
        ", df " + threeDigits(s.df) + " Hz";
    styleChart(spectrum, spectrumTitle.c_str(), "f (Hz)", "S(f) (m^2/Hz)");
    return spectrum;
}

void writeRecordPlots(const core::RecordStatistics& s, const std::string& spectrumPath,
                      const std::string& heightsPath, const RecordTarget* target) {
    if (s.frequency.empty() || s.frequency.size() != s.density.size()) {
        throw std::runtime_error("the record has no spectrum to plot");
    }
    // One window for both charts: an X server started without -noreset (xvfb-run's default)
    // resets when its last client leaves, and a second window opened then cannot reach it.
    const vtkSmartPointer<vtkRenderWindow> window =
        makeOffscreenWindow(kRecordPlotWidth, kRecordPlotHeight);
    vtkNew<vtkContextView> view;
    view->SetRenderWindow(window);
    view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);

    const vtkSmartPointer<vtkChartXY> spectrum = makeRecordSpectrumChart(s, target);
    renderChart(view, spectrum, spectrumPath);

    vtkNew<vtkChartXY> heights;
    // Every wave at its rank: P(H > H_i) ~ (i - 1/2) / N for the i-th highest of N, on a log
    // axis so that the tail, where Rayleigh is tested, is visible; Rayleigh exp(-2 x^2) beside.
    const auto ranked = [](const std::vector<double>& values, double reference) {
        std::vector<double> x, p;
        const auto n = static_cast<double>(values.size());
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (values[i] > 0.0 && reference > 0.0) {
                x.push_back(values[i] / reference);
                p.push_back((static_cast<double>(i) + 0.5) / n);
            }
        }
        return std::pair{x, p};
    };
    const auto [hx, hp] = ranked(s.waveHeights, s.hs);
    const auto [cx, cp] = ranked(s.crestHeights, 0.5 * s.hs);
    double top = 2.0;
    for (const double v : hx) {
        top = std::max(top, v);
    }
    for (const double v : cx) {
        top = std::max(top, v);
    }
    const double floor = s.waveHeights.empty() ? 1e-3 : 0.5 / static_cast<double>(s.waves);
    std::vector<double> x;
    std::vector<double> rayleigh;
    constexpr int kCurvePoints = 120;
    for (int i = 0; i <= kCurvePoints; ++i) {
        const double level = top * i / kCurvePoints;
        const double value = std::exp(-2.0 * level * level);
        if (value < 0.3 * floor) {
            break;
        }
        x.push_back(level);
        rayleigh.push_back(value);
    }
    const auto curve = makeTable({{"x", x}, {"Rayleigh exp(-2 x^2)", rayleigh}});
    addLine(heights, curve, 1, kGrey, 2.0F);
    for (const auto& [xs, ps, label, colour] :
         {std::tuple{hx, hp, "waves P(H > x Hs)", kBlue},
          std::tuple{cx, cp, "crests P(C > x Hs/2)", kGreen}}) {
        if (xs.empty()) {
            continue;
        }
        const auto table = makeTable({{"x", xs}, {label, ps}});
        vtkPlot* points = heights->AddPlot(vtkChart::POINTS);
        points->SetInputData(table, 0, 1);
        points->SetColor(colour[0], colour[1], colour[2], 255);
        if (auto* marks = vtkPlotPoints::SafeDownCast(points)) {
            marks->SetMarkerStyle(vtkPlotPoints::CIRCLE);
            marks->SetMarkerSize(6.0F);
        }
    }
    vtkAxis* probability = heights->GetAxis(vtkAxis::LEFT);
    probability->SetLogScale(true);
    probability->SetBehavior(vtkAxis::FIXED);
    probability->SetUnscaledRange(0.3 * floor, 1.0);
    heights->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
    heights->GetAxis(vtkAxis::BOTTOM)->SetRange(0.0, top * 1.05);
    const std::string heightsTitle = "Heights against Rayleigh: " + std::to_string(s.waves) +
                                     " waves, Hs " + threeDigits(s.hs) + " m";
    styleChart(heights, heightsTitle.c_str(), "x (H / Hs, or C / (Hs/2))",
               "probability of exceedance (log)");
    renderChart(view, heights, heightsPath);
}

} // namespace seastate::vis
