// Kinematics below the surface: linear theory's velocity, acceleration and dynamic pressure
// against the closed form on one component, against finite differences of the surface
// evaluators (the Lagrangian velocity is the time derivative of the Gerstner displacement), the
// finite-depth profile and its deep-water limit, Wheeler stretching and bad input.
#include <seastate/core/common/Angles.h>
#include <seastate/core/evaluation/Kinematics.h>
#include <seastate/core/evaluation/ReferenceEvaluator.h>
#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Dispersion.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <gmock/gmock.h>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>

using namespace seastate::core;

namespace {

constexpr double kG = 9.8;
constexpr double kEps = std::numeric_limits<double>::epsilon();

/// One component of 0.5 m at 0.8 rad/s toward 0.6 rad on water of `depth` (m).
WaveComponent oneComponent(double depth) {
    WaveComponent c;
    c.w = 0.8;
    c.k = waveNumber(c.w, kG, depth);
    c.theta = 0.6;
    c.phase = 1.1;
    c.amplitude = 0.5;
    c.horizontalScale = orbitHorizontalScale(c.k, depth);
    return c;
}

/// The default 10 m/s sea (336 components) on water of `depth` (m).
ComponentSet sea(double depth) {
    SeaParams p;
    p.depth = depth;
    return buildComponents(p);
}

KinematicsParams paramsFor(double depth, bool wheeler = false) {
    KinematicsParams k;
    k.gravity = kG;
    k.depth = depth;
    k.wheeler = wheeler;
    return k;
}

/// cosh k(y+h) / sinh kh and friends written with cosh and sinh as in the textbooks (an
/// independent form of the code's exponentials); deep water e^{k y}.
double chOverSh(double k, double y, double h) {
    return std::isinf(h) ? std::exp(k * y) : std::cosh(k * (y + h)) / std::sinh(k * h);
}
double shOverSh(double k, double y, double h) {
    return std::isinf(h) ? std::exp(k * y) : std::sinh(k * (y + h)) / std::sinh(k * h);
}
double chOverCh(double k, double y, double h) {
    return std::isinf(h) ? std::exp(k * y) : std::cosh(k * (y + h)) / std::cosh(k * h);
}

/// sum a w^n F over the components: a bound on the n-th time derivative of a field whose depth
/// factor is at most F = max(cosh k(y+h)/sinh kh, 1) (>= the sinh and cosh ratios), times
/// `horizontal` (q = coth kh already in F at y = 0).
double derivativeBound(const std::vector<WaveComponent>& waves, int n, double y, double h) {
    double sum = 0.0;
    for (const WaveComponent& c : waves) {
        sum += c.amplitude * std::pow(c.w, n) * std::max(chOverSh(c.k, y, h), 1.0);
    }
    return sum;
}

} // namespace

TEST(Kinematics, OneComponentMatchesTheClosedForm) {
    // u = a w cosh k(y+h)/sinh kh cos p e, v = a w sinh k(y+h)/sinh kh sin p, a_u = a w^2 ...
    // sin p e, a_v = -a w^2 ... cos p, p_d = rho g a cosh k(y+h)/cosh kh cos p. The code uses
    // exponentials, the test cosh and sinh: both round to a few eps of a w (1e-13 relative is
    // 450 eps, room for cosh(k h) at k h = 2.6 and the phase k x of 20 rad).
    for (const double h : {6.0, 20.0, kDeepWater}) {
        const WaveComponent c = oneComponent(h);
        const Kinematics kin({c}, paramsFor(h));
        const double x = 7.0, z = -3.0;
        for (const double y : {-0.5, -2.0, -5.9}) {
            for (const double t : {0.0, 3.3, 12.5, 1e5}) {
                const double p =
                    c.k * (x * std::cos(c.theta) + z * std::sin(c.theta)) - c.w * t + c.phase;
                const double eta = c.amplitude * std::cos(p);
                const KinematicsSample s = kin.atPoint(x, y, z, t);
                ASSERT_TRUE(s.wet);
                const double aw = c.amplitude * c.w, aw2 = aw * c.w;
                const double tolV = 1e-13 * aw * chOverSh(c.k, y, h) + 1e-12 * aw * std::abs(p);
                const double tolA = tolV * c.w;
                const double uh = aw * chOverSh(c.k, y, h) * std::cos(p);
                EXPECT_NEAR(s.elevation, eta, 1e-12 * c.amplitude * (1 + std::abs(p)));
                EXPECT_NEAR(s.velocity[0], uh * std::cos(c.theta), tolV) << h << " " << y;
                EXPECT_NEAR(s.velocity[1], aw * shOverSh(c.k, y, h) * std::sin(p), tolV);
                EXPECT_NEAR(s.velocity[2], uh * std::sin(c.theta), tolV);
                const double ah = aw2 * chOverSh(c.k, y, h) * std::sin(p);
                EXPECT_NEAR(s.acceleration[0], ah * std::cos(c.theta), tolA);
                EXPECT_NEAR(s.acceleration[1], -aw2 * shOverSh(c.k, y, h) * std::cos(p), tolA);
                EXPECT_NEAR(s.acceleration[2], ah * std::sin(c.theta), tolA);
                const double rhoG = kSeaWaterDensity * kG;
                EXPECT_NEAR(s.dynamicPressure, rhoG * eta * chOverCh(c.k, y, h), rhoG * tolV / c.w);
            }
        }
    }
}

