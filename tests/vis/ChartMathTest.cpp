// Round ticks of the charts and the scalar bar, and the step outline of the effective spectrum.
#include <seastate/vis/charts/ChartMath.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using namespace seastate::vis;

// A value is a round tick when it is an integer multiple of a step of 1, 2 or 5 times 10^k.
bool isRoundStep(double step) {
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
    return std::abs(mantissa - 1.0) < 1e-9 || std::abs(mantissa - 2.0) < 1e-9 ||
           std::abs(mantissa - 5.0) < 1e-9;
}

TEST(NiceTicks, AreRoundStepsCoveringTheRange) {
    for (const auto& [lo, hi] : {std::pair{0.0, 0.157},
                                 {0.0, 2.49},
                                 {-1.34, 1.34},
                                 {0.12, 0.93},
                                 {0.0, 4.09},
                                 {-0.003, 7.2}}) {
        const std::vector<double> ticks = niceTicks(lo, hi, 4);
        ASSERT_GE(ticks.size(), 2U);
        EXPECT_LE(ticks.front(), lo);
        EXPECT_GE(ticks.back(), hi);
        const double step = ticks[1] - ticks[0];
        EXPECT_TRUE(isRoundStep(step)) << step;
        EXPECT_LE(ticks.size(), 4U + 2U) << "at most maxIntervals + 1 intervals";
        for (std::size_t i = 0; i + 1 < ticks.size(); ++i) {
            EXPECT_NEAR(ticks[i + 1] - ticks[i], step, 1e-12 * step);
        }
    }
}

TEST(NiceTicks, IncludeZeroWhenTheRangeSpansIt) {
    for (const auto& [lo, hi] : {std::pair{-1.34, 1.34}, {-0.2, 3.1}, {-7.0, 0.4}}) {
        for (const bool inside : {false, true}) {
            const std::vector<double> ticks = niceTicks(lo, hi, 5, inside);
            EXPECT_NE(std::find(ticks.begin(), ticks.end(), 0.0), ticks.end()) << lo << " " << hi;
        }
    }
}

TEST(NiceTicks, InsideStayWithinTheRange) {
    const auto near = [](const std::vector<double>& got, const std::vector<double>& expected) {
        ASSERT_EQ(got.size(), expected.size());
        for (std::size_t i = 0; i < got.size(); ++i) {
            EXPECT_NEAR(got[i], expected[i], 1e-12);
        }
    };
    near(niceTicks(-1.34, 1.34, 6, true), {-1.0, -0.5, 0.0, 0.5, 1.0});
    near(niceTicks(-1.34, 1.34, 5, true), {-1.0, 0.0, 1.0});
    near(niceTicks(-1.34, 1.34, 5), {-2.0, -1.0, 0.0, 1.0, 2.0});
    near(niceTicks(0.0, 1.0, 5), {0.0, 0.2, 0.4, 0.6, 0.8, 1.0});
    EXPECT_EQ(niceTicks(2.0, 2.0, 5), std::vector<double>{2.0});
    EXPECT_TRUE(niceTicks(NAN, 1.0, 5).empty());
}

TEST(DecadeTicks, CoverTheRange) {
    EXPECT_EQ(decadeTicks(2e-4, 3.0).size(), 6U); // 1e-4 ... 10
    EXPECT_DOUBLE_EQ(decadeTicks(2e-4, 3.0).front(), 1e-4);
    EXPECT_DOUBLE_EQ(decadeTicks(2e-4, 3.0).back(), 10.0);
    EXPECT_TRUE(decadeTicks(0.0, 1.0).empty());
}

// The outline's value at x (the last corner at or before x).
double valueAt(const StepOutline& o, double x) {
    double v = 0.0;
    for (std::size_t i = 0; i < o.x.size(); ++i) {
        if (o.x[i] <= x) {
            v = o.y[i];
        }
    }
    return v;
}

TEST(SpectrumSteps, CellsOfTwoGridsLeaveNoGaps) {
    // Kept cells of an old grid (dw 0.1 from 0.4) and new cells of a finer one (dw 0.05) below
    // them, as after a wind change to a rougher class: the outline is one step per cell with
    // nothing missing between them.
    std::vector<SpectrumCell> cells;
    for (int i = 0; i < 10; ++i) {
        cells.push_back({0.4 + 0.1 * i, 0.5 + 0.1 * i, 1.0 + i});
    }
    for (int i = 0; i < 2; ++i) {
        cells.push_back({0.3 + 0.05 * i, 0.35 + 0.05 * i, 0.5});
    }
    const StepOutline o = spectrumSteps(cells);
    ASSERT_EQ(o.x.size(), o.y.size());
    EXPECT_EQ(o.y.front(), 0.0);
    EXPECT_EQ(o.y.back(), 0.0);
    for (double x = 0.301; x < 1.399; x += 0.01) {
        EXPECT_GT(valueAt(o, x), 0.0) << "gap at w = " << x;
    }
    EXPECT_DOUBLE_EQ(valueAt(o, 0.32), 0.5);
    EXPECT_DOUBLE_EQ(valueAt(o, 0.45), 1.0);
    EXPECT_DOUBLE_EQ(valueAt(o, 1.35), 10.0);
    EXPECT_EQ(valueAt(o, 1.45), 0.0);
}

TEST(SpectrumSteps, OverlappingCellsAddUp) {
    // Integral of the outline = sum of density * width: the variance the cells carry.
    const std::vector<SpectrumCell> cells{{1.0, 1.2, 2.0}, {1.1, 1.3, 1.0}, {2.0, 2.1, 4.0}};
    const StepOutline o = spectrumSteps(cells);
    EXPECT_DOUBLE_EQ(valueAt(o, 1.15), 3.0);
    double integral = 0.0;
    for (std::size_t i = 1; i < o.x.size(); ++i) {
        integral += o.y[i - 1] * (o.x[i] - o.x[i - 1]) * (o.y[i - 1] == o.y[i] ? 1.0 : 0.0);
    }
    // Each flat run is (x_{2k+1}, y) to (x_{2k+2}, y).
    EXPECT_NEAR(integral, 2.0 * 0.2 + 1.0 * 0.2 + 4.0 * 0.1, 1e-12);
    EXPECT_TRUE(spectrumSteps({{1.0, 1.0, 5.0}}).x.empty()) << "an empty cell draws nothing";
}

} // namespace
