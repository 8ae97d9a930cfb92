// Record statistics: exact values for a sinusoid, and the seed paper's sea at a point: with random
// in-bin frequencies 30 half-hour records average to the spectrum's Hs, with bin centres every
// record repeats itself after 4 pi / dw.
#include <seastate/core/Angles.h>
#include <seastate/core/ComponentSet.h>
#include <seastate/core/Diagnostics.h>
#include <seastate/core/RecordStatistics.h>
#include <seastate/core/ReferenceEvaluator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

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
    // Segment 2048 at 10 Hz: df = 0.0049 Hz, the peak bin holds 0.1 Hz to half a bin.
    EXPECT_NEAR(1.0 / s.tp, 0.1, 0.5 * 10.0 / 2048);
    // A periodic record repeats: lag a multiple of 10 s, correlation 1 to rounding.
    EXPECT_NEAR(std::remainder(s.repeatLag, 10.0), 0.0, 1e-9);
    // Normalised by the whole record's variance: the overlap holds a partial period, O(1e-4).
    EXPECT_NEAR(s.repeatCorrelation, 1.0, 1e-3);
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
