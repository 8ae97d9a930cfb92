// Eulerian wave gauges: the Newton inversion against a brute-force search of rest points, folding,
// and the mean level at a fixed position against the set-down formula of docs/gauges.md.
#include <seastate/core/Angles.h>
#include <seastate/core/ComponentSet.h>
#include <seastate/core/ReferenceEvaluator.h>
#include <seastate/core/WaveGauge.h>

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <map>

using namespace seastate::core;

namespace {

std::vector<WaveComponent> sea(double wind, int directions, std::uint64_t seed = 7) {
    SeaParams p;
    p.windSpeed = wind;
    p.directions = directions;
    p.direction = degToRad(30.0);
    p.seed = seed;
    return buildComponents(p).components;
}

/// The rms slope s = sqrt(sum (q k a)^2 / 2) (dimensionless): the expansion parameter of the
/// inverse map (its first-order correction to the mean is of order s^2 a, the next s^4 a).
double rmsSlope(const std::vector<WaveComponent>& waves) {
    double sum = 0.0;
    for (const WaveComponent& c : waves) {
        sum += std::pow(c.horizontalScale * c.k * c.amplitude, 2) / 2.0;
    }
    return std::sqrt(sum);
}

/// Largest and smallest singular values of the horizontal map's Jacobian matrix at a sample.
std::pair<double, double> singularValues(const SurfaceSample& s) {
    const double a = 1.0 + s.dXdx0, b = s.dXdz0, c = s.dZdx0, d = 1.0 + s.dZdz0;
    const double f = a * a + b * b + c * c + d * d; // sum of squares = s1^2 + s2^2
    const double det = std::abs(a * d - b * c);     // s1 s2
    const double root = std::sqrt(std::max(0.0, f * f / 4.0 - det * det));
    return {std::sqrt(f / 2.0 + root), std::sqrt(std::max(0.0, f / 2.0 - root))};
}

double displacementBound(const std::vector<WaveComponent>& waves) {
    double sum = 0.0;
    for (const WaveComponent& c : waves) {
        sum += c.horizontalScale * c.amplitude;
    }
    return sum;
}

struct Found {
    double x0 = 0.0, z0 = 0.0, spacing = 0.0;
};

/// The rest point whose displaced point lies nearest (x, z): a grid of rest points over every
/// place the pre-image can be (|x0 - x| <= sum q a), then grids ten times finer around the best
/// point, down to `finest` (m).
Found bruteForce(const std::vector<WaveComponent>& waves, double x, double z, double t,
                 double finest) {
    Found best{x, z, displacementBound(waves) / 40.0};
    int half = 40;
    while (true) {
        double bestDistance = std::numeric_limits<double>::infinity();
        const Found centre = best;
        for (int i = -half; i <= half; ++i) {
            for (int j = -half; j <= half; ++j) {
                const double x0 = centre.x0 + i * centre.spacing;
                const double z0 = centre.z0 + j * centre.spacing;
                const SurfaceSample s = evaluateReference(waves, x0, z0, t);
                const double d = std::hypot(x0 + s.dx - x, z0 + s.dz - z);
                if (d < bestDistance) {
                    bestDistance = d;
                    best.x0 = x0;
                    best.z0 = z0;
                }
            }
        }
        if (centre.spacing <= finest) {
            return best;
        }
        best.spacing = centre.spacing / 10.0;
        half = 20; // +-2 of the previous spacing
    }
}

} // namespace

