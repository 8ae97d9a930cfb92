// Record statistics: exact values for a sinusoid, and the seed paper's sea at a point: with random
// in-bin frequencies 30 half-hour records average to the spectrum's Hs, with bin centres every
// record repeats itself after 4 pi / dw.
#include <seastate/core/common/Angles.h>
#include <seastate/core/evaluation/ReferenceEvaluator.h>
#include <seastate/core/records/RecordStatistics.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>

using namespace seastate::core;

namespace {

/// eta(t) = dy of the rest point (0, 0) over [0, duration] in steps of dt.
void record(const ComponentSet& set, double duration, double dt, std::vector<double>& t,
            std::vector<double>& eta) {
    t.clear();
    eta.clear();
    const int n = static_cast<int>(std::lround(duration / dt)) + 1;
    for (int i = 0; i < n; ++i) {
        t.push_back(i * dt);
        eta.push_back(evaluateReference(set.components, 0.0, 0.0, i * dt).dy);
    }
}

} // namespace

TEST(RecordStatistics, SinusoidGivesTheTextbookValues) {
    // eta = cos(2 pi t / 10) over 2000 s, dt 0.1 s: 200 periods exactly.
    std::vector<double> t, eta;
    for (int i = 0; i <= 20000; ++i) {
        t.push_back(0.1 * i);
        eta.push_back(std::cos(kTwoPi * 0.1 * i / 10.0 + 0.3));
    }
    const RecordStatistics s = analyseRecord(t, eta);
    EXPECT_NEAR(s.sigma, std::sqrt(0.5), 1e-4);
    EXPECT_NEAR(s.hs, 4.0 * std::sqrt(0.5), 4e-4);
    // Hann leakage stays in the neighbouring bins, which are summed: Hm0 within 0.5 %.
    EXPECT_NEAR(s.hm0, s.hs, 0.005 * s.hs);
    EXPECT_NEAR(s.tz, 10.0, 1e-6);
    EXPECT_EQ(s.waves, 199);
    EXPECT_NEAR(s.hmax, 2.0, 1e-3); // sampled peaks: 1 - cos(pi / 100) below 2 at worst
    EXPECT_NEAR(s.hThird, 2.0, 1e-3);
    // Segment 4096 (a quarter of the record) at 10 Hz: df = 0.0024 Hz, the peak bin holds
    // 0.1 Hz to half a bin.
    EXPECT_EQ(s.segment, 4096);
    EXPECT_NEAR(1.0 / s.tp, 0.1, 0.5 * 10.0 / 4096);
    EXPECT_TRUE(s.tpResolved);
    // A periodic record repeats: lag a multiple of 10 s, correlation 1 to rounding.
    EXPECT_NEAR(std::remainder(s.repeatLag, 10.0), 0.0, 1e-9);
    // Normalised over the overlap itself: a correlation, 1 to rounding and never above it.
    EXPECT_NEAR(s.repeatCorrelation, 1.0, 1e-9);
    EXPECT_LE(s.repeatCorrelation, 1.0);
}

TEST(RecordStatistics, BadRecordsAreRefused) {
    std::vector<double> t(100), eta(100, 0.0);
    for (int i = 0; i < 100; ++i) {
        t[i] = i;
    }
    t[50] = 50.5;
    EXPECT_THROW(analyseRecord(t, eta), std::invalid_argument);
    t[50] = 50.0;
    eta[3] = std::nan("");
    EXPECT_THROW(analyseRecord(t, eta), std::invalid_argument);
    EXPECT_THROW(analyseRecord({0, 1, 2}, {0, 0, 0}), std::invalid_argument);
    eta[3] = 0.0;
    RecordOptions bad;
    bad.segment = 100;
    EXPECT_THROW(analyseRecord(t, eta, bad), std::invalid_argument);
    EXPECT_NO_THROW(analyseRecord(t, eta)); // a flat record is valid: all zero
}

TEST(RecordStatistics, RandomFrequenciesAverageToTheSpectrumsHsAndCentresRepeat) {
    // Half-hour records at the rest point (0, 0) of the 10 m/s sea, 30 seeds. The sampling error
    // of Hs from one record is about 1 / sqrt(number of independent waves) ~ 4 % for ~320
    // waves; the mean of 30 is good to ~0.7 %, so 2 % is a 3-sigma bound.
    double hsRandom = 0.0;
    double hsCentre = 0.0;
    double worstRandomRepeat = 0.0;
    double worstCentreRepeat = 1.0;
    const double period = 4.0 * kPi / 0.1; // class 3: dw = 0.1 rad/s
    std::vector<double> t, eta;
    double hsSpectrum = 0.0;
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
        SeaParams p;
        p.seed = seed;
        p.frequencies = FrequencySampling::Random;
        const ComponentSet random = buildComponents(p);
        hsSpectrum = diagnose(random).hsComponents;
        record(random, 1800.0, 0.5, t, eta);
        const RecordStatistics r = analyseRecord(t, eta);
        hsRandom += r.hs / 30.0;
        worstRandomRepeat = std::max(worstRandomRepeat, r.repeatCorrelation);

        p.frequencies = FrequencySampling::Centre;
        record(buildComponents(p), 1800.0, 0.5, t, eta);
        const RecordStatistics c = analyseRecord(t, eta);
        hsCentre += c.hs / 30.0;
        worstCentreRepeat = std::min(worstCentreRepeat, c.repeatCorrelation);
        // The lag found is a multiple of 4 pi / dw, to the nearest sample (0.25 s).
        EXPECT_NEAR(std::remainder(c.repeatLag, period), 0.0, 0.25 + 1e-9) << "seed " << seed;
    }
    std::cout << "spectrum Hs " << hsSpectrum << " m; mean record Hs: random " << hsRandom
              << " m, centres " << hsCentre << " m; repeat correlation: random at most "
              << worstRandomRepeat << ", centres at least " << worstCentreRepeat << '\n';
    EXPECT_NEAR(hsRandom, hsSpectrum, 0.02 * hsSpectrum);
    // Centres: the record is 4 pi / dw periodic (correlation 1 up to the half-sample offset of
    // the lag); random: no lag beyond 20 Tz comes close.
    EXPECT_GT(worstCentreRepeat, 0.99);
    EXPECT_LT(worstRandomRepeat, 0.6);
}

