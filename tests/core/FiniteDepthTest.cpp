// Finite depth: linear theory's surface orbits (horizontal semi-axis a coth(k h), vertical a) in
// every evaluator path and their derivatives, and the depth-limited criteria.
#include <seastate/core/common/Angles.h>
#include <seastate/core/evaluation/ReferenceEvaluator.h>
#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/core/spectra/Dispersion.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace seastate::core;

TEST(FiniteDepth, OrbitScaleIsCothKh) {
    EXPECT_EQ(orbitHorizontalScale(0.1, kDeepWater), 1.0);
    EXPECT_DOUBLE_EQ(orbitHorizontalScale(0.1, 5.0), 1.0 / std::tanh(0.5));
    EXPECT_EQ(orbitHorizontalScale(1.0, 30.0), 1.0); // coth(30) = 1 to 1e-26
    SeaParams p;
    p.depth = 10.0;
    for (const WaveComponent& c : buildComponents(p).components) {
        EXPECT_DOUBLE_EQ(c.horizontalScale, 1.0 / std::tanh(c.k * 10.0));
        EXPECT_GT(c.horizontalScale, 1.0);
    }
    for (const WaveComponent& c : buildComponents(SeaParams{}).components) {
        EXPECT_EQ(c.horizontalScale, 1.0); // deep water: bit for bit as before
    }
}

TEST(FiniteDepth, ReferenceFollowsTheLinearOrbitFormula) {
    // One component on 6 m of water: x = x0 - a coth(kh) cos(theta) sin p, y = a cos p, and the
    // derivatives of p = k (x0 cos theta + z0 sin theta) - w t + phi.
    WaveComponent c;
    c.w = 0.9;
    c.k = waveNumber(c.w, 9.8, 6.0);
    c.theta = 0.6;
    c.phase = 1.1;
    c.amplitude = 0.3;
    c.horizontalScale = orbitHorizontalScale(c.k, 6.0);
    const double q = 1.0 / std::tanh(c.k * 6.0);
    const double x0 = 7.0, z0 = -3.0, t = 12.5;
    const double ct = std::cos(c.theta), st = std::sin(c.theta);
    const double p = c.k * (x0 * ct + z0 * st) - c.w * t + c.phase;
    const SurfaceSample s = evaluateReference({c}, x0, z0, t);
    EXPECT_NEAR(s.dx, -c.amplitude * q * ct * std::sin(p), 1e-15);
    EXPECT_NEAR(s.dy, c.amplitude * std::cos(p), 1e-15);
    EXPECT_NEAR(s.dz, -c.amplitude * q * st * std::sin(p), 1e-15);
    const double xx = -c.amplitude * q * ct * c.k * ct * std::cos(p);
    const double zz = -c.amplitude * q * st * c.k * st * std::cos(p);
    const double xz = -c.amplitude * q * ct * c.k * st * std::cos(p);
    EXPECT_NEAR(s.dXdx0, xx, 1e-15);
    EXPECT_NEAR(s.dZdz0, zz, 1e-15);
    EXPECT_NEAR(s.jacobian, (1 + xx) * (1 + zz) - xz * xz, 1e-14);
    // The orbit is an ellipse of semi-axes a coth(kh) (along theta) and a.
    double maxH = 0.0;
    for (int i = 0; i < 200; ++i) {
        const SurfaceSample e = evaluateReference({c}, x0, z0, t + i * (kTwoPi / c.w) / 200);
        maxH = std::max(maxH, std::hypot(e.dx, e.dz));
    }
    EXPECT_NEAR(maxH, c.amplitude * q, 1e-3 * c.amplitude * q);
}