TEST(WaveGauge, NewtonMatchesABruteForceSearchOfRestPoints) {
    const std::vector<WaveComponent> waves = sea(10.0, 8);
    constexpr double kFinest = 1e-8;
    for (const auto& [x, z, t] : {std::tuple{0.0, 0.0, 0.0},
                                  {37.5, -12.0, 17.3},
                                  {-210.0, 95.0, 123.4},
                                  {1.0e4, 2.0e3, 3600.0}}) {
        const GaugeReading r = solveGauge(waves, x, z, t, x, z);
        ASSERT_EQ(r.status, GaugeStatus::Converged);
        EXPECT_LE(r.residual, 1e-9);
        EXPECT_LE(r.iterations, 6);
        const Found b = bruteForce(waves, x, z, t, kFinest);
        // Locally the map is linear with singular values s1 >= s2 > 0: some grid point of spacing
        // h lies within h / sqrt(2) of the pre-image, so the nearest image is within
        // s1 h / sqrt(2) of the gauge and its rest point within (s1 / s2) h / sqrt(2) of the
        // pre-image; Newton's own error is at most residual / s2.
        const auto [s1, s2] = singularValues(r.sample);
        ASSERT_GT(s2, 0.0);
        const double tolerance = s1 / s2 * kFinest / std::sqrt(2.0) + 1e-9 / s2;
        EXPECT_NEAR(r.x0, b.x0, tolerance);
        EXPECT_NEAR(r.z0, b.z0, tolerance);
        const SurfaceSample s = evaluateReference(waves, b.x0, b.z0, t);
        // eta changes with the rest point by its gradient (plus rounding).
        const double slope = std::hypot(s.dYdx0, s.dYdz0);
        EXPECT_NEAR(r.sample.dy, s.dy, slope * std::sqrt(2.0) * tolerance + 1e-12);
        EXPECT_NEAR(r.sample.dx, x - r.x0, 1e-9);
        EXPECT_NEAR(r.sample.dz, z - r.z0, 1e-9);
    }
}

TEST(WaveGauge, ARecordTakesAFewNewtonStepsPerSample) {
    const std::vector<WaveComponent> waves = sea(14.0, 16);
    WaveGauge gauge(50.0, -20.0);
    int most = 0;
    long total = 0;
    constexpr int kSamples = 2000;
    for (int n = 0; n < kSamples; ++n) {
        const GaugeReading r = gauge.read(waves, 0.25 * n);
        ASSERT_EQ(r.status, GaugeStatus::Converged) << "t = " << 0.25 * n;
        ASSERT_LE(r.residual, 1e-9);
        most = std::max(most, r.iterations);
        total += r.iterations;
    }
    // Newton converges quadratically: from the previous sample's rest point (an error of about
    // the particle speed times dt, a few cm) two steps reach 1e-9 m, a third now and then.
    EXPECT_LE(most, 5);
    EXPECT_LE(static_cast<double>(total) / kSamples, 3.5);
}

TEST(WaveGauge, LargeCoordinatesConvergeToTheRoundingOfThePosition) {
    const std::vector<WaveComponent> waves = sea(10.0, 8);
    const GaugeReading r = solveGauge(waves, 3.0e6, -1.0e6, 1.0e5, 3.0e6, -1.0e6);
    ASSERT_EQ(r.status, GaugeStatus::Converged);
    EXPECT_LE(r.residual, 16.0 * std::numeric_limits<double>::epsilon() * 4.0e6);
}

TEST(WaveGauge, AFoldingSurfaceIsReportedNotMeasured) {
    // One wave with k a = 1.5: J = 1 - k a cos p < 0 near the crest (p = 0).
    WaveComponent c;
    c.w = 1.0;
    c.k = 1.0 / 9.8;
    c.amplitude = 1.5 / c.k;
    const std::vector<WaveComponent> waves{c};
    // At t = 0 the crest's rest point is x0 = 0 and it stays at x = 0: J = -0.5 there.
    const GaugeReading crest = solveGauge(waves, 0.0, 0.0, 0.0, 0.0, 0.0);
    EXPECT_EQ(crest.status, GaugeStatus::Folded);
    EXPECT_LE(crest.sample.jacobian, 0.0);
    // Under the trough (p = pi, J = 2.5) the gauge reads the trough.
    const double trough = kPi / c.k;
    const GaugeReading r = solveGauge(waves, trough, 0.0, 0.0, trough, 0.0);
    ASSERT_EQ(r.status, GaugeStatus::Converged);
    EXPECT_NEAR(r.sample.dy, -c.amplitude, 1e-9);
}

TEST(WaveGauge, RefusesNonFiniteInputAndBadParams) {
    const std::vector<WaveComponent> waves = sea(10.0, 4);
    EXPECT_THROW(solveGauge(waves, std::nan(""), 0.0, 0.0, 0.0, 0.0), std::invalid_argument);
    EXPECT_THROW(WaveGauge(0.0, std::numeric_limits<double>::infinity()), std::invalid_argument);
    GaugeSolverParams p;
    p.maxIterations = 0;
    EXPECT_THROW(solveGauge(waves, 0.0, 0.0, 0.0, 0.0, 0.0, p), std::invalid_argument);
}

