// Diagnostics of a steady sea against the spectrum's closed forms.
#include <seastate/core/common/Angles.h>
#include <seastate/core/spectra/Diagnostics.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace seastate::core;

TEST(Diagnostics, PiersonMoskowitzPeriodsAndHeights) {
    SeaParams p;
    p.windSpeed = 10.0;
    const SeaDiagnostics d = diagnose(buildComponents(p));
    // Closed forms: m0 = alpha u^4 / (4 beta g^2); w_p = (0.8 beta)^(1/4) g / u;
    // Tm01 = 2 pi m0 / m1 with m1 = alpha g^2 Gamma(3/4) / (4 B^(3/4)), B = beta (g/u)^4.
    const double alpha = 8.1e-3, beta = 0.74, g = 9.8, u = 10.0;
    const double b = beta * std::pow(g / u, 4);
    const double m0 = alpha * std::pow(u, 4) / (4 * beta * g * g);
    const double m1 = alpha * g * g * std::tgamma(0.75) / (4 * std::pow(b, 0.75));
    const double m2 = alpha * g * g * std::sqrt(kPi) / (4 * std::sqrt(b));
    EXPECT_NEAR(d.hsFull, 4 * std::sqrt(m0), 1e-13);
    EXPECT_NEAR(d.tp, kTwoPi * u / (std::pow(0.8 * beta, 0.25) * g), 1e-13);
    EXPECT_NEAR(d.tm01, kTwoPi * m0 / m1, 1e-12);
    EXPECT_NEAR(d.tm02, kTwoPi * std::sqrt(m0 / m2), 1e-12);
    EXPECT_LT(d.hsBand, d.hsFull);
    EXPECT_NEAR(d.energy, kSeaWaterDensity * g * d.variance, 1e-9);
    EXPECT_EQ(d.componentCount, 21 * 16);
    EXPECT_GT(d.steepness, 0.0);
}

TEST(Diagnostics, CalmSea) {
    SeaParams p;
    p.windSpeed = 0.0;
    const SeaDiagnostics d = diagnose(buildComponents(p));
    EXPECT_EQ(d.hsFull, 0.0);
    EXPECT_EQ(d.hsComponents, 0.0);
    EXPECT_EQ(d.tp, 0.0);
    EXPECT_TRUE(std::isinf(d.peakFrequency));
}
