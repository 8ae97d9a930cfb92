// The fast evaluator against evaluateReference: grid blocks with per-level component weights,
// arbitrary points, large times and far viewpoints, field selection and argument checks.
#include <seastate/core/evaluation/ReferenceEvaluator.h>
#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/spectra/ComponentSet.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

using namespace seastate::core;

namespace {

// Tolerances (the accuracy contract of the fast paths). The float tables, sin/cos and sums err
// by a few float ulps (6e-8) of each term: sum over 336 components of a ~ 4 m gives a bound of
// ~4 * 6e-8 * 4 = 1e-6 m, and the slopes the same relative amount of sum(a k) ~ 1. The
// per-component phases are double, so neither grows with t or with the distance from the
// origin. Measured: at most 2e-6 m, 2e-7 rad, 3e-7 (printed below); the bounds are the spec's.
constexpr double kDisplacementTolerance = 1e-5; // (m)
constexpr double kNormalTolerance = 1e-4;       // (rad)
constexpr double kJacobianTolerance = 1e-4;

struct Fields {
    std::vector<float> dx, dy, dz, nx, ny, nz, j;
    explicit Fields(std::size_t n) : dx(n), dy(n), dz(n), nx(n), ny(n), nz(n), j(n) {}
    SurfaceOutput output() {
        return {dx.data(), dy.data(), dz.data(), nx.data(), ny.data(), nz.data(), j.data()};
    }
};

double angleBetween(const std::array<double, 3>& a, const Fields& f, std::size_t i) {
    const double b[3] = {f.nx[i], f.ny[i], f.nz[i]};
    const double cross[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                             a[0] * b[1] - a[1] * b[0]};
    const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    return std::atan2(std::hypot(cross[0], cross[1], cross[2]), dot);
}

struct MaxError {
    double displacement = 0.0, normal = 0.0, jacobian = 0.0;
    void add(const SurfaceSample& ref, const Fields& f, std::size_t i) {
        displacement = std::max({displacement, std::abs(ref.dx - f.dx[i]),
                                 std::abs(ref.dy - f.dy[i]), std::abs(ref.dz - f.dz[i])});
        normal = std::max(normal, angleBetween(ref.normal, f, i));
        jacobian = std::max(jacobian, std::abs(ref.jacobian - f.j[i]));
    }
};

std::vector<WaveComponent> weighted(const std::vector<WaveComponent>& components, int level,
                                    const std::vector<double>& spacings, float fade) {
    std::vector<WaveComponent> out;
    for (WaveComponent c : components) {
        c.amplitude *= componentLevelWeight(c.k, level, spacings, fade);
        out.push_back(c);
    }
    return out;
}

ComponentSet tenMetreSea() {
    SeaParams p;
    p.windSpeed = 10.0;
    p.directions = 16;
    return buildComponents(p);
}

// A grid's level spacings, finest first (m).
std::vector<double> spacingsOf(const ViewGrid& grid) {
    std::vector<double> s;
    s.reserve(static_cast<std::size_t>(grid.params().levels));
    for (int level = 0; level < grid.params().levels; ++level) {
        s.push_back(grid.levelSpacing(level));
    }
    return s;
}

// The grid for the sea at a viewpoint: M cells, L levels, finest spacing d (0 = automatic).
ViewGrid gridFor(const ComponentSet& set, int m, int levels, double d, double viewX, double viewZ) {
    return ViewGrid({m, levels, d, viewX, viewZ}, set.band.wMax, set.params.gravity);
}

// Vertices of triangles that join two levels: the seam vertices and their neighbours.
std::vector<std::size_t> seamVertices(const ViewGrid& grid) {
    std::vector<bool> seam(grid.vertexCount(), false);
    const auto& tri = grid.triangles();
    const auto& level = grid.vertexLevel();
    for (std::size_t i = 0; i < tri.size(); i += 3) {
        if (level[tri[i]] != level[tri[i + 1]] || level[tri[i]] != level[tri[i + 2]]) {
            seam[tri[i]] = seam[tri[i + 1]] = seam[tri[i + 2]] = true;
        }
    }
    std::vector<std::size_t> out;
    for (std::size_t v = 0; v < seam.size(); ++v) {
        if (seam[v]) {
            out.push_back(v);
        }
    }
    return out;
}

// A finest spacing (m) with which every level of the 10 m/s sea has components that fade
// (level 0 drops w > 2.27 rad/s at level 1, level 1 drops w > 1.6 rad/s at level 2); the
// automatic spacing keeps all 336 components on all three levels.
constexpr double kFadingSpacing = 3.0;

} // namespace

