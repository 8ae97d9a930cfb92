// The spectrum chart on w, f and T: positions, densities, the order of the samples and the
// names of the axes.
#include <seastate/vis/charts/SpectrumAxis.h>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace seastate::vis;

constexpr double kTwoPi = 6.28318530717958647692;

// A peaked spectrum sampled from w = 0, with two overlapping cells and a change under way.
SpectrumChartData sample() {
    SpectrumChartData data;
    for (int i = 0; i <= 200; ++i) {
        const double w = 0.01 * i;
        data.w.push_back(w);
        data.target.push_back(w > 0.0 ? std::exp(-1.25 / std::pow(w / 0.8, 4)) / std::pow(w, 5)
                                      : 0.0);
        data.previous.push_back(0.5 * data.target.back());
    }
    data.cells = {{0.7, 0.9, 0.3}, {0.8, 1.0, 0.2}};
    data.bandMin = 0.4;
    data.bandMax = 1.6;
    data.peak = 0.8;
    return data;
}

double trapezoid(const std::vector<double>& x, const std::vector<double>& y) {
    double sum = 0.0;
    for (std::size_t i = 1; i < x.size(); ++i) {
        sum += 0.5 * (y[i] + y[i - 1]) * (x[i] - x[i - 1]);
    }
    return sum;
}

TEST(SpectrumAxis, AngularFrequencyShowsTheDataAsItIs) {
    const SpectrumChartData data = sample();
    const SpectrumOnAxis shown = spectrumOnAxis(data, SpectrumAxis::AngularFrequency);
    EXPECT_EQ(shown.x, data.w);
    EXPECT_EQ(shown.target, data.target);
    EXPECT_EQ(shown.previous, data.previous);
    EXPECT_DOUBLE_EQ(shown.bandLow, 0.4);
    EXPECT_DOUBLE_EQ(shown.bandHigh, 1.6);
    EXPECT_DOUBLE_EQ(shown.xTop, 2.0);
    EXPECT_EQ(spectrumAxisTitle(SpectrumAxis::AngularFrequency), "w (rad/s)");
    EXPECT_EQ(spectrumDensityTitle(SpectrumAxis::AngularFrequency), "S (m^2 s/rad)");
}

TEST(SpectrumAxis, FrequencyKeepsTheAreaUnderTheCurve) {
    const SpectrumChartData data = sample();
    const SpectrumOnAxis shown = spectrumOnAxis(data, SpectrumAxis::Frequency);
    ASSERT_EQ(shown.x.size(), data.w.size());
    for (std::size_t i = 0; i < data.w.size(); ++i) {
        EXPECT_DOUBLE_EQ(shown.x[i], data.w[i] / kTwoPi);
        EXPECT_DOUBLE_EQ(shown.target[i], kTwoPi * data.target[i]);
    }
    // m0 over f equals m0 over w: the same sum with each term scaled by 2 pi and 1 / (2 pi).
    const double m0 = trapezoid(data.w, data.target);
    EXPECT_NEAR(trapezoid(shown.x, shown.target), m0, 1e-12 * m0);
    EXPECT_DOUBLE_EQ(shown.peak, 0.8 / kTwoPi);
    EXPECT_EQ(spectrumDensityTitle(SpectrumAxis::Frequency), "S (m^2/Hz)");
}

TEST(SpectrumAxis, PeriodSamplesIncreaseAndLeaveOutZeroFrequency) {
    const SpectrumChartData data = sample();
    const SpectrumOnAxis shown = spectrumOnAxis(data, SpectrumAxis::Period);
    ASSERT_EQ(shown.x.size(), data.w.size() - 1); // w = 0 has no period
    for (std::size_t i = 1; i < shown.x.size(); ++i) {
        EXPECT_GT(shown.x[i], shown.x[i - 1]);
    }
    // The first sample is the highest frequency's, with its density per Hz.
    EXPECT_DOUBLE_EQ(shown.x.front(), kTwoPi / 2.0);
    EXPECT_DOUBLE_EQ(shown.target.front(), kTwoPi * data.target.back());
    EXPECT_DOUBLE_EQ(shown.previous.front(), kTwoPi * data.previous.back());
    EXPECT_DOUBLE_EQ(shown.bandLow, kTwoPi / 1.6);
    EXPECT_DOUBLE_EQ(shown.bandHigh, kTwoPi / 0.4);
    EXPECT_DOUBLE_EQ(shown.xTop, 1.25 * kTwoPi / 0.4);
    EXPECT_DOUBLE_EQ(shown.peak, kTwoPi / 0.8);
    for (std::size_t i = 1; i < shown.steps.x.size(); ++i) {
        EXPECT_GE(shown.steps.x[i], shown.steps.x[i - 1]);
    }
}

TEST(SpectrumAxis, LiveIsTheCellsSummedAtEachSample) {
    const SpectrumChartData data = sample();
    const SpectrumOnAxis shown = spectrumOnAxis(data, SpectrumAxis::AngularFrequency);
    for (std::size_t i = 0; i < data.w.size(); ++i) {
        const double w = data.w[i];
        const double expected =
            (w >= 0.7 && w < 0.9 ? 0.3 : 0.0) + (w >= 0.8 && w < 1.0 ? 0.2 : 0.0);
        EXPECT_NEAR(shown.live[i], expected, 1e-15) << "w = " << w;
    }
    EXPECT_DOUBLE_EQ(cellDensityAt(data.cells, 0.85), 0.5);
    EXPECT_DOUBLE_EQ(cellDensityAt(data.cells, 1.0), 0.0); // cells are half-open
}

TEST(SpectrumAxis, ASettledSeaHasNoBeforeCurve) {
    SpectrumChartData data = sample();
    data.previous.clear();
    EXPECT_TRUE(spectrumOnAxis(data, SpectrumAxis::Period).previous.empty());
}

TEST(SpectrumAxis, NamesComeFromTheNameTable) {
    EXPECT_EQ(seastate::core::toString(SpectrumAxis::Period), "period");
    EXPECT_EQ(seastate::core::parseName<SpectrumAxis>("f"), SpectrumAxis::Frequency);
    EXPECT_THROW(seastate::core::parseName<SpectrumAxis>("hz"), std::invalid_argument);
}

} // namespace
