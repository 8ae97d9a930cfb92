// Eulerian wave gauges: the Newton inversion against a brute-force search of rest points, folding,
// and the mean level at a fixed position against the set-down formula of docs/gauges.md.
#include <seastate/core/common/Angles.h>
#include <seastate/core/evaluation/ReferenceEvaluator.h>
#include <seastate/core/records/WaveGauge.h>
#include <seastate/core/spectra/ComponentSet.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <map>
#include <tuple>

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

TEST(WaveGauge, AFoldingSurfaceReadsItsHighestCrossing) {
    // One wave with k a = 1.5: J = 1 - k a cos p < 0 near the crest (p = 0), a loop there.
    WaveComponent c;
    c.w = 1.0;
    c.k = 1.0 / 9.8;
    c.amplitude = 1.5 / c.k;
    const std::vector<WaveComponent> waves{c};
    // At t = 0 the gauge at x = 0 has three rest points: u = k x0 = 0 (the loop's top, y = a,
    // J = -0.5) and u = +-1.49578 (u = 1.5 sin u: the loop's crossing, y = a cos u).
    const std::vector<GaugeReading> all = findRestPoints(waves, 0.0, 0.0, 0.0);
    ASSERT_EQ(all.size(), 3U);
    EXPECT_NEAR(all[0].x0 * c.k, -1.4957815, 1e-6);
    EXPECT_NEAR(all[1].x0, 0.0, 1e-9);
    EXPECT_NEAR(all[2].x0 * c.k, 1.4957815, 1e-6);
    WaveGauge gauge(0.0, 0.0);
    const GaugeReading crest = gauge.read(waves, 0.0);
    EXPECT_EQ(crest.status, GaugeStatus::Folded);
    EXPECT_EQ(crest.crossings, 3);
    EXPECT_NEAR(crest.sample.dy, c.amplitude, 1e-9); // a wire gauge wets up to the loop's top
    // Under the trough (p = pi, J = 2.5) the gauge reads the trough.
    const double trough = kPi / c.k;
    const GaugeReading r = readGauge(waves, trough, 0.0, 0.0, trough, 0.0);
    ASSERT_EQ(r.status, GaugeStatus::Converged);
    EXPECT_EQ(r.crossings, 1);
    EXPECT_NEAR(r.sample.dy, -c.amplitude, 1e-9);
}