TEST(SurfaceEvaluator, GridMatchesReferenceWithLevelWeights) {
    const ComponentSet set = tenMetreSea();
    SurfaceEvaluator evaluator;
    // The default grid (M = 128, L = 3, automatic spacing) and one whose levels fade.
    for (const auto& [d, viewX, viewZ] : {std::tuple{0.0, 0.0, 0.0},
                                          {0.0, 1e6, -1e6},
                                          {kFadingSpacing, 0.0, 0.0},
                                          {kFadingSpacing, 1e6, -1e6}}) {
        const ViewGrid grid = gridFor(set, 128, 3, d, viewX, viewZ);
        const std::vector<double> spacings = spacingsOf(grid);
        const std::size_t n = grid.vertexCount();
        // Every 29th vertex (about 1400), all seam vertices and their neighbours.
        std::vector<std::size_t> samples = seamVertices(grid);
        for (std::size_t v = 0; v < n; v += 29) {
            samples.push_back(v);
        }
        for (double t : {0.0, 1e4, 1e6}) {
            Fields f(n);
            evaluator.evaluateGrid(set.components, grid, t, kAllFields, f.output());
            MaxError error;
            for (std::size_t v : samples) {
                const auto waves =
                    weighted(set.components, grid.vertexLevel()[v], spacings, grid.fade()[v]);
                error.add(evaluateReference(waves, grid.restX()[v], grid.restZ()[v], t), f, v);
            }
            SCOPED_TRACE(::testing::Message()
                         << "d " << d << ", view (" << viewX << ", " << viewZ << "), t " << t);
            EXPECT_LE(error.displacement, kDisplacementTolerance);
            EXPECT_LE(error.normal, kNormalTolerance);
            EXPECT_LE(error.jacobian, kJacobianTolerance);
            std::cout << "grid d " << grid.spacing() << " m, view (" << viewX << ", " << viewZ
                      << "), t " << t << " s: max errors displacement " << error.displacement
                      << " m, normal " << error.normal << " rad, J " << error.jacobian << '\n';
        }
    }
}

TEST(SurfaceEvaluator, PointsMatchReference) {
    const ComponentSet set = tenMetreSea();
    SurfaceEvaluator evaluator;
    for (const auto& [viewX, viewZ] : {std::pair{0.0, 0.0}, {1e6, -1e6}}) {
        const ViewGrid grid = gridFor(set, 128, 3, 0.0, viewX, viewZ);
        std::vector<double> x, z;
        for (std::size_t v = 0; v < grid.vertexCount(); v += 17) {
            x.push_back(grid.restX()[v]);
            z.push_back(grid.restZ()[v]);
        }
        for (double t : {0.0, 1e4, 1e6}) {
            Fields f(x.size());
            evaluator.evaluatePoints(set.components, x.data(), z.data(), x.size(), t, kAllFields,
                                     f.output());
            MaxError error;
            for (std::size_t i = 0; i < x.size(); ++i) {
                error.add(evaluateReference(set.components, x[i], z[i], t), f, i);
            }
            SCOPED_TRACE(::testing::Message()
                         << "view (" << viewX << ", " << viewZ << "), t " << t);
            EXPECT_LE(error.displacement, kDisplacementTolerance);
            EXPECT_LE(error.normal, kNormalTolerance);
            EXPECT_LE(error.jacobian, kJacobianTolerance);
            std::cout << "points view (" << viewX << ", " << viewZ << "), t " << t
                      << " s: max errors displacement " << error.displacement << " m, normal "
                      << error.normal << " rad, J " << error.jacobian << '\n';
        }
    }
}