TEST(Kinematics, VerticalVelocityAtTheMeanLevelIsTheElevationRate) {
    // At y = 0, v = sum a w sin p = d/dt sum a cos p exactly (dp/dt = -w); and where the point is
    // wet, p_d(0) = rho g eta. Same sums of the same terms: a few eps of sum a w.
    const ComponentSet set = sea(20.0);
    const Kinematics kin(set.components, paramsFor(20.0));
    double sumAw = 0.0, sumA = 0.0;
    for (const WaveComponent& c : set.components) {
        sumAw += c.amplitude * c.w;
        sumA += c.amplitude;
    }
    int wet = 0;
    for (int i = 0; i < 200; ++i) {
        const double t = 0.37 * i;
        const KinematicsSample s = kin.atPoint(12.0, 0.0, -40.0, t);
        double rate = 0.0;
        for (const WaveComponent& c : set.components) {
            const double p =
                c.k * (12.0 * std::cos(c.theta) - 40.0 * std::sin(c.theta)) - c.w * t + c.phase;
            rate += c.amplitude * c.w * std::sin(p);
        }
        if (!s.wet) {
            EXPECT_LT(s.elevation, 0.0);
            EXPECT_EQ(s.velocity[1], 0.0);
            continue;
        }
        ++wet;
        EXPECT_NEAR(s.velocity[1], rate, 1e-12 * sumAw);
        EXPECT_NEAR(s.dynamicPressure, kSeaWaterDensity * kG * s.elevation,
                    1e-12 * kSeaWaterDensity * kG * sumA);
    }
    EXPECT_GT(wet, 50);
    EXPECT_LT(wet, 150);
}

TEST(Kinematics, LagrangianVelocityIsTheRateOfTheReferenceDisplacement) {
    // Central differences of evaluateReference (double) at y0 = 0: truncation error
    // dt^2 / 6 |x'''| <= dt^2 / 6 sum a w^3 q (q = coth kh), rounding 2 K eps (|x0| + sum a q)
    // / (2 dt). With dt = 1e-3 s the truncation dominates. The acceleration against central
    // differences of the velocity: dt^2 / 6 sum a w^4 q.
    for (const double h : {15.0, kDeepWater}) {
        const ComponentSet set = sea(h);
        const Kinematics kin(set.components, paramsFor(h));
        const double dt = 1e-3;
        const double trunc = dt * dt / 6.0 * derivativeBound(set.components, 3, 0.0, h);
        const double truncA = dt * dt / 6.0 * derivativeBound(set.components, 4, 0.0, h);
        const double round = 2.0 * static_cast<double>(set.components.size()) * kEps *
                             (300.0 + derivativeBound(set.components, 0, 0.0, h)) / (2.0 * dt);
        const double tol = trunc + round;
        const double tolA = truncA + round * 10.0; // the velocity's terms are w times larger
        double worst = 0.0, worstA = 0.0;
        for (int i = 0; i < 50; ++i) {
            const double x0 = -150.0 + 6.1 * i, z0 = 80.0 - 3.3 * i, t = 0.71 * i;
            const SurfaceSample before = evaluateReference(set.components, x0, z0, t - dt);
            const SurfaceSample after = evaluateReference(set.components, x0, z0, t + dt);
            const SurfaceSample now = evaluateReference(set.components, x0, z0, t);
            const KinematicsSample s = kin.ofParticle(x0, 0.0, z0, t);
            const double fd[3] = {(after.dx - before.dx) / (2 * dt),
                                  (after.dy - before.dy) / (2 * dt),
                                  (after.dz - before.dz) / (2 * dt)};
            const KinematicsSample sb = kin.ofParticle(x0, 0.0, z0, t - dt);
            const KinematicsSample sa = kin.ofParticle(x0, 0.0, z0, t + dt);
            for (int j = 0; j < 3; ++j) {
                worst = std::max(worst, std::abs(s.velocity[j] - fd[j]));
                worstA = std::max(worstA, std::abs(s.acceleration[j] -
                                                   (sa.velocity[j] - sb.velocity[j]) / (2 * dt)));
            }
            // Its position is the evaluator's displaced point, and p_d = rho g dy on the surface.
            EXPECT_NEAR(s.position[0], x0 + now.dx, 1e-11);
            EXPECT_NEAR(s.position[1], now.dy, 1e-11);
            EXPECT_NEAR(s.position[2], z0 + now.dz, 1e-11);
            EXPECT_NEAR(s.dynamicPressure, kSeaWaterDensity * kG * now.dy, 1e-7);
        }
        std::cout << "[ measured ] depth " << h << ": Lagrangian velocity vs FD of the reference "
                  << worst << " m/s (tolerance " << tol << "), acceleration vs FD of the velocity "
                  << worstA << " m/s^2 (tolerance " << tolA << ")\n";
        EXPECT_LE(worst, tol);
        EXPECT_LE(worstA, tolA);
        EXPECT_GT(worst, 0.0); // the differences are differences, not the same numbers
    }
}