namespace {

/// A steep two-component sea in two directions (30 and 55 degrees), deep water: k a = 1.5 on
/// a 60 m wave and 0.35 on a 23 m one, so the crests of the long wave fold where the short
/// one adds to them.
std::vector<WaveComponent> steepSea() {
    std::vector<WaveComponent> waves;
    for (const auto& [wavelength, steepness, degrees, phase] :
         {std::tuple{60.0, 1.5, 30.0, 0.3}, {23.0, 0.35, 55.0, 2.0}}) {
        WaveComponent c;
        c.k = kTwoPi / wavelength;
        c.w = std::sqrt(9.8 * c.k);
        c.theta = degToRad(degrees);
        c.phase = phase;
        c.amplitude = steepness / c.k;
        waves.push_back(c);
    }
    return waves;
}

struct PreImage {
    double x0 = 0.0, z0 = 0.0, eta = 0.0;
};

/// Every rest point displaced onto (x, z), found without the inversion under test: the square
/// |x0 - x|, |z0 - z| <= sum a (which holds every pre-image) on a grid of `cells` x `cells`,
/// each cell cut into two triangles whose images (linear interpolation of the map) are tested
/// for containing the gauge; each hit is refined by Newton from its barycentric point and
/// kept when new. A pre-image lies in the triangle whose image holds the gauge to the map's
/// curvature over a cell, so hits near an edge are found from both sides and merged.
std::vector<PreImage> bruteForcePreImages(const std::vector<WaveComponent>& waves, double x,
                                          double z, double t, int cells) {
    const double reach = displacementBound(waves) * 1.02;
    const double h = 2.0 * reach / cells;
    const int n = cells + 1;
    std::vector<double> fx(static_cast<std::size_t>(n * n)), fz(fx.size());
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            const double x0 = x - reach + i * h, z0 = z - reach + j * h;
            const SurfaceSample s = evaluateReference(waves, x0, z0, t);
            fx[static_cast<std::size_t>(i * n + j)] = x0 + s.dx - x;
            fz[static_cast<std::size_t>(i * n + j)] = z0 + s.dz - z;
        }
    }
    std::vector<PreImage> found;
    const auto refine = [&](double x0, double z0) {
        for (int step = 0; step < 50; ++step) {
            const SurfaceSample s = evaluateReference(waves, x0, z0, t);
            const double rx = x0 + s.dx - x, rz = z0 + s.dz - z;
            if (std::hypot(rx, rz) < 1e-11) {
                for (const PreImage& p : found) {
                    if (std::hypot(p.x0 - x0, p.z0 - z0) < 1e-6) {
                        return;
                    }
                }
                found.push_back({x0, z0, s.dy});
                return;
            }
            const double j = s.jacobian;
            x0 -= ((1.0 + s.dZdz0) * rx - s.dXdz0 * rz) / j;
            z0 -= (-s.dZdx0 * rx + (1.0 + s.dXdx0) * rz) / j;
        }
    };
    for (int i = 0; i < cells; ++i) {
        for (int j = 0; j < cells; ++j) {
            const auto at = [&](int di, int dj) {
                return static_cast<std::size_t>((i + di) * n + j + dj);
            };
            for (const auto& tri : {std::array<std::pair<int, int>, 3>{{{0, 0}, {1, 0}, {1, 1}}},
                                    std::array<std::pair<int, int>, 3>{{{0, 0}, {1, 1}, {0, 1}}}}) {
                const std::size_t p0 = at(tri[0].first, tri[0].second);
                const std::size_t p1 = at(tri[1].first, tri[1].second);
                const std::size_t p2 = at(tri[2].first, tri[2].second);
                // Barycentric coordinates of the origin (the gauge) in the image triangle.
                const double ax = fx[p1] - fx[p0], az = fz[p1] - fz[p0];
                const double bx = fx[p2] - fx[p0], bz = fz[p2] - fz[p0];
                const double det = ax * bz - az * bx;
                if (det == 0.0) {
                    continue;
                }
                const double u = (-fx[p0] * bz + fz[p0] * bx) / det;
                const double v = (ax * -fz[p0] - az * -fx[p0]) / det;
                constexpr double kSlack = 0.05; // a pre-image near an edge, image curved
                if (u >= -kSlack && v >= -kSlack && u + v <= 1.0 + kSlack) {
                    const double x0 = x - reach +
                                      h * (i + tri[0].first + u * (tri[1].first - tri[0].first) +
                                           v * (tri[2].first - tri[0].first));
                    const double z0 = z - reach +
                                      h * (j + tri[0].second + u * (tri[1].second - tri[0].second) +
                                           v * (tri[2].second - tri[0].second));
                    refine(x0, z0);
                }
            }
        }
    }
    return found;
}

double highest(const std::vector<PreImage>& all) {
    double best = -std::numeric_limits<double>::infinity();
    for (const PreImage& p : all) {
        best = std::max(best, p.eta);
    }
    return best;
}

} // namespace