TEST(WaveGauge, NoFoldIsReportedBelowUnitSteepnessSum) {
    // One wave with k a = 0.9 < 1: one-to-one, every sample over a period converges.
    WaveComponent c;
    c.w = 0.8;
    c.k = 0.64 / 9.8;
    c.amplitude = 0.9 / c.k;
    const std::vector<WaveComponent> waves{c};
    WaveGauge gauge(10.0, 0.0);
    for (int n = 0; n < 200; ++n) {
        const GaugeReading r = gauge.read(waves, kTwoPi / c.w * n / 200.0);
        ASSERT_EQ(r.status, GaugeStatus::Converged);
    }
}

namespace {

/// Means over one exact period of the record at a gauge and at a rest point at (x, z).
struct Means {
    double eulerian = 0.0;
    double lagrangian = 0.0;
};

/// The class-3 sea of 10 m/s has w_i = 0.4 + (i - 1/2) 0.1 = odd multiples of 0.05 rad/s: both
/// records repeat after T = 2 pi / 0.05 s, and a mean over N equal steps of T is the exact time
/// mean (the first-order terms sum to 0; the Eulerian record's harmonics alias only from order
/// N / 49 on, vanishingly small).
Means periodMeans(const std::vector<WaveComponent>& waves, double x, double z) {
    constexpr double kPeriod = kTwoPi / 0.05;
    constexpr int kSamples = 4096;
    Means m;
    WaveGauge gauge(x, z);
    for (int n = 0; n < kSamples; ++n) {
        const double t = kPeriod * n / kSamples;
        const GaugeReading r = gauge.read(waves, t);
        EXPECT_EQ(r.status, GaugeStatus::Converged);
        m.eulerian += r.sample.dy / kSamples;
        m.lagrangian += evaluateReference(waves, x, z, t).dy / kSamples;
    }
    return m;
}

/// The second-order time mean at a fixed position when components share frequencies:
/// -sum over frequencies of (q k / 2) |sum_j a_j e_j exp(i p_j)|^2, e_j = (cos, sin) theta_j,
/// p_j the phase at (x, z) at t = 0 (docs/gauges.md); for distinct frequencies it is
/// -eulerianSetDown.
double sharedFrequencyMean(const std::vector<WaveComponent>& waves, double x, double z) {
    std::map<double, std::pair<std::complex<double>, std::complex<double>>> sums;
    std::map<double, double> qk;
    for (const WaveComponent& c : waves) {
        const double p = c.k * (x * std::cos(c.theta) + z * std::sin(c.theta)) + c.phase;
        const std::complex<double> e = c.amplitude * std::polar(1.0, p);
        sums[c.w].first += e * std::cos(c.theta);
        sums[c.w].second += e * std::sin(c.theta);
        qk[c.w] = c.horizontalScale * c.k;
    }
    double mean = 0.0;
    for (const auto& [w, v] : sums) {
        mean -= qk[w] / 2.0 * (std::norm(v.first) + std::norm(v.second));
    }
    return mean;
}

} // namespace

TEST(WaveGauge, EulerianMeanLevelIsBelowTheLagrangianOneBySumKaSquaredOverTwo) {
    // One direction: every component has its own frequency.
    const std::vector<WaveComponent> waves = sea(10.0, 1);
    const double slope = rmsSlope(waves);
    const double setDown = eulerianSetDown(waves);
    for (const auto& [x, z] : {std::pair{0.0, 0.0}, {123.0, -45.0}}) {
        const Means m = periodMeans(waves, x, z);
        EXPECT_NEAR(m.lagrangian, 0.0, 1e-12);
        // The mean is even in the amplitudes: its next term is smaller by the squared slope.
        EXPECT_NEAR(m.eulerian - m.lagrangian, -setDown, slope * slope * setDown)
            << "slope " << slope << " set-down " << setDown;
    }
}

TEST(WaveGauge, SharedFrequenciesAddAPositionDependentSecondOrderMean) {
    const std::vector<WaveComponent> waves = sea(10.0, 16);
    const double slope = rmsSlope(waves);
    for (const auto& [x, z] : {std::pair{0.0, 0.0}, {80.0, 30.0}}) {
        const double expected = sharedFrequencyMean(waves, x, z);
        const Means m = periodMeans(waves, x, z);
        EXPECT_NEAR(m.lagrangian, 0.0, 1e-12);
        EXPECT_NEAR(m.eulerian, expected, slope * slope * std::abs(expected))
            << "slope " << slope << " set-down " << eulerianSetDown(waves);
    }
}
