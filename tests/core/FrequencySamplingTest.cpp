// Random in-bin frequencies: one seeded draw per component inside its bin, the same phases and
// amplitudes as bin centres, evaluators that still agree with the reference, and a point record
// that no longer repeats after 4 pi / dw.
#include <seastate/core/common/Angles.h>
#include <seastate/core/evaluation/ReferenceEvaluator.h>
#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/measured/SpectrumText.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/core/spectra/EffectiveSpectrum.h>
#include <seastate/core/wind/WindModel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace seastate::core;

namespace {

SeaParams sea(FrequencySampling sampling, std::uint64_t seed = 1) {
    SeaParams p;
    p.windSpeed = 10.0;
    p.frequencies = sampling;
    p.seed = seed;
    return p;
}

} // namespace

TEST(FrequencySampling, OneDrawPerComponentInsideItsBinKeepingPhasesAndEnergy) {
    const ComponentSet centre = buildComponents(sea(FrequencySampling::Centre));
    const ComponentSet random = buildComponents(sea(FrequencySampling::Random));
    ASSERT_EQ(random.components.size(), centre.components.size());
    double sumUnit = 0.0;
    for (std::size_t n = 0; n < random.components.size(); ++n) {
        const WaveComponent& c = centre.components[n];
        const WaveComponent& r = random.components[n];
        EXPECT_EQ(r.wBin, c.w);
        EXPECT_GE(r.w, c.w - 0.5 * c.dw);
        EXPECT_LT(r.w, c.w + 0.5 * c.dw);
        EXPECT_DOUBLE_EQ(r.k, r.w * r.w / 9.8);
        EXPECT_EQ(r.phase, c.phase);
        EXPECT_EQ(r.amplitude, c.amplitude);
        EXPECT_EQ(r.theta, c.theta);
        sumUnit += (r.w - (c.w - 0.5 * c.dw)) / c.dw;
    }
    // Uniform draws: the mean of N = 336 units is 0.5 with sigma sqrt(1 / (12 N)) = 0.016.
    EXPECT_NEAR(sumUnit / static_cast<double>(random.components.size()), 0.5, 5 * 0.016);
    EXPECT_EQ(diagnose(random).hsComponents, diagnose(centre).hsComponents);
    // The effective spectrum groups the components of a bin at the bin's centre.
    const auto points = effectiveSpectrum(random.components);
    ASSERT_EQ(points.size(), static_cast<std::size_t>(random.band.count));
    const auto pm = makeSpectrum(random.params.spectrumParams());
    for (const auto& point : points) {
        EXPECT_NEAR(point.density, pm->density(point.w), 1e-12 * pm->density(point.w));
    }
}

TEST(FrequencySampling, DeterministicBySeed) {
    const ComponentSet a = buildComponents(sea(FrequencySampling::Random, 7));
    const ComponentSet b = buildComponents(sea(FrequencySampling::Random, 7));
    const ComponentSet c = buildComponents(sea(FrequencySampling::Random, 8));
    int differ = 0;
    for (std::size_t n = 0; n < a.components.size(); ++n) {
        EXPECT_EQ(a.components[n].w, b.components[n].w);
        differ += a.components[n].w != c.components[n].w ? 1 : 0;
    }
    EXPECT_EQ(differ, static_cast<int>(a.components.size()));
}

TEST(FrequencySampling, MeasuredBinsDrawInsideTheirUnevenEdges) {
    MeasuredSpectrum m = parseSpectrumCsv("f,S\n0.08,1\n0.1,3\n0.13,2\n0.2,1\n", "t.csv");
    SeaParams p;
    p.spectrum = SpectrumModel::Measured;
    p.measured = std::make_shared<const MeasuredSpectrum>(m);
    p.frequencies = FrequencySampling::Random;
    const ComponentSet set = buildComponents(p);
    for (const WaveComponent& c : set.components) {
        const auto bin = std::find_if(m.bins.begin(), m.bins.end(),
                                      [&](const MeasuredBin& b) { return b.w == c.wBin; });
        ASSERT_NE(bin, m.bins.end());
        EXPECT_GE(c.w, bin->wLow);
        EXPECT_LT(c.w, bin->wHigh);
    }
    EXPECT_NEAR(diagnose(set).hsComponents, 4.0 * std::sqrt(m.variance()), 1e-12);
}

