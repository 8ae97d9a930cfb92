// The charts of `seastate stats --plot` (vis/RecordPlots): the Welch spectrum chart holds the
// chi-square band, whose bounds are checked against chi-square quantiles computed here
// (Wilson-Hilferty), and the target S(f) when one is given; both charts are drawn offscreen and
// read back.
#include <seastate/core/common/Limits.h>
#include <seastate/core/records/RecordStatistics.h>
#include <seastate/vis/charts/RecordPlots.h>
#include <seastate/vis/scene/RenderUtils.h>

#include <gtest/gtest.h>
#include <vtkChartXY.h>
#include <vtkImageData.h>
#include <vtkPlot.h>
#include <vtkPlotArea.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

using namespace seastate;

namespace {

constexpr double kTwoPi = 6.28318530717958647692;

/// Upper quantile z of the standard normal for probability p (Acklam's rational approximation,
/// |error| < 1.2e-9 in the central region used here).
double normalQuantile(double p) {
    const double q = p - 0.5;
    const double r = q * q;
    const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                        1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
    const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                        6.680131188771972e+01, -1.328068155288572e+01};
    return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
           (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
}

/// The chi-square quantile of probability p for k degrees of freedom, Wilson and Hilferty (1931):
/// k (1 - 2/(9k) + z_p sqrt(2/(9k)))^3; within 0.5 % for k >= 10 at p = 0.05 and 0.95.
double chiSquareQuantile(double p, double k) {
    const double c = 2.0 / (9.0 * k);
    return k * std::pow(1.0 - c + normalQuantile(p) * std::sqrt(c), 3.0);
}

/// Two sines and a little noise, 600 s at 0.25 s.
core::RecordStatistics record() {
    std::vector<double> t;
    std::vector<double> eta;
    unsigned state = 12345;
    for (int i = 0; i < 2400; ++i) {
        t.push_back(0.25 * i);
        state = state * 1103515245U + 12345U;
        const double noise = (static_cast<double>(state >> 8) / 16777216.0 - 0.5) * 0.2;
        eta.push_back(1.2 * std::sin(kTwoPi * 0.1 * t.back()) +
                      0.4 * std::sin(kTwoPi * 0.23 * t.back() + 1.0) + noise);
    }
    return core::analyseRecord(t, eta);
}

} // namespace

TEST(RecordPlots, bandBoundsAreTheChiSquareQuantilesOfTheWelchDensity) {
    const core::RecordStatistics s = record();
    ASSERT_GT(s.dof, 10.0);
    const vtkSmartPointer<vtkChartXY> chart = vis::makeRecordSpectrumChart(s);
    vtkPlotArea* band = nullptr;
    for (vtkIdType p = 0; p < chart->GetNumberOfPlots(); ++p) {
        band = band != nullptr ? band : vtkPlotArea::SafeDownCast(chart->GetPlot(p));
    }
    ASSERT_NE(band, nullptr);
    vtkTable* table = band->GetInput();
    ASSERT_EQ(table->GetNumberOfRows(), static_cast<vtkIdType>(s.density.size()));
    const double alpha = 1.0 - core::limits::kSpectrumConfidence;
    const double lowFactor = s.dof / chiSquareQuantile(1.0 - alpha / 2.0, s.dof);
    const double highFactor = s.dof / chiSquareQuantile(alpha / 2.0, s.dof);
    for (vtkIdType i = 0; i < table->GetNumberOfRows(); ++i) {
        const double density = s.density[static_cast<std::size_t>(i)];
        EXPECT_DOUBLE_EQ(table->GetValue(i, 0).ToDouble(),
                         s.frequency[static_cast<std::size_t>(i)]);
        // The band: dof S / chi2_{1-a/2} to dof S / chi2_{a/2}; 1 % covers Wilson-Hilferty.
        EXPECT_NEAR(table->GetValue(i, 1).ToDouble(), density * lowFactor,
                    0.01 * density * lowFactor + 1e-300);
        EXPECT_NEAR(table->GetValue(i, 2).ToDouble(), density * highFactor,
                    0.01 * density * highFactor + 1e-300);
    }
    // No target given, no target drawn.
    for (vtkIdType p = 0; p < chart->GetNumberOfPlots(); ++p) {
        EXPECT_EQ(std::string(chart->GetPlot(p)->GetLabel()).find("target"), std::string::npos);
    }
}

TEST(RecordPlots, theTargetIsDrawnWhereGiven) {
    const core::RecordStatistics s = record();
    vis::RecordTarget target;
    for (int i = 1; i <= 50; ++i) {
        target.frequency.push_back(0.01 * i);
        target.density.push_back(std::exp(-std::pow(0.01 * i - 0.1, 2.0) / 0.001));
    }
    target.label = "target S(f), 14 m/s at t = 600 s";
    const vtkSmartPointer<vtkChartXY> chart = vis::makeRecordSpectrumChart(s, &target);
    vtkPlot* drawn = nullptr;
    for (vtkIdType p = 0; p < chart->GetNumberOfPlots(); ++p) {
        if (chart->GetPlot(p)->GetLabel() == target.label) {
            drawn = chart->GetPlot(p);
        }
    }
    ASSERT_NE(drawn, nullptr);
    vtkTable* table = drawn->GetInput();
    ASSERT_EQ(table->GetNumberOfRows(), 50);
    for (vtkIdType i = 0; i < 50; ++i) {
        EXPECT_EQ(table->GetValue(i, 0).ToDouble(), target.frequency[static_cast<std::size_t>(i)]);
        EXPECT_EQ(table->GetValue(i, 1).ToDouble(), target.density[static_cast<std::size_t>(i)]);
    }
}

TEST(RecordPlots, bothChartsAreDrawnOffscreenAndReadBack) {
    const core::RecordStatistics s = record();
    vis::RecordTarget target{{0.05, 0.1, 0.2}, {1.0, 5.0, 0.5}, ""};
    std::string pattern =
        (std::filesystem::temp_directory_path() / "seastate-record-plots-XXXXXX").string();
    const std::filesystem::path dir = mkdtemp(pattern.data());
    const std::string spectrum = (dir / "r-spectrum.png").string();
    const std::string heights = (dir / "r-heights.png").string();
    vis::writeRecordPlots(s, spectrum, heights, &target);
    for (const std::string& path : {spectrum, heights}) {
        const vtkSmartPointer<vtkImageData> image = vis::readPng(path);
        ASSERT_NE(image, nullptr) << path;
        int dims[3] = {0, 0, 0};
        image->GetDimensions(dims);
        EXPECT_EQ(dims[0], vis::kRecordPlotWidth);
        EXPECT_EQ(dims[1], vis::kRecordPlotHeight);
    }
    std::filesystem::remove_all(dir);
}
