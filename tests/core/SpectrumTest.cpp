// Pierson-Moskowitz and JONSWAP against independently computed values and closed forms.
#include <seastate/core/spectra/Quadrature.h>
#include <seastate/core/spectra/Spectrum.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace seastate::core;

namespace {
// Reference values computed independently (Python's math module, double precision) from
// S = 8.1e-3 g^2 / w^5 exp(-0.74 (g / (u w))^4), g = 9.8. pow/exp each add an ulp or two, so
// 1e-13 relative is ample.
struct PmCase {
    double u, w, s;
};
constexpr PmCase kPmCases[] = {{10, 0.8, 0.4485224789532597},
                               {10, 0.5, 0.0004500150381932922},
                               {5, 1.5, 0.01184730628731079},
                               {20, 0.3, 1.6522355582793886},
                               {15, 2.0, 0.02410613462640733}};
} // namespace

TEST(PiersonMoskowitz, DensityMatchesIndependentValues) {
    for (const PmCase& c : kPmCases) {
        const PiersonMoskowitz pm({c.u, 9.8, 8.1e-3, 0.74});
        EXPECT_NEAR(pm.density(c.w), c.s, 1e-13 * c.s) << "u = " << c.u << ", w = " << c.w;
    }
}

TEST(PiersonMoskowitz, PeakIsTheMaximumAndMatchesTheCorrectedConstant) {
    const PiersonMoskowitz pm({10.0, 9.8, 8.1e-3, 0.74});
    // (4 beta / 5)^(1/4) g = 8.5961998238... for g = 9.8 (the paper's 8.656 is a misprint).
    EXPECT_NEAR(pm.peakFrequency() * 10.0, 8.596199823835917, 1e-13);
    // S is flat at the peak: one relative step of 1e-4 lowers S by O(1e-8) relative on both sides.
    const double wp = pm.peakFrequency();
    EXPECT_LT(pm.density(wp * (1 - 1e-4)), pm.density(wp));
    EXPECT_LT(pm.density(wp * (1 + 1e-4)), pm.density(wp));
}

TEST(PiersonMoskowitz, MomentsMatchClosedFormsAndQuadrature) {
    for (double u : {3.0, 10.0, 25.0}) {
        const PiersonMoskowitz pm({u, 9.8, 8.1e-3, 0.74});
        const double m0 = 8.1e-3 * std::pow(u, 4) / (4 * 0.74 * 9.8 * 9.8);
        EXPECT_NEAR(pm.moment(0), m0, 1e-14 * m0);
        for (int n = 0; n <= 2; ++n) {
            // Quadrature to 1e-12 over [w_p/5, 200 w_p] plus the analytic w^(n-5) tail beyond;
            // below w_p/5 S < e^-460. The tail's exp factor differs from 1 by < 1e-9.
            const double wp = pm.peakFrequency();
            const double hi = 200 * wp;
            const double body = integrate([&](double w) { return std::pow(w, n) * pm.density(w); },
                                          wp / 5, hi, 1e-13);
            const double tail = 8.1e-3 * 9.8 * 9.8 * std::pow(hi, n - 4) / (4.0 - n);
            EXPECT_NEAR(pm.moment(n), body + tail, 1e-9 * pm.moment(n)) << "n = " << n;
        }
    }
}

TEST(PiersonMoskowitz, HsClosedFormAndBandVariance) {
    const PiersonMoskowitz pm({10.0, 9.8, 8.1e-3, 0.74});
    EXPECT_NEAR(4 * std::sqrt(pm.moment(0)), 2.1351607116211704, 1e-13);
    const double band = pm.bandVariance(0.4, 2.5);
    const double numeric = integrate([&](double w) { return pm.density(w); }, 0.4, 2.5, 1e-14);
    EXPECT_NEAR(band, numeric, 1e-12 * numeric);
    EXPECT_LT(band, pm.moment(0));
}

TEST(PiersonMoskowitz, CalmSeaHasNoEnergy) {
    const PiersonMoskowitz pm({0.0, 9.8, 8.1e-3, 0.74});
    EXPECT_EQ(pm.density(1.0), 0.0);
    EXPECT_EQ(pm.moment(0), 0.0);
    EXPECT_EQ(pm.bandVariance(0.1, 5.0), 0.0);
    EXPECT_TRUE(std::isinf(pm.peakFrequency()));
}

TEST(PiersonMoskowitz, RejectsBadParameters) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(PiersonMoskowitz({-1.0, 9.8, 8.1e-3, 0.74}), std::invalid_argument);
    EXPECT_THROW(PiersonMoskowitz({nan, 9.8, 8.1e-3, 0.74}), std::invalid_argument);
    EXPECT_THROW(PiersonMoskowitz({10.0, 0.0, 8.1e-3, 0.74}), std::invalid_argument);
    EXPECT_THROW(PiersonMoskowitz({10.0, 9.8, 8.1e-3, 0.74}).moment(3), std::invalid_argument);
}

TEST(Jonswap, AlphaPeakAndDensityMatchHasselmannFits) {
    JonswapParams params;
    params.windSpeed = 10.0;
    params.fetch = 5e4; // g F / U^2 = 4900: below the fully developed limit, the fits as such
    const Jonswap j(params);
    EXPECT_EQ(j.effectiveFetch(), 5e4);
    // Independent values (Python): alpha = 0.076 (U^2/(F g))^0.22, w_p = 22 (g^2/(U F))^(1/3).
    EXPECT_NEAR(j.alpha(), 0.011721156230760884, 1e-15);
    EXPECT_NEAR(j.peakFrequency(), 1.2693558723410359, 1e-14);
    EXPECT_NEAR(j.density(j.peakFrequency()), 0.32296202615812686, 1e-13);
    EXPECT_NEAR(j.density(1.2), 0.2281333413036997, 1e-13);
    const double wp = j.peakFrequency();
    EXPECT_LT(j.density(wp * (1 - 1e-4)), j.density(wp));
    EXPECT_LT(j.density(wp * (1 + 1e-4)), j.density(wp));
}

TEST(Jonswap, MomentsMatchIndependentQuadrature) {
    JonswapParams params;
    params.windSpeed = 10.0;
    params.fetch = 5e4;
    const Jonswap j(params);
    // Reference: trapezoid rule in log w with 4e5 steps over [w_p/4, 400 w_p] plus the analytic
    // tail (Python); its own error is below 1e-9 relative, so 1e-8 is the tolerance.
    const double reference[3] = {0.13224346624200983, 0.20119668501936222, 0.3525760677350175};
    for (int n = 0; n <= 2; ++n) {
        EXPECT_NEAR(j.moment(n), reference[n], 1e-8 * reference[n]) << "n = " << n;
    }
}

TEST(Jonswap, RejectsBadFetchAndNames) {
    JonswapParams params;
    params.fetch = 0.0;
    EXPECT_THROW(Jonswap{params}, std::invalid_argument);
    EXPECT_THROW(parseName<SpectrumModel>("bretschneider"), std::invalid_argument);
    EXPECT_EQ(parseName<SpectrumModel>("jonswap"), SpectrumModel::Jonswap);
}