TEST(RecordStatistics, ChiSquareQuantilesMatchTheTables) {
    // Abramowitz and Stegun table 26.8 (and the exact nu = 2 case, -2 ln(1 - p)).
    EXPECT_NEAR(chiSquareQuantile(0.95, 1.0), 3.841459, 1e-6);
    EXPECT_NEAR(chiSquareQuantile(0.05, 10.0), 3.940299, 1e-6);
    EXPECT_NEAR(chiSquareQuantile(0.95, 10.0), 18.307038, 1e-6);
    EXPECT_NEAR(chiSquareQuantile(0.975, 30.0), 46.979242, 1e-6);
    EXPECT_NEAR(chiSquareQuantile(0.05, 100.0), 77.929465, 1e-6);
    for (double p : {0.01, 0.05, 0.5, 0.95}) {
        EXPECT_NEAR(chiSquareQuantile(p, 2.0), -2.0 * std::log(1.0 - p), 1e-9);
    }
    EXPECT_THROW(chiSquareQuantile(1.0, 3.0), std::invalid_argument);
    EXPECT_THROW(chiSquareQuantile(0.5, 0.0), std::invalid_argument);
}

namespace {

/// Gaussian white noise of variance 1 at dt: one-sided density 2 dt (m^2/Hz). Box-Muller on
/// mt19937_64's raw output (the same numbers on every standard library).
std::vector<double> whiteNoise(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    const auto unit = [&] { return (static_cast<double>(random() >> 11U) + 0.5) * 0x1.0p-53; };
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; i += 2) {
        const double r = std::sqrt(-2.0 * std::log(unit()));
        const double a = kTwoPi * unit();
        x[i] = r * std::cos(a);
        if (i + 1 < n) {
            x[i + 1] = r * std::sin(a);
        }
    }
    return x;
}

} // namespace

TEST(RecordStatistics, TheWelchBandHoldsTheTrueDensityAtItsConfidence) {
    constexpr double kDt = 0.5;
    constexpr std::size_t kSamples = 4096;
    int inside = 0, bins = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const std::vector<double> eta = whiteNoise(kSamples, seed);
        std::vector<double> t(kSamples);
        for (std::size_t i = 0; i < kSamples; ++i) {
            t[i] = kDt * static_cast<double>(i);
        }
        const RecordStatistics s = analyseRecord(t, eta);
        // The segment follows the record: a quarter of it, 7 half-overlapping segments.
        ASSERT_EQ(s.segment, 1024);
        ASSERT_EQ(s.segments, 7);
        EXPECT_DOUBLE_EQ(s.df, 1.0 / (1024 * kDt));
        // Hann at 50 % overlap: rho = sum over the overlap of sin^2 cos^2 / sum of sin^4 = 1/6
        // (Harris 1978's 16.7 %), nu = 14 / (1 + 2 (6/7) / 36).
        EXPECT_NEAR(s.dof, 14.0 / (1.0 + 2.0 * (6.0 / 7.0) / 36.0), 1e-9);
        for (std::size_t k = 1; k + 1 < s.density.size(); ++k) {
            inside += s.densityLow[k] <= 2.0 * kDt && 2.0 * kDt <= s.densityHigh[k] ? 1 : 0;
            ++bins;
        }
    }
    // 20 x 511 bins (neighbours correlated by the window): the share inside is 0.9 to about
    // +-0.015.
    const double share = static_cast<double>(inside) / bins;
    std::printf("white noise: %.4f of the densities inside their 90 %% band\n", share);
    EXPECT_NEAR(share, 0.9, 0.02);
}

TEST(RecordStatistics, AShortRecordDoesNotClaimAPeakPeriod) {
    // The 14 m/s PM sea peaks at 2 pi u / 8.596 = 10.23 s. Forty seconds at 0.1 s cannot
    // resolve that (four peak periods); an hour can (352).
    SeaParams p;
    p.windSpeed = 14.0;
    p.frequencies = FrequencySampling::Random;
    p.seed = 3;
    const ComponentSet set = buildComponents(p);
    std::vector<double> t, eta;
    record(set, 40.0, 0.1, t, eta);
    const RecordStatistics brief = analyseRecord(t, eta);
    EXPECT_FALSE(brief.tpResolved);
    EXPECT_LE(brief.tp, 1.0 / brief.df + 1e-9); // at most the segment's own length
    record(set, 3600.0, 0.5, t, eta);
    const RecordStatistics hour = analyseRecord(t, eta);
    EXPECT_TRUE(hour.tpResolved);
    EXPECT_EQ(hour.segment, 1024); // 7201 samples: a quarter is 1800, so 1024
    EXPECT_NEAR(hour.tp, kTwoPi * 14.0 / 8.596, 0.15 * 10.23);
    // Every wave's height is kept, highest first, and matches the summary.
    ASSERT_EQ(static_cast<int>(hour.waveHeights.size()), hour.waves);
    EXPECT_DOUBLE_EQ(hour.waveHeights.front(), hour.hmax);
    EXPECT_TRUE(std::is_sorted(hour.waveHeights.rbegin(), hour.waveHeights.rend()));
}
