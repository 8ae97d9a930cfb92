// TMA (Bouws et al. 1985): JONSWAP times Kitaigorodskii's depth function.
#include <seastate/core/ComponentSet.h>
#include <seastate/core/Diagnostics.h>
#include <seastate/core/Spectrum.h>

#include <gtest/gtest.h>

#include <cmath>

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
