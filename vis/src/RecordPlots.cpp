// The two charts of seastate stats --plot, drawn by vtkChartXY in an offscreen context view.
#include <seastate/vis/RecordPlots.h>
#include <seastate/vis/RenderUtils.h>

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
#include <utility>
#include <vector>

namespace seastate::vis {
namespace {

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

/// Renders `chart` alone on a white page of the plot size and writes it to `path`.
void renderChart(vtkChartXY* chart, const char* title, const char* xTitle, const char* yTitle,
                 const std::string& path) {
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
    const vtkSmartPointer<vtkRenderWindow> window =
        makeOffscreenWindow(kRecordPlotWidth, kRecordPlotHeight);
    vtkNew<vtkContextView> view;
    view->SetRenderWindow(window);
    view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
    view->GetScene()->AddItem(chart);
    writePng(captureImage(window), path);
}

} // namespace

void writeRecordPlots(const core::RecordStatistics& s, const std::string& spectrumPath,
                      const std::string& heightsPath) {
    if (s.frequency.empty() || s.frequency.size() != s.density.size()) {
        throw std::runtime_error("the record has no spectrum to plot");
    }
    static constexpr unsigned char kBlue[3] = {31, 119, 180};
    static constexpr unsigned char kGrey[3] = {90, 90, 90};
    static constexpr unsigned char kGreen[3] = {44, 160, 44};

    vtkNew<vtkChartXY> spectrum;
    double peak = 0.0;
    for (const double value : s.density) {
        peak = std::max(peak, value);
    }
    const auto welch = makeTable({{"f (Hz)", s.frequency}, {"Welch S(f)", s.density}});
    addLine(spectrum, welch, 1, kBlue, 2.0F);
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
    const double fp = s.tp > 0.0 ? 1.0 / s.tp : 0.0;
    const auto tp = makeTable({{"f", {fp, fp}}, {"peak (Tp)", {0.0, peak}}});
    addLine(spectrum, tp, 1, kGrey, 1.0F);
    const std::string spectrumTitle =
        "Welch spectrum: Hm0 " + threeDigits(s.hm0) + " m, Tp " + threeDigits(s.tp) + " s";
    renderChart(spectrum, spectrumTitle.c_str(), "f (Hz)", "S(f) (m^2/Hz)", spectrumPath);

    vtkNew<vtkChartXY> heights;
    const auto column = [](const std::vector<core::Exceedance>& list, double core::Exceedance::*m) {
        std::vector<double> values;
        for (const core::Exceedance& e : list) {
            values.push_back(e.*m);
        }
        return values;
    };
    // Rayleigh as a smooth curve over the levels' range, the observed shares at their levels.
    std::vector<double> x;
    std::vector<double> rayleigh;
    const double top = s.heights.empty() ? 2.0 : s.heights.back().level;
    constexpr int kCurvePoints = 60;
    for (int i = 0; i <= kCurvePoints; ++i) {
        x.push_back(top * i / kCurvePoints);
        rayleigh.push_back(std::exp(-2.0 * x.back() * x.back()));
    }
    const auto curve = makeTable({{"x", x}, {"Rayleigh exp(-2 x^2)", rayleigh}});
    addLine(heights, curve, 1, kGrey, 2.0F);
    const auto waves =
        makeTable({{"x", column(s.heights, &core::Exceedance::level)},
                   {"waves P(H > x Hs)", column(s.heights, &core::Exceedance::observed)},
                   {"crests P(C > x Hs/2)", column(s.crests, &core::Exceedance::observed)}});
    for (const auto& [index, colour] : {std::pair{1, kBlue}, {2, kGreen}}) {
        auto* line = vtkPlotLine::SafeDownCast(addLine(heights, waves, index, colour, 2.5F));
        if (line != nullptr) {
            line->SetMarkerStyle(vtkPlotPoints::CIRCLE);
            line->SetMarkerSize(9.0F);
        }
    }
    const std::string heightsTitle = "Heights against Rayleigh: " + std::to_string(s.waves) +
                                     " waves, Hs " + threeDigits(s.hs) + " m";
    renderChart(heights, heightsTitle.c_str(), "x (H / Hs, or C / (Hs/2))",
                "probability of exceedance", heightsPath);
}

} // namespace seastate::vis
