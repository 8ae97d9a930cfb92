// The reference evaluator of eq. 5: circular orbits, analytic derivatives, normals and folding.
#include <seastate/core/common/Angles.h>
#include <seastate/core/evaluation/ReferenceEvaluator.h>
#include <seastate/core/spectra/ComponentSet.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace seastate::core;

namespace {
WaveComponent singleWave(double amplitude, double w, double theta, double phase = 0.3) {
    WaveComponent c;
    c.w = w;
    c.theta = theta;
    c.k = w * w / 9.8;
    c.amplitude = amplitude;
    c.phase = phase;
    return c;
}
} // namespace

TEST(ReferenceEvaluator, SingleComponentMovesOnACircleWithItsPeriod) {
    const WaveComponent c = singleWave(0.7, 1.1, degToRad(35.0));
    const std::vector<WaveComponent> waves{c};
    const double period = kTwoPi / c.w;
    for (double x0 : {0.0, 13.0}) {
        for (double t = 0.0; t < period; t += period / 17) {
            const SurfaceSample s = evaluateReference(waves, x0, -4.0, t);
            // dx^2 + dz^2 = a^2 sin^2 p and dy^2 = a^2 cos^2 p: radius a to rounding.
            EXPECT_NEAR(std::hypot(s.dx, s.dy, s.dz), c.amplitude, 1e-14);
            // The horizontal motion is along the propagation direction.
            EXPECT_NEAR(s.dx * std::sin(c.theta) - s.dz * std::cos(c.theta), 0.0, 1e-15);
            const SurfaceSample later = evaluateReference(waves, x0, -4.0, t + period);
            EXPECT_NEAR(later.dy, s.dy, 1e-13);
            EXPECT_NEAR(later.dx, s.dx, 1e-13);
        }
    }
}

TEST(ReferenceEvaluator, AnalyticDerivativesMatchCentralDifferences) {
    SeaParams p;
    p.windSpeed = 12.0;
    p.directions = 6;
    const ComponentSet set = buildComponents(p);
    // Central differences with h = 1e-3 m: truncation h^2/6 sum a k^3 < 1e-9 here, rounding
    // 1e-16 * |d| / h < 1e-12; 1e-8 leaves room for both.
    const double h = 1e-3;
    for (const auto& [x0, z0, t] :
         {std::tuple{0.0, 0.0, 0.0}, {37.5, -12.0, 4.2}, {-250.0, 80.0, 1e3}}) {
        const SurfaceSample s = evaluateReference(set.components, x0, z0, t);
        const SurfaceSample xp = evaluateReference(set.components, x0 + h, z0, t);
        const SurfaceSample xm = evaluateReference(set.components, x0 - h, z0, t);
        const SurfaceSample zp = evaluateReference(set.components, x0, z0 + h, t);
        const SurfaceSample zm = evaluateReference(set.components, x0, z0 - h, t);
        EXPECT_NEAR(s.dXdx0, (xp.dx - xm.dx) / (2 * h), 1e-8);
        EXPECT_NEAR(s.dYdx0, (xp.dy - xm.dy) / (2 * h), 1e-8);
        EXPECT_NEAR(s.dZdx0, (xp.dz - xm.dz) / (2 * h), 1e-8);
        EXPECT_NEAR(s.dXdz0, (zp.dx - zm.dx) / (2 * h), 1e-8);
        EXPECT_NEAR(s.dYdz0, (zp.dy - zm.dy) / (2 * h), 1e-8);
        EXPECT_NEAR(s.dZdz0, (zp.dz - zm.dz) / (2 * h), 1e-8);
        // The normal is a unit vector orthogonal to both tangents.
        const double tx[3] = {1 + s.dXdx0, s.dYdx0, s.dZdx0};
        const double tz[3] = {s.dXdz0, s.dYdz0, 1 + s.dZdz0};
        const auto& n = s.normal;
        EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0, 1e-14);
        EXPECT_NEAR(n[0] * tx[0] + n[1] * tx[1] + n[2] * tx[2], 0.0, 1e-14);
        EXPECT_NEAR(n[0] * tz[0] + n[1] * tz[1] + n[2] * tz[2], 0.0, 1e-14);
        EXPECT_GT(n[1], 0.0);
    }
}

TEST(ReferenceEvaluator, FoldingAppearsExactlyWhenAkCosPReachesOne) {
    // For one wave J = 1 - a k cos p (the cross terms cancel), so J <= 0 iff a k cos p >= 1.
    for (double steepness : {0.9, 1.2}) {
        WaveComponent c = singleWave(1.0, 1.0, degToRad(20.0), 0.0);
        c.amplitude = steepness / c.k;
        const std::vector<WaveComponent> waves{c};
        for (double x = 0.0; x < kTwoPi / c.k; x += 0.05) {
            const double x0 = x * std::cos(c.theta);
            const double z0 = x * std::sin(c.theta);
            const SurfaceSample s = evaluateReference(waves, x0, z0, 0.0);
            const double p = c.k * x;
            EXPECT_NEAR(s.jacobian, 1.0 - steepness * std::cos(p), 1e-12);
            EXPECT_EQ(s.jacobian <= 0.0, steepness * std::cos(p) >= 1.0) << "p " << p;
        }
    }
}

TEST(ReferenceEvaluator, ChoppinessScalesOnlyHorizontalMotion) {
    const std::vector<WaveComponent> waves{singleWave(0.5, 0.9, 0.4)};
    const SurfaceSample one = evaluateReference(waves, 3.0, 2.0, 1.5, 1.0);
    const SurfaceSample half = evaluateReference(waves, 3.0, 2.0, 1.5, 0.5);
    EXPECT_DOUBLE_EQ(half.dy, one.dy);
    EXPECT_NEAR(half.dx, 0.5 * one.dx, 1e-16);
    EXPECT_NEAR(half.dz, 0.5 * one.dz, 1e-16);
}
