// JONSWAP's growth limits: the fetch stops at the fully developed sea (Hs never above
// Pierson-Moskowitz's for the same wind), and the simulated band follows a peak that leaves the
// table's band, so the components keep at least 95 % of the spectrum's energy.
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/core/spectra/Spectrum.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace seastate::core;

namespace {

SeaParams jonswapSea(double wind, double fetch) {
    SeaParams p;
    p.windSpeed = wind;
    p.spectrum = SpectrumModel::Jonswap;
    p.fetch = fetch;
    return p;
}

} // namespace

TEST(JonswapLimits, FullyDevelopedFetchIsWherePeakOrEnergyReachesPiersonMoskowitz) {
    const double x = Jonswap::fullyDevelopedFetch(JonswapParams{});
    // The peaks meet at 22^3 / 0.592^(3/4) = 1.578e4; with gamma = 3.3 the energy reaches PM's
    // first, at X = 9764 (the gamma = 1 shape integral is 1/5; 3.3 raises it to about 0.30).
    EXPECT_LE(x, std::pow(22.0, 3) / std::pow(0.8 * 0.74, 0.75) * (1 + 1e-12));
    EXPECT_NEAR(x, 9764.0, 1.0);
    std::cout << "fully developed g F / U^2 = " << x << '\n';
    // Beyond the limit the spectrum no longer changes.
    JonswapParams a;
    a.windSpeed = 12.0;
    a.fetch = 2.0 * x * 144.0 / 9.8;
    JonswapParams b = a;
    b.fetch = 1e8;
    EXPECT_EQ(Jonswap(a).density(0.7), Jonswap(b).density(0.7));
    EXPECT_NEAR(Jonswap(a).effectiveFetch(), x * 144.0 / 9.8, 1e-9 * a.fetch);
    // Below it nothing changes: the 50 km fetch of a 10 m/s wind (X = 4900) is used as is.
    JonswapParams c;
    c.fetch = 5e4;
    EXPECT_EQ(Jonswap(c).effectiveFetch(), 5e4);
}

TEST(JonswapLimits, HsNeverExceedsPiersonMoskowitzAndComponentsKeepTheEnergy) {
    double worstShare = 1.0;
    double worstRatio = 0.0;
    for (double wind : {0.5, 1.0, 3.0, 5.0, 8.0, 10.0, 14.0, 20.0, 30.0, 40.0}) {
        const PiersonMoskowitz pm({wind, 9.8, 8.1e-3, 0.74});
        const double hsPm = significantHeight(pm.moment(0));
        for (double fetch : {10.0, 100.0, 1e3, 1e4, 3e4, 1e5, 3e5, 1e6, 1e7, 1e8}) {
            SCOPED_TRACE(::testing::Message() << wind << " m/s, fetch " << fetch << " m");
            const SeaParams p = jonswapSea(wind, fetch);
            const ComponentSet set = buildComponents(p);
            const SeaDiagnostics d = diagnose(set);
            // Hs of the full spectrum: the cap makes equality possible, rounding only above.
            EXPECT_LE(d.hsFull, hsPm * (1.0 + 1e-9));
            const double m0 = makeSpectrum(p.spectrumParams())->moment(0);
            const double share = componentVariance(set.components) / m0;
            EXPECT_GE(share, kMinBandEnergyShare);
            // The midpoint sum may exceed m0 a little where dw is coarse for the narrow peak.
            worstShare = std::min(worstShare, share);
            worstRatio = std::max(worstRatio, d.hsFull / hsPm);
        }
    }
    std::cout << "lowest energy share kept " << worstShare << ", highest Hs / Hs_PM " << worstRatio
              << '\n';
}

TEST(JonswapLimits, TableBandStaysWhenItHoldsTheSpectrum) {
    // 10 m/s over 100 km: the class-3 band holds the spectrum; nothing changes.
    const SeaParams p = jonswapSea(10.0, 1e5);
    const FrequencyBand band = simulatedBand(p);
    EXPECT_EQ(band.wMin, 0.4);
    EXPECT_EQ(band.count, 21);
    // 10 m/s over 2 km: w_p = 3.2 rad/s lies above the table's 2.5 rad/s; the band follows it.
    const SeaParams shortFetch = jonswapSea(10.0, 2e3);
    const double wp = makeSpectrum(shortFetch.spectrumParams())->peakFrequency();
    const FrequencyBand moved = simulatedBand(shortFetch);
    EXPECT_GT(wp, 2.5);
    EXPECT_TRUE(moved.contains(wp));
    EXPECT_LE(moved.wMin, 0.7 * wp);
    EXPECT_GE(moved.wMax, 3.0 * wp - 1e-9);
}
