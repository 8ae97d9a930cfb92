// Every spreading model's integral over its range and its discrete weights.
#include <seastate/core/common/Angles.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Quadrature.h>
#include <seastate/core/spectra/Spreading.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

using namespace seastate::core;

namespace {
double integral(const Spreading& d, double lo, double hi) {
    return integrate([&](double t) { return d.density(t); }, lo, hi, 1e-14);
}
double sum(const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0);
}
} // namespace

TEST(Spreading, IttcIntegratesToOneAndVanishesBehindTheWind) {
    const IttcSpreading d;
    EXPECT_NEAR(integral(d, -kPi / 2, kPi / 2), 1.0, 1e-14);
    EXPECT_EQ(d.density(0.6 * kPi), 0.0);
    EXPECT_NEAR(d.density(0.0), 2.0 / kPi, 1e-16);
}

TEST(Spreading, PaperLiteralIntegratesToOnePlusTwoOverPi) {
    // (2/pi) cos^2(t/2) = (1 + cos t) / pi, whose integral over [-pi/2, pi/2] is 1 + 2/pi.
    const PaperLiteralSpreading d;
    EXPECT_NEAR(integral(d, -kPi / 2, kPi / 2), 1.0 + 2.0 / kPi, 1e-14);
    EXPECT_FALSE(d.normaliseDiscrete());
}

TEST(Spreading, Cos2sIntegratesToOneOverTheCircle) {
    for (double s : {0.5, 1.0, 10.0, 75.0}) {
        const Cos2sSpreading d(s);
        EXPECT_NEAR(integral(d, -kPi, kPi), 1.0, 1e-12) << "s = " << s;
    }
    EXPECT_THROW(Cos2sSpreading(0.0), std::invalid_argument);
    EXPECT_THROW(Cos2sSpreading(NAN), std::invalid_argument);
}

TEST(Spreading, IttcMidpointWeightsSumToOneForEveryMAboveOne) {
    // sum_j cos^2 over m equally spaced midpoints of a half period is exactly m/2 for m >= 2,
    // so the raw weights sum to 1 before normalisation, to rounding (a few ulp per term).
    const IttcSpreading d;
    for (int m = 2; m <= 64; ++m) {
        const DirectionBins bins = directionBins(d, m);
        EXPECT_NEAR(1.0 / bins.normalisation, 1.0, 1e-14) << "m = " << m;
        EXPECT_NEAR(sum(bins.weights), 1.0, 1e-14);
    }
    // m = 1 puts the single direction on the wind with raw weight (2/pi) pi = 2: normalised to 1.
    const DirectionBins one = directionBins(d, 1);
    EXPECT_NEAR(one.normalisation, 0.5, 1e-15);
    EXPECT_NEAR(one.weights[0], 1.0, 1e-15);
}

TEST(Spreading, PaperLiteralWeightsStayUnnormalised) {
    const PaperLiteralSpreading d;
    const DirectionBins bins = directionBins(d, 16);
    EXPECT_EQ(bins.normalisation, 1.0);
    // Midpoint rule of (1 + cos t)/pi with h = pi/m: the cos part sums to h / sin(h/2) / pi
    // exactly, so the weights sum to 1 + (2/pi) (h/2) / sin(h/2), about 1.6376 for m = 16.
    const double h = kPi / 16;
    EXPECT_NEAR(sum(bins.weights), 1.0 + (2.0 / kPi) * (h / 2) / std::sin(h / 2), 1e-14);
}

TEST(Spreading, DirectionsFollowEquationSeven) {
    const DirectionBins bins = directionBins(IttcSpreading{}, 4);
    EXPECT_NEAR(bins.dtheta, kPi / 4, 1e-16);
    const double expected[4] = {-3 * kPi / 8, -kPi / 8, kPi / 8, 3 * kPi / 8};
    for (int j = 0; j < 4; ++j) {
        EXPECT_NEAR(bins.relative[j], expected[j], 1e-15);
    }
}