TEST(Kinematics, LagrangianVelocityIsTheRateOfTheFastEvaluator) {
    // The fast point evaluator (float sums) agrees with the reference to 1e-5 m
    // (docs/evaluator.md), so its central differences carry 2e-5 m / (2 dt) of rounding beside
    // the truncation dt^2 / 6 sum a w^3 q. dt = 0.05 s balances them.
    const double h = 15.0;
    const ComponentSet set = sea(h);
    const Kinematics kin(set.components, paramsFor(h));
    SurfaceEvaluator evaluator(EvaluatorParams{1, 1.0});
    const double dt = 0.05;
    const double tol =
        dt * dt / 6.0 * derivativeBound(set.components, 3, 0.0, h) + 2e-5 / (2.0 * dt);
    double worst = 0.0;
    std::vector<double> x0, z0;
    for (int i = 0; i < 40; ++i) {
        x0.push_back(-200.0 + 9.7 * i);
        z0.push_back(50.0 - 4.1 * i);
    }
    const std::size_t n = x0.size();
    std::vector<float> a(3 * n), b(3 * n);
    for (const double t : {0.0, 17.3, 250.0}) {
        evaluator.evaluatePoints(set.components, x0.data(), z0.data(), n, t - dt, kDisplacement,
                                 SurfaceOutput{&b[0], &b[n], &b[2 * n]});
        evaluator.evaluatePoints(set.components, x0.data(), z0.data(), n, t + dt, kDisplacement,
                                 SurfaceOutput{&a[0], &a[n], &a[2 * n]});
        for (std::size_t i = 0; i < n; ++i) {
            const KinematicsSample s = kin.ofParticle(x0[i], 0.0, z0[i], t);
            for (std::size_t j = 0; j < 3; ++j) {
                const double fd = (double(a[j * n + i]) - double(b[j * n + i])) / (2 * dt);
                worst = std::max(worst, std::abs(s.velocity[j] - fd));
            }
        }
    }
    std::cout << "[ measured ] Lagrangian velocity vs FD of the fast evaluator " << worst
              << " m/s (tolerance " << tol << ")\n";
    EXPECT_LE(worst, tol);
}

