// Periodic in-bin frequencies (FrequencySampling::Periodic): every w an integer multiple of
// 2 pi / T inside its own bin, no multiple twice, the same phases and amplitudes as bin centres,
// measured bins too, a period too short refused with the period it needs, the sea repeating
// exactly after T, and the wind model creating its new components on multiples inside the bin.
#include <seastate/core/common/Angles.h>
#include <seastate/core/measured/SpectrumText.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/core/wind/WindModel.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <stdexcept>

using namespace seastate::core;

namespace {

SeaParams periodicSea(double period = 3600.0) {
    SeaParams p;
    p.windSpeed = 12.0;
    p.directions = 16;
    p.seed = 7;
    p.frequencies = FrequencySampling::Periodic;
    p.repeatPeriod = period;
    return p;
}

/// Checks that every w is a distinct multiple of 2 pi / period (inside its own centred bin when
/// `centred`).
void expectDistinctMultiples(const std::vector<WaveComponent>& waves, double period,
                             bool centred = true) {
    const double step = 2.0 * kPi / period;
    std::set<long long> used;
    for (const WaveComponent& c : waves) {
        const double n = c.w / step;
        EXPECT_NEAR(n, std::round(n), 1e-9) << c.w;
        EXPECT_TRUE(used.insert(std::llround(n)).second) << "w = " << c.w << " twice";
        if (centred) {
            EXPECT_GE(c.w, c.wBin - 0.5 * c.dw - 1e-12);
            EXPECT_LT(c.w, c.wBin + 0.5 * c.dw);
        }
        EXPECT_DOUBLE_EQ(c.k, waveNumber(c.w, 9.8, kDeepWater));
    }
}

} // namespace

TEST(PeriodicSampling, DistinctMultiplesInsideEachBinKeepingPhasesAndEnergy) {
    const ComponentSet periodic = buildComponents(periodicSea());
    SeaParams centreParams = periodicSea();
    centreParams.frequencies = FrequencySampling::Centre;
    const ComponentSet centre = buildComponents(centreParams);
    ASSERT_EQ(periodic.components.size(), centre.components.size());
    expectDistinctMultiples(periodic.components, 3600.0);
    for (std::size_t n = 0; n < centre.components.size(); ++n) {
        EXPECT_EQ(periodic.components[n].phase, centre.components[n].phase);
        EXPECT_EQ(periodic.components[n].amplitude, centre.components[n].amplitude);
        EXPECT_EQ(periodic.components[n].wBin, centre.components[n].w);
    }
    EXPECT_EQ(diagnose(periodic).hsComponents, diagnose(centre).hsComponents);
}

TEST(PeriodicSampling, TheSeaRepeatsAfterThePeriod) {
    const double period = 2000.0;
    const ComponentSet set = buildComponents(periodicSea(period));
    for (const double t : {0.0, 13.7, 401.0}) {
        double a = 0.0;
        double b = 0.0;
        for (const WaveComponent& c : set.components) {
            a += c.amplitude * std::cos(c.k * 5.0 - c.w * t + c.phase);
            b += c.amplitude * std::cos(c.k * 5.0 - c.w * (t + period) + c.phase);
        }
        // w T is a multiple of 2 pi up to rounding of w (1e-16 relative) times w T (~3e3 rad).
        EXPECT_NEAR(a, b, 1e-9) << t;
    }
}

TEST(PeriodicSampling, APeriodTooShortNamesThePeriodItNeeds) {
    // 12 m/s: bins of 0.1 rad/s with 16 components need T >= 2 pi 16 / 0.1 = 1006 s, and
    // that period is enough (an interval of width W holds at least floor(W T / 2 pi) multiples).
    try {
        (void)buildComponents(periodicSea(1000.0));
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("at least 1006 s"), std::string::npos)
            << error.what();
    }
    expectDistinctMultiples(buildComponents(periodicSea(1006.0)).components, 1006.0);
    SeaParams bad = periodicSea(0.5);
    EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(PeriodicSampling, MeasuredBinsGetTheirOwnMultiples) {
    const MeasuredSpectrum m = parseSpectrumCsv("f,S\n0.08,1\n0.1,3\n0.13,2\n0.2,1\n", "t.csv");
    SeaParams p;
    p.spectrum = SpectrumModel::Measured;
    p.measured = std::make_shared<const MeasuredSpectrum>(m);
    p.directions = 4;
    p.frequencies = FrequencySampling::Periodic;
    p.repeatPeriod = 3600.0;
    const ComponentSet set = buildComponents(p);
    ASSERT_FALSE(set.components.empty());
    expectDistinctMultiples(set.components, 3600.0, false);
    for (const WaveComponent& c : set.components) {
        const auto bin = std::find_if(m.bins.begin(), m.bins.end(),
                                      [&](const MeasuredBin& b) { return b.w == c.wBin; });
        ASSERT_NE(bin, m.bins.end());
        EXPECT_GE(c.w, bin->wLow);
        EXPECT_LT(c.w, bin->wHigh);
    }
    EXPECT_NEAR(diagnose(set).hsComponents, 4.0 * std::sqrt(m.variance()), 1e-12);
}

TEST(PeriodicSampling, WindModelCreatesComponentsOnMultiplesInsideTheirBins) {
    SeaParams p = periodicSea();
    p.windSpeed = 8.0;
    WindModel model(p, TransitionParams{});
    model.setWind(14.0, degToRad(30.0));
    for (int i = 0; i < 4000 && !model.diagnostics().settled; ++i) {
        model.step(0.5);
    }
    EXPECT_TRUE(model.diagnostics().settled);
    const double step = 2.0 * kPi / 3600.0;
    for (const WaveComponent& c : model.waves()) {
        EXPECT_NEAR(c.w / step, std::round(c.w / step), 1e-9);
        EXPECT_GE(c.w, c.wBin - 0.5 * c.dw - 1e-12);
        EXPECT_LT(c.w, c.wBin + 0.5 * c.dw);
    }
}
