// The grid evaluator's NUFFT path against its direct sum: every field on every vertex across
// seas (calm to gale, 16 to 128 directions, a dense sea of several thousand components), depths,
// levels (with and without fading), times and far viewpoints, both oversamplings; the chooser;
// a negative control.
#include "evaluation/NufftGrid.h"

#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/WaveComponent.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace seastate::core;

namespace {

// Tolerances. The direct sum keeps float tables, products and sums: each of its terms errs by a
// few float ulps (2^-24 = 6e-8), so its error grows with the sum of the amplitudes A = sum |a|
// (measured: 1.8e-7 A, 1.8e-6 m at 10 m/s and 16 directions, 4.4e-5 m at 25 m/s and 256
// directions, against the double NUFFT at 1e-11, whose own error is then nil). The NUFFT's kernel
// error is below its relative tolerance (1e-7) times the same bound. Both together: 3e-7 A for the
// direct sum, 1e-7 A for the NUFFT, plus 1e-6 m for the float outputs. Slopes are O(1): the
// normals and J agree to a few float ulps of sum |a k| (measured below 1e-6).
constexpr double kRelativeTolerance = 4e-7;
constexpr double kAbsoluteTolerance = 1e-6; // (m)
constexpr double kNormalTolerance = 1e-5;   // (rad)
constexpr double kJacobianTolerance = 1e-5;

double sumOfAmplitudes(const std::vector<WaveComponent>& components) {
    double sum = 0.0;
    for (const WaveComponent& c : components) {
        sum += std::abs(c.amplitude);
    }
    return sum;
}

double displacementTolerance(const std::vector<WaveComponent>& components) {
    return kAbsoluteTolerance + kRelativeTolerance * sumOfAmplitudes(components);
}

struct Fields {
    std::vector<float> dx, dy, dz, nx, ny, nz, j;
    explicit Fields(std::size_t n) : dx(n), dy(n), dz(n), nx(n), ny(n), nz(n), j(n) {}
    SurfaceOutput output() {
        return {dx.data(), dy.data(), dz.data(), nx.data(), ny.data(), nz.data(), j.data()};
    }
};

struct Difference {
    double displacement = 0.0, normal = 0.0, jacobian = 0.0;
};

Difference compare(const Fields& a, const Fields& b) {
    Difference d;
    for (std::size_t i = 0; i < a.dx.size(); ++i) {
        d.displacement =
            std::max({d.displacement, std::abs(double{a.dx[i]} - b.dx[i]),
                      std::abs(double{a.dy[i]} - b.dy[i]), std::abs(double{a.dz[i]} - b.dz[i])});
        const double dot =
            double{a.nx[i]} * b.nx[i] + double{a.ny[i]} * b.ny[i] + double{a.nz[i]} * b.nz[i];
        const double cx = double{a.ny[i]} * b.nz[i] - double{a.nz[i]} * b.ny[i];
        const double cy = double{a.nz[i]} * b.nx[i] - double{a.nx[i]} * b.nz[i];
        const double cz = double{a.nx[i]} * b.ny[i] - double{a.ny[i]} * b.nx[i];
        d.normal = std::max(d.normal, std::atan2(std::hypot(cx, cy, cz), dot));
        d.jacobian = std::max(d.jacobian, std::abs(double{a.j[i]} - b.j[i]));
    }
    return d;
}

ComponentSet sea(double wind, int directions, double depth = kDeepWater) {
    SeaParams p;
    p.windSpeed = wind;
    p.directions = directions;
    p.depth = depth;
    return buildComponents(p);
}

// Both paths on one grid at one time, all fields; returns their largest differences.
Difference bothPaths(const ComponentSet& set, const ViewGrid& grid, double t) {
    SurfaceEvaluator direct(EvaluatorParams{1, 1.0, false, true, GridPath::direct});
    SurfaceEvaluator nufft(EvaluatorParams{1, 1.0, false, true, GridPath::nufft});
    Fields a(grid.vertexCount()), b(grid.vertexCount());
    direct.evaluateGrid(set.components, grid, t, kAllFields, a.output());
    nufft.evaluateGrid(set.components, grid, t, kAllFields, b.output());
    for (int level = 0; level < grid.levelCount(); ++level) {
        EXPECT_EQ(nufft.lastGridPath(level), GridPath::nufft);
        EXPECT_EQ(direct.lastGridPath(level), GridPath::direct);
    }
    return compare(a, b);
}

void expectAgreement(const ComponentSet& set, const ViewGridParams& params,
                     const std::string& what) {
    const ViewGrid grid(params, set.band.wMax, set.params.gravity);
    for (const double t : {0.0, 1e5}) {
        const Difference d = bothPaths(set, grid, t);
        SCOPED_TRACE(what + ", t " + std::to_string(t));
        EXPECT_LE(d.displacement, displacementTolerance(set.components));
        EXPECT_LE(d.normal, kNormalTolerance);
        EXPECT_LE(d.jacobian, kJacobianTolerance);
        std::printf("%s, K %zu, sum |a| %.1f m, t %.0f s: displacement %.2e m (tolerance "
                    "%.2e), normal %.2e rad, J %.2e\n",
                    what.c_str(), set.components.size(), sumOfAmplitudes(set.components), t,
                    d.displacement, displacementTolerance(set.components), d.normal, d.jacobian);
    }
}

// The 10 m/s, 16-direction sea prepared at t = 0 on the one level of an M-cell grid, and that
// level's lattice: what a NufftLevel is given.
struct OneLevel {
    explicit OneLevel(int cells)
        : set(sea(10.0, 16)), grid({cells, 1}, set.band.wMax, set.params.gravity) {
        prep.prepare(set.components, 0.0, 1.0);
        lattice = detail::latticeOf(grid.blocks(), 0);
        kAll = static_cast<int>(prep.size());
    }
    ComponentSet set;
    ViewGrid grid;
    detail::PreparedComponents prep;
    detail::LevelLattice lattice;
    int kAll = 0;
};

// A finest spacing (m) with which the 10 m/s sea's levels fade (SurfaceEvaluatorTest).
constexpr double kFadingSpacing = 3.0;

} // namespace