TEST(Kinematics, EulerianAccelerationIsTheRateOfTheVelocity) {
    // Fixed points below the troughs: central differences of the velocity, truncation
    // dt^2 / 6 sum a w^4 Ch(y), rounding 2 K eps sum a w Ch / (2 dt) (phases up to 300 rad).
    for (const double h : {25.0, kDeepWater}) {
        const ComponentSet set = sea(h);
        const Kinematics kin(set.components, paramsFor(h));
        const double dt = 1e-3;
        double worst = 0.0, tolMax = 0.0;
        for (const double y : {-3.0, -10.0, -24.0}) {
            const double tol = dt * dt / 6.0 * derivativeBound(set.components, 4, y, h) +
                               2.0 * 300.0 * static_cast<double>(set.components.size()) * kEps *
                                   derivativeBound(set.components, 1, y, h) / (2.0 * dt);
            tolMax = std::max(tolMax, tol);
            for (int i = 0; i < 30; ++i) {
                const double x = 30.0 * i - 400.0, z = -11.0 * i, t = 1.3 * i;
                const KinematicsSample s = kin.atPoint(x, y, z, t);
                const KinematicsSample sb = kin.atPoint(x, y, z, t - dt);
                const KinematicsSample sa = kin.atPoint(x, y, z, t + dt);
                ASSERT_TRUE(s.wet && sa.wet && sb.wet);
                for (int j = 0; j < 3; ++j) {
                    const double e =
                        std::abs(s.acceleration[j] - (sa.velocity[j] - sb.velocity[j]) / (2 * dt));
                    worst = std::max(worst, e);
                    EXPECT_LE(e, tol) << "y " << y << " component " << j;
                }
            }
        }
        std::cout << "[ measured ] depth " << h << ": Eulerian acceleration vs FD of the velocity "
                  << worst << " m/s^2 (tolerance up to " << tolMax << ")\n";
    }
}

TEST(Kinematics, EulerianAndLagrangianAgreeAtTheMeanLevelToFirstOrder) {
    // Linear theory: the particle of rest point (x, 0, z) and the water at (x, 0, z) have the same
    // velocity, acceleration and pressure formulas (lambda = 1); they differ only where the
    // point is dry. Same terms in the same order: equal to rounding.
    const ComponentSet set = sea(30.0);
    const Kinematics kin(set.components, paramsFor(30.0));
    for (int i = 0; i < 60; ++i) {
        const KinematicsSample e = kin.atPoint(5.0, 0.0, 9.0, 0.9 * i);
        if (!e.wet) {
            continue;
        }
        const KinematicsSample l = kin.ofParticle(5.0, 0.0, 9.0, 0.9 * i);
        for (int j = 0; j < 3; ++j) {
            EXPECT_NEAR(e.velocity[j], l.velocity[j], 1e-12);
            EXPECT_NEAR(e.acceleration[j], l.acceleration[j], 1e-12);
        }
        EXPECT_NEAR(e.dynamicPressure, l.dynamicPressure, 1e-8);
    }
}

TEST(Kinematics, FiniteDepthProfileAndTheBed) {
    // One component on 8 m: the horizontal velocity falls as cosh k(y+h) / cosh kh from the mean
    // level to 1 / cosh kh at the bed (not to 0); the vertical velocity is 0 at the bed, for
    // every sea (e^{-kh} - e^{-kh} exactly).
    const double h = 8.0;
    const WaveComponent c = oneComponent(h);
    const Kinematics one({c}, paramsFor(h));
    const double t = 2.0; // any time where cos p is not near 0
    const KinematicsSample top = one.atPoint(0.0, -1e-9, 0.0, t);
    ASSERT_GT(std::abs(top.velocity[0]), 0.05);
    for (const double y : {-1.0, -4.0, -7.5, -8.0}) {
        const KinematicsSample s = one.atPoint(0.0, y, 0.0, t);
        const double expected = std::cosh(c.k * (y + h)) / std::cosh(c.k * h);
        EXPECT_NEAR(s.velocity[0] / top.velocity[0], expected, 1e-8) << y; // y = -1e-9 above
        EXPECT_NEAR(s.velocity[2] / top.velocity[2], expected, 1e-8) << y;
    }
    const ComponentSet set = sea(h);
    const Kinematics kin(set.components, paramsFor(h));
    for (int i = 0; i < 20; ++i) {
        const KinematicsSample bed = kin.atPoint(3.0 * i, -h, -2.0 * i, 1.7 * i);
        EXPECT_EQ(bed.velocity[1], 0.0);
        EXPECT_EQ(bed.acceleration[1], 0.0);
        EXPECT_NE(bed.velocity[0], 0.0);
        const KinematicsSample particle = kin.ofParticle(3.0 * i, -h, -2.0 * i, 1.7 * i);
        EXPECT_EQ(particle.velocity[1], 0.0); // the particle on the bed slides along it
        EXPECT_EQ(particle.position[1], -h);
    }
}