TEST(WaveGauge, EveryPreImageOfASteepSeaMatchesABruteForceSearch) {
    const std::vector<WaveComponent> waves = steepSea();
    const double x = 12.0, z = -5.0;
    const double period = kTwoPi / waves[0].w;
    int single = 0, triple = 0;
    double largest = 0.0; // largest |eta - brute force| (m)
    WaveGauge gauge(x, z);
    for (int n = 0; n < 120; ++n) {
        const double t = 2.0 * period * n / 120.0;
        const std::vector<PreImage> brute = bruteForcePreImages(waves, x, z, t, 240);
        ASSERT_FALSE(brute.empty());
        const std::vector<GaugeReading> all = findRestPoints(waves, x, z, t);
        ASSERT_EQ(all.size(), brute.size()) << "t = " << t;
        for (const GaugeReading& r : all) {
            double nearest = std::numeric_limits<double>::infinity();
            for (const PreImage& p : brute) {
                nearest = std::min(nearest, std::hypot(p.x0 - r.x0, p.z0 - r.z0));
            }
            EXPECT_LT(nearest, 1e-6) << "t = " << t;
        }
        const GaugeReading reading = gauge.read(waves, t);
        ASSERT_NE(reading.status, GaugeStatus::NotConverged);
        EXPECT_EQ(reading.crossings, static_cast<int>(brute.size())) << "t = " << t;
        EXPECT_EQ(reading.status, brute.size() > 1 ? GaugeStatus::Folded : GaugeStatus::Converged);
        largest = std::max(largest, std::abs(reading.sample.dy - highest(brute)));
        single += brute.size() == 1 ? 1 : 0;
        triple += brute.size() == 3 ? 1 : 0;
    }
    EXPECT_GE(single, 10); // both kinds of sample occur in two periods
    EXPECT_GE(triple, 5);
    EXPECT_LT(largest, 1e-9);
    std::printf("steep sea: %d single, %d triple of 120; largest eta error %.3g m\n", single,
                triple, largest);
}

TEST(WaveGauge, ARecordStartedInsideAFoldReadsTheSameAsOneStartedBefore) {
    const std::vector<WaveComponent> waves = steepSea();
    const double x = 12.0, z = -5.0;
    const double period = kTwoPi / waves[0].w;
    // The first fold of the record, by brute force.
    double inside = -1.0;
    for (int n = 0; n < 60 && inside < 0.0; ++n) {
        const double t = 2.0 * period * n / 60.0;
        if (bruteForcePreImages(waves, x, z, t, 240).size() == 3) {
            inside = t;
        }
    }
    ASSERT_GT(inside, 0.0);
    WaveGauge early(x, z), late(x, z);
    for (int n = 0; n < 40; ++n) {
        const double t = inside - period / 2.0 + period * n / 20.0;
        const GaugeReading e = early.read(waves, t);
        if (t >= inside) {
            const GaugeReading l = late.read(waves, t);
            ASSERT_NE(l.status, GaugeStatus::NotConverged);
            EXPECT_EQ(l.crossings, e.crossings) << "t = " << t;
            EXPECT_NEAR(l.sample.dy, e.sample.dy, 1e-9) << "t = " << t;
        }
    }
    EXPECT_EQ(WaveGauge(x, z).read(waves, inside).status, GaugeStatus::Folded);
}

TEST(WaveGauge, OnePreImageIsNotAFoldWhereTheRestPointUnderTheGaugeFolds) {
    // A time when the gauge has one pre-image, with J > 0 there, while the rest point below
    // the gauge (Newton's first iterate) has J < 0.
    const std::vector<WaveComponent> waves = steepSea();
    const double x = 12.0, z = -5.0;
    const double period = kTwoPi / waves[0].w;
    int checked = 0;
    for (int n = 0; n < 120; ++n) {
        const double t = 2.0 * period * n / 120.0;
        if (!(evaluateReference(waves, x, z, t).jacobian < 0.0)) {
            continue;
        }
        const std::vector<PreImage> brute = bruteForcePreImages(waves, x, z, t, 240);
        if (brute.size() != 1) {
            continue;
        }
        const GaugeReading r = WaveGauge(x, z).read(waves, t);
        ASSERT_EQ(r.status, GaugeStatus::Converged) << "t = " << t;
        EXPECT_GT(r.sample.jacobian, 0.0);
        EXPECT_NEAR(r.sample.dy, brute[0].eta, 1e-9);
        ++checked;
    }
    EXPECT_GE(checked, 1);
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