TEST(NufftGrid, MatchesTheDirectSumAcrossSeas) {
    for (const double wind : {5.0, 10.0, 25.0}) {
        for (const int directions : {16, 128}) {
            const ComponentSet set = sea(wind, directions);
            expectAgreement(set, {128, 3, 0.0, 1e6, -1e6},
                            "wind " + std::to_string(wind) + ", " + std::to_string(directions) +
                                " directions");
        }
    }
}

TEST(NufftGrid, MatchesTheDirectSumWithFadingLevelsAndFiniteDepth) {
    for (const double depth : {kDeepWater, 20.0}) {
        const ComponentSet set = sea(10.0, 16, depth);
        const std::string what = depth == kDeepWater ? "deep" : "20 m deep";
        // Fading levels (each level drops components the next coarser one keeps), near the
        // origin and far from it, and a grid with horizon levels.
        expectAgreement(set, {128, 3, kFadingSpacing, 0.0, 0.0}, what + ", fading");
        expectAgreement(set, {128, 3, kFadingSpacing, -3e5, 7e5}, what + ", fading, far");
        expectAgreement(set, {64, 2, 0.0, 1e6, 1e6, 3}, what + ", horizon levels");
    }
}

TEST(NufftGrid, MatchesTheDirectSumOnADenseSea) {
    // Several thousand components, as measured seas bring: 25 m/s over 256 directions.
    const ComponentSet set = sea(25.0, 256);
    ASSERT_GT(set.components.size(), 3000U);
    expectAgreement(set, {128, 3, 0.0, 1e6, -1e6}, "dense");
}

TEST(NufftGrid, ChooserPicksTheNufftForDenseSeasAndTheDirectSumForSparseOnes) {
    const ComponentSet sparse = sea(10.0, 4);
    const ComponentSet dense = sea(10.0, 256);
    const ViewGrid grid({128, 3}, dense.band.wMax, dense.params.gravity);
    SurfaceEvaluator evaluator(EvaluatorParams{1});
    Fields f(grid.vertexCount());
    evaluator.evaluateGrid(sparse.components, grid, 0.0, kAllFields, f.output());
    for (int level = 0; level < grid.levelCount(); ++level) {
        EXPECT_EQ(evaluator.lastGridPath(level), GridPath::direct) << "level " << level;
    }
    evaluator.evaluateGrid(dense.components, grid, 0.0, kAllFields, f.output());
    for (int level = 0; level < grid.levelCount(); ++level) {
        EXPECT_EQ(evaluator.lastGridPath(level), GridPath::nufft) << "level " << level;
    }
    // The model itself: the crossover lies between these.
    const detail::NufftSettings settings;
    EXPECT_LT(detail::directCost(100, 16641, 8, 1),
              detail::nufftCost(100, 129, 16641, 8, false, settings));
    EXPECT_GT(detail::directCost(5000, 16641, 8, 1),
              detail::nufftCost(5000, 129, 16641, 8, false, settings));
}