TEST(Kinematics, DeepWaterLimitOfTheFiniteDepthFormulas) {
    // For k h large the finite-depth factors (e^{ky} + e^{-k(y+2h)}) / (1 -+ e^{-2kh}) differ
    // from e^{ky} by a relative e^{-2k(y+h)} + e^{-2kh} (and k by tanh kh - 1 = -2 e^{-2kh}).
    // One component at k h = 12, y = -1/k: bound 2 (e^{-22} + e^{-24}) = 6e-10 relative.
    WaveComponent c = oneComponent(kDeepWater);
    const double h = 12.0 / c.k;
    WaveComponent finite = c;
    finite.k = waveNumber(c.w, kG, h);
    finite.horizontalScale = orbitHorizontalScale(finite.k, h);
    const Kinematics deep({c}, paramsFor(kDeepWater));
    const Kinematics shelf({finite}, paramsFor(h));
    const double y = -1.0 / c.k;
    const double rel = 2.0 * (std::exp(-2.0 * c.k * (y + h)) + std::exp(-2.0 * c.k * h)) + 1e-13;
    double worst = 0.0;
    for (int i = 0; i < 30; ++i) {
        const double t = 0.77 * i, x = 4.0 * i;
        const KinematicsSample d = deep.atPoint(x, y, 1.0, t);
        const KinematicsSample f = shelf.atPoint(x, y, 1.0, t);
        const double scale = c.amplitude * c.w * std::exp(c.k * y);
        for (int j = 0; j < 3; ++j) {
            // k's relative change moves the phase k x by 2 e^{-2kh} k x as well.
            const double tol = scale * (rel + 2.0 * std::exp(-2.0 * c.k * h) * c.k * x);
            EXPECT_NEAR(d.velocity[j], f.velocity[j], tol);
            worst = std::max(worst, std::abs(d.velocity[j] - f.velocity[j]) / scale);
        }
        EXPECT_NEAR(d.dynamicPressure, f.dynamicPressure,
                    kSeaWaterDensity * kG * c.amplitude * std::exp(c.k * y) *
                        (rel + 2.0 * std::exp(-2.0 * c.k * h) * c.k * x));
    }
    std::cout << "[ measured ] deep-water limit at kh = 12: relative difference " << worst
              << " (bound " << rel << " plus the phase shift)\n";
    // A sea on 10 km of water is the deep sea to rounding (every k h > 300).
    const ComponentSet deepSet = sea(kDeepWater);
    const ComponentSet farSet = sea(1.0e4);
    const Kinematics a(deepSet.components, paramsFor(kDeepWater));
    const Kinematics b(farSet.components, paramsFor(1.0e4));
    const KinematicsSample sa = a.atPoint(10.0, -5.0, 3.0, 40.0);
    const KinematicsSample sb = b.atPoint(10.0, -5.0, 3.0, 40.0);
    for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(sa.velocity[j], sb.velocity[j], 1e-12);
    }
}

TEST(Kinematics, WheelerStretching) {
    // Wheeler maps [-h, eta] onto [-h, 0]: at the surface the stretched field is linear theory's
    // at the mean level, at the bed it is unchanged, and in between it is the unstretched field
    // at y' = h (y - eta) / (h + eta) (deep: y - eta). Points above eta are dry.
    for (const double h : {12.0, kDeepWater}) {
        const ComponentSet set = sea(h);
        const Kinematics plain(set.components, paramsFor(h));
        const Kinematics wheeler(set.components, paramsFor(h, true));
        for (int i = 0; i < 40; ++i) {
            const double x = 7.0 * i, z = -5.0 * i, t = 0.83 * i;
            const double eta = plain.atPoint(x, -1.0, z, t).elevation;
            const KinematicsSample atSurface = wheeler.atPoint(x, eta, z, t);
            ASSERT_TRUE(atSurface.wet);
            const double y = 0.5 * eta - 3.0;
            const double stretched = std::isinf(h) ? y - eta : h * (y - eta) / (h + eta);
            const KinematicsSample mid = wheeler.atPoint(x, y, z, t);
            const KinematicsSample ref = plain.atPoint(x, stretched, z, t);
            for (int j = 0; j < 3; ++j) {
                EXPECT_NEAR(mid.velocity[j], ref.velocity[j], 1e-12);
                EXPECT_NEAR(mid.acceleration[j], ref.acceleration[j], 1e-12);
            }
            EXPECT_NEAR(mid.dynamicPressure, ref.dynamicPressure, 1e-8);
            if (eta >= 0.0) {
                const KinematicsSample mean = plain.atPoint(x, 0.0, z, t);
                for (int j = 0; j < 3; ++j) {
                    EXPECT_NEAR(atSurface.velocity[j], mean.velocity[j], 1e-12);
                }
            }
            if (!std::isinf(h)) {
                const KinematicsSample bedW = wheeler.atPoint(x, -h, z, t);
                const KinematicsSample bedP = plain.atPoint(x, -h, z, t);
                EXPECT_NEAR(bedW.velocity[0], bedP.velocity[0], 1e-12);
            }
            const KinematicsSample air = wheeler.atPoint(x, eta + 0.01, z, t);
            EXPECT_FALSE(air.wet);
            EXPECT_EQ(air.velocity[0], 0.0);
            EXPECT_EQ(air.dynamicPressure, 0.0);
            EXPECT_FALSE(plain.atPoint(x, eta + 0.01, z, t).wet);
        }
    }
}