TEST(FiniteDepth, FastPathsMatchTheReference) {
    SeaParams p;
    p.windSpeed = 9.0;
    p.depth = 7.0;
    const ComponentSet set = buildComponents(p);
    SurfaceEvaluator evaluator;
    const ViewGrid grid({64, 2, 0.0, 3e4, -2e4}, set.band.wMax, 9.8);
    const std::size_t n = grid.vertexCount();
    std::vector<float> dx(n), dy(n), dz(n), nx(n), ny(n), nz(n), j(n);
    const SurfaceOutput out{dx.data(), dy.data(), dz.data(), nx.data(),
                            ny.data(), nz.data(), j.data()};
    const std::vector<double> spacings{grid.levelSpacing(0), grid.levelSpacing(1)};
    for (double t : {0.0, 1e5}) {
        evaluator.evaluateGrid(set.components, grid, t, kAllFields, out);
        std::vector<double> x, z;
        for (std::size_t v = 0; v < n; v += 41) {
            std::vector<WaveComponent> waves;
            for (WaveComponent c : set.components) {
                c.amplitude *=
                    componentLevelWeight(c.k, grid.vertexLevel()[v], spacings, grid.fade()[v]);
                waves.push_back(c);
            }
            const SurfaceSample ref = evaluateReference(waves, grid.restX()[v], grid.restZ()[v], t);
            // Float products: a few 1e-7 of the (coth-enlarged) horizontal amplitude sum.
            EXPECT_NEAR(dx[v], ref.dx, 1e-5);
            EXPECT_NEAR(dy[v], ref.dy, 1e-5);
            EXPECT_NEAR(dz[v], ref.dz, 1e-5);
            EXPECT_NEAR(j[v], ref.jacobian, 1e-4);
            EXPECT_NEAR(nx[v], ref.normal[0], 1e-4);
            EXPECT_NEAR(nz[v], ref.normal[2], 1e-4);
            x.push_back(grid.restX()[v]);
            z.push_back(grid.restZ()[v]);
        }
        std::vector<float> px(x.size()), py(x.size()), pz(x.size()), pj(x.size());
        SurfaceOutput points;
        points.dx = px.data();
        points.dy = py.data();
        points.dz = pz.data();
        points.jacobian = pj.data();
        evaluator.evaluatePoints(set.components, x.data(), z.data(), x.size(), t,
                                 kDisplacement | kJacobian, points);
        for (std::size_t i = 0; i < x.size(); ++i) {
            const SurfaceSample ref = evaluateReference(set.components, x[i], z[i], t);
            EXPECT_NEAR(px[i], ref.dx, 1e-5);
            EXPECT_NEAR(pz[i], ref.dz, 1e-5);
            EXPECT_NEAR(pj[i], ref.jacobian, 1e-4);
        }
    }
}

TEST(FiniteDepth, DepthLimitedCriteria) {
    EXPECT_FALSE(depthLimitation(2.0, 0.8, kDeepWater, 9.8).limited);
    // 2 m over 4 m: Hs / h = 0.5 > 0.42.
    const DepthLimitation breaking = depthLimitation(2.0, 0.8, 4.0, 9.8);
    EXPECT_TRUE(breaking.limited);
    EXPECT_TRUE(breaking.breaking);
    EXPECT_DOUBLE_EQ(breaking.hsOverDepth, 0.5);
    // 2 m over 5 m is just under the limit (0.4); k_p h = 0.84 is not shallow.
    const DepthLimitation fine = depthLimitation(2.0, 0.8, 5.0, 9.8);
    EXPECT_FALSE(fine.limited);
    EXPECT_NEAR(fine.peakKh, waveNumber(0.8, 9.8, 5.0) * 5.0, 1e-12);
    // A long swell (w = 0.3 rad/s) over 6 m: k h = 0.23 < pi / 10, shallow though low.
    const DepthLimitation shallow = depthLimitation(0.5, 0.3, 6.0, 9.8);
    EXPECT_TRUE(shallow.shallow);
    EXPECT_FALSE(shallow.breaking);
    EXPECT_NEAR(kBreakingHsOverDepth, 0.419, 1e-3);
}
