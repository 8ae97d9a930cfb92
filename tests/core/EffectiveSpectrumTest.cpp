// The effective spectrum of a component set: eq. 6 inverted and summed over directions.
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/EffectiveSpectrum.h>

#include <gtest/gtest.h>

using namespace seastate::core;

TEST(EffectiveSpectrum, SteadySetGivesBackTheSpectrum) {
    // sum_j a_ij^2 / (2 dw) = S(w_i) sum_j weights_j = S(w_i), the weights summing to 1 to ~1e-15.
    for (double wind : {6.0, 10.0, 18.0}) {
        SeaParams p;
        p.windSpeed = wind;
        p.directions = 12;
        const ComponentSet set = buildComponents(p);
        const auto spectrum = makeSpectrum(p.spectrumParams());
        const auto points = effectiveSpectrum(set.components);
        ASSERT_EQ(points.size(), static_cast<std::size_t>(set.band.count));
        for (int i = 0; i < set.band.count; ++i) {
            EXPECT_NEAR(points[i].w, set.band.centre(i), 1e-14);
            EXPECT_NEAR(points[i].density, spectrum->density(points[i].w),
                        1e-12 * spectrum->density(points[i].w));
            EXPECT_EQ(points[i].components, 12);
        }
    }
}

TEST(EffectiveSpectrum, UsesEachComponentsOwnBinWidthAndSortsByFrequency) {
    std::vector<WaveComponent> cs(4);
    cs[0].w = 1.0, cs[0].amplitude = 0.2, cs[0].dw = 0.1;  // 0.04 / 0.2 = 0.2
    cs[1].w = 0.5, cs[1].amplitude = 0.1, cs[1].dw = 0.05; // 0.01 / 0.1 = 0.1
    cs[2].w = 1.0, cs[2].amplitude = 0.1, cs[2].dw = 0.05; // 0.01 / 0.1 = 0.1
    cs[3].w = 2.0, cs[3].amplitude = 1.0, cs[3].dw = 0.0;  // no bin: ignored
    const auto points = effectiveSpectrum(cs);
    ASSERT_EQ(points.size(), 2U);
    EXPECT_DOUBLE_EQ(points[0].w, 0.5);
    EXPECT_NEAR(points[0].density, 0.1, 1e-15);
    EXPECT_DOUBLE_EQ(points[1].w, 1.0);
    EXPECT_NEAR(points[1].density, 0.3, 1e-15);
    EXPECT_EQ(points[1].components, 2);
    // Each point's cell is its components' bin (the widest of two grids sharing a frequency).
    EXPECT_EQ(points[0].dw, 0.05);
    EXPECT_EQ(points[1].dw, 0.1);
}