TEST(FrequencySampling, SeparableAndPointEvaluatorsStillMatchTheReference) {
    // The evaluators use each component's own w and k, so in-bin frequencies change nothing in
    // their formulation: the same tolerances as SurfaceEvaluatorTest (1e-5 m, 1e-4).
    const ComponentSet set = buildComponents(sea(FrequencySampling::Random, 3));
    SurfaceEvaluator evaluator;
    const ViewGrid grid({64, 2, 0.0, 1e5, -1e5}, set.band.wMax, 9.8);
    const std::size_t n = grid.vertexCount();
    std::vector<float> dx(n), dy(n), dz(n), nx(n), ny(n), nz(n), j(n);
    const SurfaceOutput out{dx.data(), dy.data(), dz.data(), nx.data(),
                            ny.data(), nz.data(), j.data()};
    for (double t : {0.0, 1e5}) {
        evaluator.evaluateGrid(set.components, grid, t, kAllFields, out);
        std::vector<double> x, z;
        for (std::size_t v = 0; v < n; v += 37) {
            std::vector<double> spacings{grid.levelSpacing(0), grid.levelSpacing(1)};
            std::vector<WaveComponent> waves;
            for (WaveComponent c : set.components) {
                c.amplitude *=
                    componentLevelWeight(c.k, grid.vertexLevel()[v], spacings, grid.fade()[v]);
                waves.push_back(c);
            }
            const SurfaceSample ref = evaluateReference(waves, grid.restX()[v], grid.restZ()[v], t);
            EXPECT_NEAR(dx[v], ref.dx, 1e-5);
            EXPECT_NEAR(dy[v], ref.dy, 1e-5);
            EXPECT_NEAR(dz[v], ref.dz, 1e-5);
            EXPECT_NEAR(j[v], ref.jacobian, 1e-4);
            x.push_back(grid.restX()[v]);
            z.push_back(grid.restZ()[v]);
        }
        std::vector<float> px(x.size()), py(x.size()), pz(x.size());
        evaluator.evaluatePoints(set.components, x.data(), z.data(), x.size(), t, kDisplacement,
                                 {px.data(), py.data(), pz.data()});
        for (std::size_t i = 0; i < x.size(); ++i) {
            const SurfaceSample ref = evaluateReference(set.components, x[i], z[i], t);
            EXPECT_NEAR(py[i], ref.dy, 1e-5);
        }
    }
}

TEST(FrequencySampling, BinCentresRepeatAfterFourPiOverDwAndRandomDoesNot) {
    // Class 3 (10 m/s): w_i = 0.4 + (i + 0.5) 0.1, so w_i T = 2 pi (4 + 2 i + 1) for
    // T = 4 pi / dw = 125.66 s: every phase returns; the record repeats to rounding.
    const double period = 4.0 * kPi / 0.1;
    const ComponentSet centre = buildComponents(sea(FrequencySampling::Centre));
    const ComponentSet random = buildComponents(sea(FrequencySampling::Random));
    const double hs = diagnose(centre).hsComponents;
    double centreDiff = 0.0;
    double randomDiff = 0.0;
    for (double t = 0.0; t < 60.0; t += 1.5) {
        centreDiff = std::max(centreDiff,
                              std::abs(evaluateReference(centre.components, 3, 4, t).dy -
                                       evaluateReference(centre.components, 3, 4, t + period).dy));
        randomDiff = std::max(randomDiff,
                              std::abs(evaluateReference(random.components, 3, 4, t).dy -
                                       evaluateReference(random.components, 3, 4, t + period).dy));
    }
    EXPECT_LT(centreDiff, 1e-9 * hs);
    EXPECT_GT(randomDiff, 0.25 * hs);
}

TEST(FrequencySampling, WindChangeMatchesTheBinCentreTransitionCellByCell) {
    // The wind model identifies cells by their bin frequency, so a transition with in-bin
    // frequencies keeps, creates and removes the same cells with the same amplitudes as one with
    // bin centres; only w (and k) differ, each inside its own bin.
    const auto run = [](FrequencySampling sampling) {
        SeaParams p = sea(sampling, 5);
        p.windSpeed = 8.0;
        WindModel model(p, TransitionParams{});
        model.setWind(14.0, degToRad(30.0));
        for (int i = 0; i < 4000 && !model.diagnostics().settled; ++i) {
            model.step(0.5);
        }
        EXPECT_TRUE(model.diagnostics().settled);
        return model.waves();
    };
    const std::vector<WaveComponent> centre = run(FrequencySampling::Centre);
    const std::vector<WaveComponent> random = run(FrequencySampling::Random);
    ASSERT_EQ(random.size(), centre.size());
    for (std::size_t n = 0; n < random.size(); ++n) {
        const WaveComponent& c = random[n];
        EXPECT_EQ(c.wBin, centre[n].w);
        EXPECT_EQ(c.amplitude, centre[n].amplitude);
        EXPECT_EQ(c.theta, centre[n].theta);
        EXPECT_EQ(c.dw, centre[n].dw);
        EXPECT_GE(c.w, c.wBin - 0.5 * c.dw);
        EXPECT_LT(c.w, c.wBin + 0.5 * c.dw);
        EXPECT_DOUBLE_EQ(c.k, c.w * c.w / 9.8);
    }
}