TEST(SurfaceEvaluator, SeamVerticesAgreeWithTheCoarserLevel) {
    // At a level's outer border the fade is 0, so the vertex carries exactly the components of
    // the next coarser level, with the coarse level's weights: evaluate the border vertex as if
    // it belonged to the coarser level (fade 1 there) and compare.
    const ComponentSet set = tenMetreSea();
    const ViewGrid grid = gridFor(set, 64, 3, kFadingSpacing, 0.0, 0.0);
    const std::vector<double> spacings = spacingsOf(grid);
    SurfaceEvaluator evaluator;
    Fields f(grid.vertexCount());
    evaluator.evaluateGrid(set.components, grid, 100.0, kAllFields, f.output());
    int checked = 0;
    for (std::size_t v : seamVertices(grid)) {
        const int level = grid.vertexLevel()[v];
        if (level + 1 >= 3 || grid.fade()[v] != 0.0F) {
            continue;
        }
        const auto coarse = weighted(set.components, level + 1, spacings, 1.0F);
        const SurfaceSample s = evaluateReference(coarse, grid.restX()[v], grid.restZ()[v], 100.0);
        EXPECT_NEAR(f.dy[v], s.dy, kDisplacementTolerance);
        EXPECT_NEAR(f.dx[v], s.dx, kDisplacementTolerance);
        ++checked;
    }
    EXPECT_GT(checked, 100);
}

TEST(SurfaceEvaluator, FieldSelectionWritesOnlyWhatIsAsked) {
    const ComponentSet set = tenMetreSea();
    const ViewGrid grid = gridFor(set, 16, 2, kFadingSpacing, 0.0, 0.0);
    const std::size_t n = grid.vertexCount();
    SurfaceEvaluator evaluator(EvaluatorParams{1, 1.0});
    Fields all(n);
    evaluator.evaluateGrid(set.components, grid, 5.0, kAllFields, all.output());
    for (unsigned fields : {unsigned{kDisplacement}, unsigned{kNormals}, unsigned{kJacobian},
                            unsigned{kNormals | kJacobian}}) {
        Fields one(n);
        std::fill(one.dx.begin(), one.dx.end(), 7.0F);
        SurfaceOutput out;
        if ((fields & kDisplacement) != 0U) {
            out.dx = one.dx.data();
            out.dy = one.dy.data();
            out.dz = one.dz.data();
        }
        if ((fields & kNormals) != 0U) {
            out.nx = one.nx.data();
            out.ny = one.ny.data();
            out.nz = one.nz.data();
        }
        if ((fields & kJacobian) != 0U) {
            out.jacobian = one.j.data();
        }
        evaluator.evaluateGrid(set.components, grid, 5.0, fields, out);
        // The same sums, split into products of another column count: equal to float rounding.
        for (std::size_t v = 0; v < n; ++v) {
            if ((fields & kDisplacement) != 0U) {
                EXPECT_NEAR(one.dy[v], all.dy[v], 1e-6);
            } else {
                EXPECT_EQ(one.dx[v], 7.0F);
            }
            if ((fields & kNormals) != 0U) {
                EXPECT_NEAR(one.ny[v], all.ny[v], 1e-6);
            }
            if ((fields & kJacobian) != 0U) {
                EXPECT_NEAR(one.j[v], all.j[v], 1e-6);
            }
        }
    }
}

TEST(SurfaceEvaluator, ThreadCountDoesNotChangeTheResult) {
    const ComponentSet set = tenMetreSea();
    const ViewGrid grid = gridFor(set, 32, 3, kFadingSpacing, 250.0, -40.0);
    const std::size_t n = grid.vertexCount();
    Fields one(n), three(n);
    SurfaceEvaluator(EvaluatorParams{1, 0.7})
        .evaluateGrid(set.components, grid, 12.0, kAllFields, one.output());
    SurfaceEvaluator(EvaluatorParams{3, 0.7})
        .evaluateGrid(set.components, grid, 12.0, kAllFields, three.output());
    // Each item is computed by one thread with the same operations: bit-identical.
    EXPECT_EQ(one.dy, three.dy);
    EXPECT_EQ(one.nx, three.nx);
    EXPECT_EQ(one.j, three.j);
}

