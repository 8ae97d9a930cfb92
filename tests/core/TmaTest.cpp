// TMA (Bouws et al. 1985): JONSWAP times Kitaigorodskii's depth function.
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/core/spectra/Spectrum.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

using namespace seastate::core;

TEST(Tma, DepthFunctionIsThompsonAndVincentsForm) {
    JonswapParams j;
    const double depth = 9.8; // sqrt(h / g) = 1: w_h = w
    const Tma tma(j, depth);
    EXPECT_DOUBLE_EQ(tma.depthFactor(0.5), 0.125);
    EXPECT_DOUBLE_EQ(tma.depthFactor(1.0), 0.5);
    EXPECT_DOUBLE_EQ(tma.depthFactor(1.5), 0.875);
    EXPECT_DOUBLE_EQ(tma.depthFactor(2.0), 1.0);
    EXPECT_DOUBLE_EQ(tma.depthFactor(3.0), 1.0);
    const Jonswap jonswap(j);
    for (double w : {0.3, 0.8, 1.2, 2.5}) {
        EXPECT_DOUBLE_EQ(tma.density(w), jonswap.density(w) * tma.depthFactor(w));
    }
}

TEST(Tma, DeepWaterIsJonswapAndShallowWaterHoldsLess) {
    JonswapParams j;
    j.windSpeed = 12.0;
    j.fetch = 5e4;
    const Jonswap jonswap(j);
    // 1000 m: w_h >= 2 from w = 0.2 rad/s, where JONSWAP has ~1e-30 of its energy.
    const Tma deep(j, 1000.0);
    EXPECT_NEAR(deep.moment(0), jonswap.moment(0), 1e-9 * jonswap.moment(0));
    EXPECT_NEAR(deep.peakFrequency(), jonswap.peakFrequency(), 1e-9);
    const Tma shallow(j, 5.0);
    EXPECT_LT(shallow.moment(0), 0.9 * jonswap.moment(0));
    // The peak moves up (phi grows with w) but stays near JONSWAP's.
    EXPECT_GT(shallow.peakFrequency(), jonswap.peakFrequency());
    EXPECT_LT(shallow.peakFrequency(), 1.1 * jonswap.peakFrequency());
    EXPECT_GE(shallow.density(shallow.peakFrequency()),
              shallow.density(shallow.peakFrequency() * 1.001));
    EXPECT_GE(shallow.density(shallow.peakFrequency()),
              shallow.density(shallow.peakFrequency() * 0.999));
}

TEST(Tma, NeedsAFiniteDepth) {
    SeaParams p;
    p.spectrum = SpectrumModel::Tma;
    EXPECT_THROW(p.validate(), std::invalid_argument);
    p.depth = 8.0;
    const ComponentSet set = buildComponents(p);
    const SeaDiagnostics d = diagnose(set);
    SeaParams jonswap = p;
    jonswap.spectrum = SpectrumModel::Jonswap;
    EXPECT_LT(d.hsFull, diagnose(buildComponents(jonswap)).hsFull);
    EXPECT_EQ(parseName<SpectrumModel>("tma"), SpectrumModel::Tma);
    EXPECT_EQ(toString(SpectrumModel::Tma), "tma");
}

TEST(Tma, ThompsonAndVincentsPhiRaisesHsByAboutOnePercent) {
    // The exact phi against its closed form at kh = 1 (w^2 = g k tanh kh), and the Hs of
    // S_JONSWAP phi with either phi (trapezoid over 0.01 to 20 rad/s, 200000 steps).
    JonswapParams j;
    const double depth = 10.0;
    const Tma tma(j, depth);
    const double k = 1.0 / depth;
    const double w = std::sqrt(9.8 * k * std::tanh(1.0));
    EXPECT_NEAR(tma.exactDepthFactor(w), std::pow(std::tanh(1.0), 2) / (1.0 + 2.0 / std::sinh(2.0)),
                1e-12);
    for (const auto& [wind, fetch, h] :
         {std::tuple{10.0, 1e5, 10.0}, {14.0, 5e4, 15.0}, {8.0, 2e4, 5.0}, {20.0, 2e5, 20.0}}) {
        JonswapParams p;
        p.windSpeed = wind;
        p.fetch = fetch;
        const Tma sea(p, h);
        const Jonswap jonswap(p);
        double approximate = 0.0, exact = 0.0, worst = 0.0;
        constexpr int kSteps = 200000;
        for (int i = 0; i <= kSteps; ++i) {
            const double x = 0.01 + (20.0 - 0.01) * i / kSteps;
            const double weight = (i == 0 || i == kSteps ? 0.5 : 1.0) * (20.0 - 0.01) / kSteps;
            approximate += weight * jonswap.density(x) * sea.depthFactor(x);
            exact += weight * jonswap.density(x) * sea.exactDepthFactor(x);
            worst = std::max(worst, std::abs(sea.depthFactor(x) - sea.exactDepthFactor(x)));
        }
        const double ratio = std::sqrt(approximate / exact);
        std::printf("%g m/s, %g km, %g m: Hs with Thompson-Vincent phi %.2f %% above the exact "
                    "phi's; phi within %.3f\n",
                    wind, fetch / 1e3, h, 100.0 * (ratio - 1.0), worst);
        // Always above (phi_TV >= phi near the peak), by up to 1.1 %: most where the peak sits
        // near w_h = 1, as for docs/model.md's example (10 m/s over 100 km on 10 m: 1.0 to 1.1 %).
        EXPECT_GT(ratio, 1.001);
        EXPECT_LT(ratio, 1.011);
        if (wind == 10.0) {
            EXPECT_GT(ratio, 1.010);
        }
        EXPECT_LT(worst, 0.025);
    }
}