TEST(NufftGrid, ATooNarrowKernelFailsTheComparison) {
    // Negative control: the transform with 3 taps instead of the rule's 8 against the direct sum
    // on one level's lattice must miss the displacement tolerance.
    const OneLevel one(128);
    const ComponentSet& set = one.set;
    const ViewGrid& grid = one.grid;
    const detail::FieldSet fields = detail::activeFields(kDisplacement);
    const auto worst = [&](double relativeTolerance, double sigma = 2.0) {
        detail::NufftLevel level;
        level.evaluate(one.prep, one.lattice, one.kAll, one.kAll, fields,
                       {relativeTolerance, sigma});
        Fields fast(grid.vertexCount()), exact(grid.vertexCount());
        level.writeBlock(grid.blocks()[0], nullptr, kDisplacement, fast.output());
        SurfaceEvaluator direct(EvaluatorParams{1, 1.0, false, true, GridPath::direct});
        direct.evaluateGrid(set.components, grid, 0.0, kDisplacement, exact.output());
        double d = 0.0;
        for (std::size_t i = 0; i < fast.dy.size(); ++i) {
            d = std::max(d, std::abs(double{fast.dy[i]} - exact.dy[i]));
        }
        return d;
    };
    const double tolerance = displacementTolerance(set.components);
    EXPECT_LE(worst(1e-7), tolerance);
    EXPECT_LE(worst(1e-7, 1.25), tolerance); // the narrowest FFT the chooser picks from
    EXPECT_GT(worst(1e-2), tolerance);       // nufftWidth(1e-2, 2) = 3 taps
    std::printf("one level, 8 taps: %.2e m, 3 taps: %.2e m (tolerance %.2e m)\n", worst(1e-7),
                worst(1e-2), tolerance);
}

TEST(NufftGrid, RejectsAnUnknownPath) {
    EXPECT_THROW(SurfaceEvaluator(EvaluatorParams{1, 1.0, false, true, static_cast<GridPath>(7)}),
                 std::invalid_argument);
}

TEST(NufftGrid, ScatteredBlocksStayOnTheDirectSum) {
    // Two 9 x 9 blocks 1e5 spacings apart on one level: their lattice would have 1e5 vertices a
    // side, so even a forced NUFFT takes the direct sum (limits::kMaxNufftLattice).
    const ComponentSet set = sea(10.0, 16);
    const double s = 2.0;
    const std::vector<GridBlock> blocks = {{0, 0.0, 0.0, s, 9, 9, 0},
                                           {0, 1e5 * s, 0.0, s, 9, 9, 81}};
    SurfaceEvaluator nufft(EvaluatorParams{1, 1.0, false, true, GridPath::nufft});
    Fields f(162);
    nufft.evaluateBlocks(set.components, blocks, nullptr, {s}, 0.0, kAllFields, f.output());
    EXPECT_EQ(nufft.lastGridPath(0), GridPath::direct);
}

TEST(NufftGrid, SwitchingOversamplingsReusesTheirPlans) {
    // A level switching between two oversamplings (2 and the smallest, 1.25) alternates between
    // two shapes: each is planned once, then reused.
    const OneLevel one(64);
    detail::NufftLevel level;
    for (int i = 0; i < 4; ++i) {
        level.evaluate(one.prep, one.lattice, one.kAll, one.kAll,
                       detail::activeFields(kDisplacement), {1e-7, i % 2 == 0 ? 2.0 : 1.25});
    }
    EXPECT_EQ(level.shapeCount(), 2U);
    level.evaluate(one.prep, one.lattice, one.kAll, one.kAll, detail::activeFields(kAllFields),
                   {1e-7, 2.0});
    EXPECT_EQ(level.shapeCount(), 3U); // another plane count is another shape
}

TEST(NufftGrid, ALevelKeepsItsOversamplingWhileItIsNearlyTheCheapest) {
    // A component count drifting across the boundary between two candidates must not re-plan
    // FFTW on every frame: the last frame's settings stay while within kKeepShape of the best.
    const int modes = 129;
    const std::size_t vertices = 16641;
    int kept = 0, replaced = 0;
    for (const int components : {300, 3000, 30000}) {
        const detail::NufftSettings best =
            detail::cheaperSettings(components, modes, vertices, 3, false, 1e-7);
        const double bestCost = detail::nufftCost(components, modes, vertices, 3, false, best);
        for (const int grid : detail::nufftGridCandidates(modes)) {
            const detail::NufftSettings previous{1e-7, static_cast<double>(grid) / modes};
            const detail::NufftSettings chosen =
                detail::cheaperSettings(components, modes, vertices, 3, false, 1e-7, &previous);
            const double cost = detail::nufftCost(components, modes, vertices, 3, false, previous);
            if (cost <= detail::kKeepShape * bestCost) {
                EXPECT_EQ(chosen.sigma, previous.sigma) << components << " components, " << grid;
                kept += chosen.sigma != best.sigma ? 1 : 0;
            } else {
                EXPECT_EQ(chosen.sigma, best.sigma) << components << " components, " << grid;
                ++replaced;
            }
        }
    }
    EXPECT_GT(kept, 0);     // a near-best other shape was kept
    EXPECT_GT(replaced, 0); // and a far one replaced
}