TEST(SurfaceEvaluator, CachedTablesFollowChangedComponents) {
    // The cos/sin tables are kept while k and theta stay the same: a changed sea (other wind
    // direction, same component count; then another wind speed) must give what a fresh
    // evaluator gives, bit for bit.
    const ViewGrid grid = gridFor(tenMetreSea(), 32, 3, kFadingSpacing, 0.0, 0.0);
    const std::size_t n = grid.vertexCount();
    SurfaceEvaluator reused(EvaluatorParams{2, 1.0});
    Fields scratch(n);
    reused.evaluateGrid(tenMetreSea().components, grid, 1.0, kAllFields, scratch.output());
    for (const auto& [speed, direction] : {std::pair{10.0, 0.6}, {13.0, 0.6}}) {
        SeaParams p;
        p.windSpeed = speed;
        p.direction = direction;
        const ComponentSet set = buildComponents(p);
        Fields again(n), fresh(n);
        reused.evaluateGrid(set.components, grid, 2.0, kAllFields, again.output());
        SurfaceEvaluator(EvaluatorParams{2, 1.0})
            .evaluateGrid(set.components, grid, 2.0, kAllFields, fresh.output());
        EXPECT_EQ(again.dy, fresh.dy);
        EXPECT_EQ(again.nx, fresh.nx);
    }
}

TEST(SurfaceEvaluator, EigenProductsGiveTheSameSurface) {
    const ComponentSet set = tenMetreSea();
    const ViewGrid grid = gridFor(set, 32, 3, kFadingSpacing, -75.0, 410.0);
    const std::size_t n = grid.vertexCount();
    Fields hand(n), eigen(n);
    SurfaceEvaluator(EvaluatorParams{2, 1.0, false})
        .evaluateGrid(set.components, grid, 3e5, kAllFields, hand.output());
    SurfaceEvaluator(EvaluatorParams{2, 1.0, true})
        .evaluateGrid(set.components, grid, 3e5, kAllFields, eigen.output());
    // The same float products summed in another order: within the float sum error (~1e-6).
    for (std::size_t v = 0; v < n; ++v) {
        EXPECT_NEAR(hand.dy[v], eigen.dy[v], 2e-6);
        EXPECT_NEAR(hand.dx[v], eigen.dx[v], 2e-6);
        EXPECT_NEAR(hand.nx[v], eigen.nx[v], 1e-6);
        EXPECT_NEAR(hand.j[v], eigen.j[v], 1e-6);
    }
}

TEST(SurfaceEvaluator, WideVectorsGiveTheSameSurfaceBitForBit) {
    // AVX-512 products where the CPU has them against the AVX2 ones: the same FMA chains, so
    // the same floats (on a CPU without AVX-512 both evaluators run AVX2 and this holds too).
    const ComponentSet set = tenMetreSea();
    const ViewGrid grid = gridFor(set, 64, 3, kFadingSpacing, 130.0, -260.0);
    const std::size_t n = grid.vertexCount();
    Fields wide(n), narrow(n);
    EvaluatorParams params{2, 0.8};
    params.wideVectors = true;
    SurfaceEvaluator(params).evaluateGrid(set.components, grid, 4e4, kAllFields, wide.output());
    params.wideVectors = false;
    SurfaceEvaluator(params).evaluateGrid(set.components, grid, 4e4, kAllFields, narrow.output());
    EXPECT_EQ(wide.dx, narrow.dx);
    EXPECT_EQ(wide.dy, narrow.dy);
    EXPECT_EQ(wide.dz, narrow.dz);
    EXPECT_EQ(wide.nx, narrow.nx);
    EXPECT_EQ(wide.ny, narrow.ny);
    EXPECT_EQ(wide.nz, narrow.nz);
    EXPECT_EQ(wide.j, narrow.j);
}