TEST(Kinematics, BadInputThrowsNamingTheParameter) {
    const ComponentSet set = sea(20.0);
    const Kinematics kin(set.components, paramsFor(20.0));
    const auto message = [](auto&& call) {
        try {
            call();
        } catch (const std::invalid_argument& error) {
            return std::string(error.what());
        }
        return std::string("no exception");
    };
    using testing::HasSubstr;
    EXPECT_THAT(message([&] { (void)kin.atPoint(0, -20.5, 0, 0); }), HasSubstr("below the bed"));
    EXPECT_THAT(message([&] { (void)kin.atPoint(0, -20.5, 0, 0); }), HasSubstr("y ="));
    EXPECT_NO_THROW((void)kin.atPoint(0, -20.0, 0, 0));
    EXPECT_THAT(message([&] { (void)kin.atPoint(std::nan(""), -1, 0, 0); }), HasSubstr("x (m)"));
    EXPECT_THAT(message([&] { (void)kin.atPoint(0, HUGE_VAL, 0, 0); }), HasSubstr("y (m)"));
    EXPECT_THAT(message([&] { (void)kin.atPoint(0, -1, -HUGE_VAL, 0); }), HasSubstr("z (m)"));
    EXPECT_THAT(message([&] { (void)kin.atPoint(0, -1, 0, std::nan("")); }), HasSubstr("t (s)"));
    EXPECT_THAT(message([&] { (void)kin.ofParticle(0, 0.1, 0, 0); }), HasSubstr("y0 ="));
    EXPECT_THAT(message([&] { (void)kin.ofParticle(0, -21, 0, 0); }), HasSubstr("y0 ="));
    EXPECT_THAT(message([&] { (void)kin.ofParticle(0, std::nan(""), 0, 0); }), HasSubstr("y0 (m)"));
    EXPECT_THAT(message([&] { (void)kin.ofParticle(HUGE_VAL, -1, 0, 0); }), HasSubstr("x0 (m)"));
    EXPECT_THAT(message([&] { (void)kin.ofParticle(0, -1, std::nan(""), 0); }),
                HasSubstr("z0 (m)"));
    KinematicsParams p = paramsFor(20.0);
    p.density = 0.0;
    EXPECT_THAT(message([&] { Kinematics(set.components, p); }), HasSubstr("density"));
    p.density = std::nan("");
    EXPECT_THAT(message([&] { Kinematics(set.components, p); }), HasSubstr("density"));
    p = paramsFor(-1.0);
    EXPECT_THAT(message([&] { Kinematics(set.components, p); }), HasSubstr("depth"));
    p = paramsFor(20.0);
    p.gravity = 0.0;
    EXPECT_THAT(message([&] { Kinematics(set.components, p); }), HasSubstr("gravity"));
    p = paramsFor(20.0);
    p.choppiness = -1.0;
    EXPECT_THAT(message([&] { Kinematics(set.components, p); }), HasSubstr("choppiness"));
    // Components of another depth: their k does not satisfy this depth's dispersion relation.
    EXPECT_THAT(message([&] { Kinematics(set.components, paramsFor(kDeepWater)); }),
                HasSubstr("does not satisfy"));
    std::vector<WaveComponent> broken = set.components;
    broken[3].amplitude = std::nan("");
    EXPECT_THAT(message([&] { Kinematics(broken, paramsFor(20.0)); }),
                HasSubstr("component 3's amplitude"));
}