TEST(SurfaceEvaluator, ChoppinessScalesTheHorizontalTerms) {
    const ComponentSet set = tenMetreSea();
    const double x[] = {3.0, -50.0, 1234.5};
    const double z[] = {0.0, 20.0, -7.25};
    for (double lambda : {0.0, 0.5, 2.0}) {
        SurfaceEvaluator evaluator(EvaluatorParams{1, lambda});
        Fields f(3);
        evaluator.evaluatePoints(set.components, x, z, 3, 40.0, kAllFields, f.output());
        for (std::size_t i = 0; i < 3; ++i) {
            const SurfaceSample s = evaluateReference(set.components, x[i], z[i], 40.0, lambda);
            EXPECT_NEAR(f.dx[i], s.dx, kDisplacementTolerance);
            EXPECT_NEAR(f.dz[i], s.dz, kDisplacementTolerance);
            EXPECT_NEAR(f.j[i], s.jacobian, kJacobianTolerance);
        }
    }
}

TEST(SurfaceEvaluator, NoComponentsGivesTheFlatSurface) {
    const ViewGrid grid({8, 2, 1.0, 0.0, 0.0}, 1.0, 9.8);
    Fields f(grid.vertexCount());
    SurfaceEvaluator evaluator;
    evaluator.evaluateGrid({}, grid, 0.0, kAllFields, f.output());
    for (std::size_t v = 0; v < grid.vertexCount(); ++v) {
        EXPECT_EQ(f.dy[v], 0.0F);
        EXPECT_EQ(f.ny[v], 1.0F);
        EXPECT_EQ(f.j[v], 1.0F);
    }
}

TEST(SurfaceEvaluator, LevelWeightsFollowTheNyquistRuleAndTheFade) {
    const std::vector<double> spacings{1.0, 2.0, 4.0};
    const double pi = 3.14159265358979323846;
    // Wavelength 2 pi / k against 2 s: 3 m is below 2 s_1 = 4 m, above 2 s_0 = 2 m.
    EXPECT_EQ(componentLevelWeight(2 * pi / 3.0, 0, spacings, 0.25F), 0.25);
    EXPECT_EQ(componentLevelWeight(2 * pi / 3.0, 1, spacings, 0.25F), 0.0);
    EXPECT_EQ(componentLevelWeight(2 * pi / 5.0, 0, spacings, 0.25F), 1.0);
    EXPECT_EQ(componentLevelWeight(2 * pi / 5.0, 1, spacings, 0.25F), 0.25);
    // Outermost level: every kept component has weight 1.
    EXPECT_EQ(componentLevelWeight(2 * pi / 9.0, 2, spacings, 0.0F), 1.0);
    EXPECT_EQ(componentLevelWeight(2 * pi / 7.0, 2, spacings, 1.0F), 0.0);
    EXPECT_THROW(componentLevelWeight(1.0, 3, spacings, 1.0F), std::invalid_argument);
}

TEST(SurfaceEvaluator, RejectsBadArguments) {
    EXPECT_THROW(SurfaceEvaluator(EvaluatorParams{-1, 1.0}), std::invalid_argument);
    EXPECT_THROW(SurfaceEvaluator(EvaluatorParams{0, 11.0}), std::invalid_argument);
    SurfaceEvaluator evaluator;
    const ViewGrid grid({8, 2, 1.0, 0.0, 0.0}, 1.0, 9.8);
    Fields f(grid.vertexCount());
    SurfaceOutput missing = f.output();
    missing.ny = nullptr;
    EXPECT_THROW(evaluator.evaluateGrid({}, grid, 0.0, kAllFields, missing), std::invalid_argument);
    const std::vector<double> spacings = spacingsOf(grid);
    EXPECT_THROW(evaluator.evaluateBlocks({}, grid.blocks(), nullptr, spacings, 0.0, kDisplacement,
                                          f.output()),
                 std::invalid_argument);
    std::vector<double> wrong = spacings;
    wrong[1] *= 1.5;
    EXPECT_THROW(evaluator.evaluateBlocks({}, grid.blocks(), grid.fade().data(), wrong, 0.0,
                                          kDisplacement, f.output()),
                 std::invalid_argument);
}
