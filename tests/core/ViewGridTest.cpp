// The view grid: counts, crack- and T-junction-free topology, winding, blocks, snapping without
// swimming, extent, the anti-aliasing fade and the automatic spacing.
#include <seastate/core/grid/ViewGrid.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <ostream>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

using namespace seastate::core;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

struct GridCase {
    int cells;
    int levels;
    double spacing; // (m)
    double viewX;   // (m)
    double viewZ;   // (m)
};

std::ostream& operator<<(std::ostream& out, const GridCase& c) {
    return out << "M " << c.cells << ", L " << c.levels << ", d " << c.spacing << ", view ("
               << c.viewX << ", " << c.viewZ << ")";
}

ViewGrid build(const GridCase& c) {
    ViewGridParams p;
    p.cellsPerLevel = c.cells;
    p.levels = c.levels;
    p.spacing = c.spacing;
    p.viewX = c.viewX;
    p.viewZ = c.viewZ;
    return {p, 2.5, 9.8};
}

// The documented formulas, written independently of the implementation.
std::size_t expectedVertices(int cells, int levels) {
    const auto m = static_cast<std::size_t>(cells);
    const auto l = static_cast<std::size_t>(levels);
    return (m + 1) * (m + 1) + (l - 1) * (3 * m * m / 4 + m);
}

std::size_t expectedTriangles(int cells, int levels) {
    const auto m = static_cast<std::size_t>(cells);
    const auto l = static_cast<std::size_t>(levels);
    return 2 * m * m + (l - 1) * (3 * m * m / 2 + 2 * m);
}

// Exact integer lattice coordinates of every vertex in units of the finest spacing d.
struct Lattice {
    std::vector<std::int64_t> x, z;
};

Lattice latticeOf(const ViewGrid& g) {
    Lattice l;
    const double d = g.spacing();
    for (std::size_t v = 0; v < g.vertexCount(); ++v) {
        l.x.push_back(std::llround(g.restX()[v] / d));
        l.z.push_back(std::llround(g.restZ()[v] / d));
    }
    return l;
}

std::uint64_t pointKey(std::int64_t x, std::int64_t z) {
    return (static_cast<std::uint64_t>(x) << 32U) ^ static_cast<std::uint64_t>(z & 0xffffffff);
}

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32U) | std::max(a, b);
}

std::unordered_map<std::uint64_t, int> edgeUses(const ViewGrid& g) {
    std::unordered_map<std::uint64_t, int> uses;
    const auto& t = g.triangles();
    for (std::size_t i = 0; i < t.size(); i += 3) {
        ++uses[edgeKey(t[i], t[i + 1])];
        ++uses[edgeKey(t[i + 1], t[i + 2])];
        ++uses[edgeKey(t[i + 2], t[i])];
    }
    return uses;
}

// Position hash for exact (bitwise) comparison of rest points between grids.
struct PositionHash {
    std::size_t operator()(const std::pair<double, double>& p) const {
        std::uint64_t a = 0;
        std::uint64_t b = 0;
        std::memcpy(&a, &p.first, sizeof a);
        std::memcpy(&b, &p.second, sizeof b);
        return std::hash<std::uint64_t>()(a * 0x9E3779B97F4A7C15ULL ^ b);
    }
};

using PositionSet = std::unordered_set<std::pair<double, double>, PositionHash>;

PositionSet positionsOf(const ViewGrid& g) {
    PositionSet s;
    for (std::size_t v = 0; v < g.vertexCount(); ++v) {
        s.insert({g.restX()[v], g.restZ()[v]});
    }
    return s;
}

double smoothstep(double t) {
    return t * t * (3.0 - 2.0 * t);
}

class ViewGridCases : public ::testing::TestWithParam<GridCase> {};

} // namespace

TEST_P(ViewGridCases, CountsMatchTheFormulas) {
    const GridCase c = GetParam();
    const ViewGrid g = build(c);
    EXPECT_EQ(g.vertexCount(), expectedVertices(c.cells, c.levels));
    EXPECT_EQ(g.triangleCount(), expectedTriangles(c.cells, c.levels));
    // Euler for a triangulated disk, V - E + T = 1 with 3 T = 2 E - B and B = 4 M boundary edges.
    EXPECT_EQ(2 * g.vertexCount(), 2 + g.triangleCount() + 4 * static_cast<std::size_t>(c.cells));
    EXPECT_EQ(g.blocks().size(), static_cast<std::size_t>(1 + 4 * (c.levels - 1)));
    EXPECT_EQ(g.restZ().size(), g.vertexCount());
    EXPECT_EQ(g.vertexLevel().size(), g.vertexCount());
    EXPECT_EQ(g.fade().size(), g.vertexCount());
}

TEST_P(ViewGridCases, EveryVertexOnceOnItsLattice) {
    const ViewGrid g = build(GetParam());
    const Lattice l = latticeOf(g);
    std::unordered_set<std::uint64_t> seen;
    for (std::size_t v = 0; v < g.vertexCount(); ++v) {
        // Positions are computed as integer * d; dividing back recovers the integer to a few ulp.
        EXPECT_NEAR(g.restX()[v] / g.spacing(), static_cast<double>(l.x[v]), 1e-6);
        EXPECT_NEAR(g.restZ()[v] / g.spacing(), static_cast<double>(l.z[v]), 1e-6);
        const std::int64_t step = std::int64_t{1} << g.vertexLevel()[v];
        EXPECT_EQ(l.x[v] % step, 0) << v;
        EXPECT_EQ(l.z[v] % step, 0) << v;
        EXPECT_TRUE(seen.insert(pointKey(l.x[v], l.z[v])).second) << "duplicate vertex " << v;
    }
}

TEST_P(ViewGridCases, EdgesAreManifoldAndBoundaryIsTheOuterSquare) {
    const GridCase c = GetParam();
    const ViewGrid g = build(c);
    const auto uses = edgeUses(g);
    std::vector<bool> used(g.vertexCount(), false);
    for (std::uint32_t v : g.triangles()) {
        ASSERT_LT(v, g.vertexCount());
        used[v] = true;
    }
    EXPECT_TRUE(std::all_of(used.begin(), used.end(), [](bool u) { return u; }));
    std::size_t boundary = 0;
    for (const auto& [key, count] : uses) {
        const auto a = static_cast<std::size_t>(key >> 32U);
        const auto b = static_cast<std::size_t>(key & 0xffffffffU);
        ASSERT_TRUE(count == 1 || count == 2) << "edge used " << count << " times";
        if (count == 1) {
            ++boundary;
            const double ax = g.restX()[a], az = g.restZ()[a];
            const double bx = g.restX()[b], bz = g.restZ()[b];
            const bool onSide =
                (ax == g.minX() && bx == g.minX()) || (ax == g.maxX() && bx == g.maxX()) ||
                (az == g.minZ() && bz == g.minZ()) || (az == g.maxZ() && bz == g.maxZ());
            EXPECT_TRUE(onSide) << "open edge inside the grid at (" << ax << ", " << az << ")";
        }
    }
    // The outermost level's square has M cells per side and no odd vertices on it.
    EXPECT_EQ(boundary, 4 * static_cast<std::size_t>(c.cells));
}

TEST_P(ViewGridCases, NoVertexInsideAnEdge) {
    const ViewGrid g = build(GetParam());
    const Lattice l = latticeOf(g);
    std::unordered_set<std::uint64_t> points;
    for (std::size_t v = 0; v < g.vertexCount(); ++v) {
        points.insert(pointKey(l.x[v], l.z[v]));
    }
    // Every vertex is a point of the d-lattice, so a vertex strictly inside edge ab must be one of
    // the gcd(|dx|, |dz|) - 1 lattice points strictly between a and b.
    std::size_t tJunctions = 0;
    for (const auto& entry : edgeUses(g)) {
        const auto a = static_cast<std::size_t>(entry.first >> 32U);
        const auto b = static_cast<std::size_t>(entry.first & 0xffffffffU);
        const std::int64_t dx = l.x[b] - l.x[a];
        const std::int64_t dz = l.z[b] - l.z[a];
        const std::int64_t steps = std::gcd(std::abs(dx), std::abs(dz));
        ASSERT_GT(steps, 0) << "degenerate edge";
        for (std::int64_t j = 1; j < steps; ++j) {
            tJunctions += points.count(pointKey(l.x[a] + j * dx / steps, l.z[a] + j * dz / steps));
        }
    }
    EXPECT_EQ(tJunctions, 0U);
}

TEST_P(ViewGridCases, TrianglesFaceUpAndTileTheExtent) {
    const GridCase c = GetParam();
    const ViewGrid g = build(c);
    const Lattice l = latticeOf(g);
    const auto& t = g.triangles();
    // Twice the signed area, exactly, in d^2: y of (b - a) x (c - a) = ez fx - ex fz.
    std::int64_t twiceArea = 0;
    std::size_t downward = 0;
    for (std::size_t i = 0; i < t.size(); i += 3) {
        const std::int64_t ex = l.x[t[i + 1]] - l.x[t[i]], ez = l.z[t[i + 1]] - l.z[t[i]];
        const std::int64_t fx = l.x[t[i + 2]] - l.x[t[i]], fz = l.z[t[i + 2]] - l.z[t[i]];
        const std::int64_t crossY = ez * fx - ex * fz;
        downward += crossY <= 0 ? 1 : 0;
        twiceArea += crossY;
        // The same sign from the double positions the renderer sees.
        const double dex = g.restX()[t[i + 1]] - g.restX()[t[i]];
        const double dez = g.restZ()[t[i + 1]] - g.restZ()[t[i]];
        const double dfx = g.restX()[t[i + 2]] - g.restX()[t[i]];
        const double dfz = g.restZ()[t[i + 2]] - g.restZ()[t[i]];
        EXPECT_GT(dez * dfx - dex * dfz, 0.0) << "triangle " << i / 3;
    }
    EXPECT_EQ(downward, 0U);
    // All upward, manifold and as large as the extent: the triangles tile it without overlap.
    const std::int64_t side = std::int64_t{c.cells} << (c.levels - 1);
    EXPECT_EQ(twiceArea, 2 * side * side);
}

TEST_P(ViewGridCases, BlocksCoverAllVerticesWithTheirPositions) {
    const ViewGrid g = build(GetParam());
    const Lattice l = latticeOf(g);
    auto lattice = [&](double x) { return std::llround(x / g.spacing()); };
    std::size_t next = 0;
    for (const GridBlock& b : g.blocks()) {
        EXPECT_EQ(b.firstVertex, next);
        ASSERT_GT(b.nx, 0);
        ASSERT_GT(b.nz, 0);
        EXPECT_EQ(b.spacing, g.levelSpacing(b.level));
        const double size = g.levelSize(b.level);
        for (int iz = 0; iz < b.nz; ++iz) {
            for (int ix = 0; ix < b.nx; ++ix) {
                const std::size_t v = b.firstVertex + static_cast<std::size_t>(iz * b.nx + ix);
                ASSERT_LT(v, g.vertexCount());
                EXPECT_EQ(g.vertexLevel()[v], b.level);
                // origin + i s rounds twice where restX rounds once: a few ulp of the coordinate.
                const double x = b.originX + ix * b.spacing;
                const double z = b.originZ + iz * b.spacing;
                EXPECT_NEAR(g.restX()[v], x, 4 * kEps * (std::abs(x) + size));
                EXPECT_NEAR(g.restZ()[v], z, 4 * kEps * (std::abs(z) + size));
                // Inside its own level's square, and not on or inside the finer one's (compared
                // in exact lattice units: x0 + size rounds differently from restX at 1e6 m).
                const std::int64_t lx = l.x[v], lz = l.z[v];
                const std::int64_t x0 = lattice(g.levelMinX(b.level));
                const std::int64_t z0 = lattice(g.levelMinZ(b.level));
                const std::int64_t n = lattice(size);
                EXPECT_TRUE(lx >= x0 && lx <= x0 + n && lz >= z0 && lz <= z0 + n);
                if (b.level > 0) {
                    const std::int64_t fx = lattice(g.levelMinX(b.level - 1));
                    const std::int64_t fz = lattice(g.levelMinZ(b.level - 1));
                    const std::int64_t fn = lattice(g.levelSize(b.level - 1));
                    EXPECT_FALSE(lx >= fx && lx <= fx + fn && lz >= fz && lz <= fz + fn);
                }
            }
        }
        next += static_cast<std::size_t>(b.nx) * b.nz;
    }
    EXPECT_EQ(next, g.vertexCount());
}

TEST_P(ViewGridCases, LevelsSnapAndFollowTheViewer) {
    const GridCase c = GetParam();
    const ViewGrid g = build(c);
    for (int i = 0; i < c.levels; ++i) {
        const double s = g.levelSpacing(i);
        EXPECT_DOUBLE_EQ(s, c.spacing * std::pow(2.0, i));
        EXPECT_DOUBLE_EQ(g.levelSize(i), c.cells * s);
        // The origin is a multiple of 2 s (exactly: it is computed as an integer times d).
        const double qx = g.levelMinX(i) / (2 * s), qz = g.levelMinZ(i) / (2 * s);
        EXPECT_NEAR(qx, std::round(qx), 1e-6);
        EXPECT_NEAR(qz, std::round(qz), 1e-6);
        // Snapping moves the square's centre at most one cell of the level from the viewer.
        // Coordinates near the viewpoint carry rounding of a few ulp of |view|.
        const double rounding = 8 * kEps * (std::abs(c.viewX) + std::abs(c.viewZ) + g.levelSize(i));
        const double slack = s + rounding;
        EXPECT_LE(std::abs(g.levelMinX(i) + g.levelSize(i) / 2 - c.viewX), slack);
        EXPECT_LE(std::abs(g.levelMinZ(i) + g.levelSize(i) / 2 - c.viewZ), slack);
        if (i > 0) {
            // The finer square lies on this level's lattice, at least the fade band inside it.
            const double band = g.fadeBandCells() * s - rounding;
            const double left = g.levelMinX(i - 1) - g.levelMinX(i);
            const double low = g.levelMinZ(i - 1) - g.levelMinZ(i);
            EXPECT_NEAR(left / s, std::round(left / s), 1e-6);
            EXPECT_NEAR(low / s, std::round(low / s), 1e-6);
            EXPECT_GE(left, band);
            EXPECT_GE(low, band);
            EXPECT_GE(g.levelSize(i) - g.levelSize(i - 1) - left, band);
            EXPECT_GE(g.levelSize(i) - g.levelSize(i - 1) - low, band);
        }
    }
}

TEST_P(ViewGridCases, ExtentIsTheOutermostSquare) {
    const GridCase c = GetParam();
    const ViewGrid g = build(c);
    const double side = c.cells * c.spacing * std::pow(2.0, c.levels - 1);
    const double tolerance = 4 * kEps * (std::abs(g.minX()) + std::abs(g.minZ()) + side);
    EXPECT_NEAR(g.maxX() - g.minX(), side, tolerance);
    EXPECT_NEAR(g.maxZ() - g.minZ(), side, tolerance);
    EXPECT_EQ(g.minX(), *std::min_element(g.restX().begin(), g.restX().end()));
    EXPECT_EQ(g.maxX(), *std::max_element(g.restX().begin(), g.restX().end()));
    EXPECT_EQ(g.minZ(), *std::min_element(g.restZ().begin(), g.restZ().end()));
    EXPECT_EQ(g.maxZ(), *std::max_element(g.restZ().begin(), g.restZ().end()));
    EXPECT_TRUE(c.viewX > g.minX() && c.viewX < g.maxX());
    EXPECT_TRUE(c.viewZ > g.minZ() && c.viewZ < g.maxZ());
}

TEST_P(ViewGridCases, FadeFollowsTheDocumentedSmoothstep) {
    const GridCase c = GetParam();
    const ViewGrid g = build(c);
    const int band = g.fadeBandCells();
    EXPECT_EQ(band, std::max(1, c.cells / 8));
    std::vector<int> borderVertices(static_cast<std::size_t>(c.levels), 0);
    for (std::size_t v = 0; v < g.vertexCount(); ++v) {
        const int i = g.vertexLevel()[v];
        const float f = g.fade()[v];
        ASSERT_TRUE(f >= 0.0F && f <= 1.0F);
        if (i == c.levels - 1) {
            EXPECT_EQ(f, 1.0F); // the outermost level keeps what it has
            continue;
        }
        // Distance in cells of level i to the level's outer border.
        const double s = g.levelSpacing(i);
        const double dx =
            std::min(g.restX()[v] - g.levelMinX(i), g.levelMinX(i) + g.levelSize(i) - g.restX()[v]);
        const double dz =
            std::min(g.restZ()[v] - g.levelMinZ(i), g.levelMinZ(i) + g.levelSize(i) - g.restZ()[v]);
        const long distance = std::lround(std::min(dx, dz) / s);
        if (distance == 0) {
            EXPECT_EQ(f, 0.0F) << "outer border of level " << i;
            ++borderVertices[static_cast<std::size_t>(i)];
        } else if (distance >= band) {
            EXPECT_EQ(f, 1.0F);
        } else {
            // float storage: half an ulp of 1.
            EXPECT_NEAR(f, smoothstep(static_cast<double>(distance) / band), 1e-7);
        }
    }
    // Each inner level has its whole outer border: 4 M vertices.
    for (int i = 0; i + 1 < c.levels; ++i) {
        EXPECT_EQ(borderVertices[static_cast<std::size_t>(i)], 4 * c.cells);
    }
}

TEST_P(ViewGridCases, EveryBandWeightIsContinuousOverTheMesh) {
    const GridCase c = GetParam();
    const ViewGrid g = build(c);
    const Lattice l = latticeOf(g);
    const auto uses = edgeUses(g);
    // Weight of the components level i keeps and level i+1 drops, as the evaluator applies it:
    // 1 on finer levels (which keep them unfaded), fade on level i, 0 on coarser levels.
    // The smoothstep's slope is at most 3/2 per band width, and the distance to the border changes
    // by at most the Chebyshev length of an edge, so |dw| <= 1.5 / band * length (+ float
    // rounding).
    const double slope = 1.5 / g.fadeBandCells();
    for (int i = 0; i + 1 < c.levels; ++i) {
        auto weight = [&](std::size_t v) {
            const int level = g.vertexLevel()[v];
            return level < i ? 1.0 : level == i ? static_cast<double>(g.fade()[v]) : 0.0;
        };
        double worst = 0.0;
        for (const auto& entry : uses) {
            const auto a = static_cast<std::size_t>(entry.first >> 32U);
            const auto b = static_cast<std::size_t>(entry.first & 0xffffffffU);
            const auto chebyshev =
                static_cast<double>(std::max(std::abs(l.x[b] - l.x[a]), std::abs(l.z[b] - l.z[a])));
            const double length = chebyshev / static_cast<double>(std::int64_t{1} << i);
            const double excess = std::abs(weight(a) - weight(b)) - slope * length;
            worst = std::max(worst, excess);
        }
        EXPECT_LE(worst, 1e-6) << "band of level " << i;
    }
}

TEST_P(ViewGridCases, NoSwimmingWhenTheViewerMoves) {
    const GridCase c = GetParam();
    const ViewGrid a = build(c);
    const double d = c.spacing;
    const double coarse = a.levelSpacing(c.levels - 1);
    for (const auto& [mx, mz] :
         std::vector<std::pair<double, double>>{{0.1 * d, 0.0},
                                                {0.0, 0.5 * d},
                                                {d, -0.99 * d},
                                                {1.01 * d, 1.5 * d},
                                                {2 * d, 3 * d},
                                                {-7.3 * d, 64 * d},
                                                {0.7 * coarse, -2.2 * coarse},
                                                {1000.37, -2345.6}}) {
        GridCase moved = c;
        moved.viewX += mx;
        moved.viewZ += mz;
        const ViewGrid b = build(moved);
        const PositionSet there = positionsOf(b);
        std::size_t kept = 0;
        std::size_t lost = 0;
        for (std::size_t v = 0; v < a.vertexCount(); ++v) {
            const int i = a.vertexLevel()[v];
            const double x = a.restX()[v], z = a.restZ()[v];
            const bool inView = x >= b.levelMinX(i) && x <= b.levelMinX(i) + b.levelSize(i) &&
                                z >= b.levelMinZ(i) && z <= b.levelMinZ(i) + b.levelSize(i);
            if (inView) {
                ++kept;
                lost += there.count({x, z}) == 0 ? 1 : 0;
            }
        }
        EXPECT_EQ(lost, 0U) << "moved by (" << mx << ", " << mz << ")";
        if (std::abs(mx) < a.levelSize(0) / 4 && std::abs(mz) < a.levelSize(0) / 4) {
            EXPECT_GT(kept, a.vertexCount() / 2); // the test compares something
        }
        // isCurrentFor says exactly when the rebuilt grid differs.
        const bool same = b.restX() == a.restX() && b.restZ() == a.restZ() &&
                          b.triangles() == a.triangles() && b.fade() == a.fade();
        EXPECT_EQ(a.isCurrentFor(moved.viewX, moved.viewZ), same);
    }
}

TEST_P(ViewGridCases, MovingByACoarseSnapStepTranslatesTheGrid) {
    const GridCase c = GetParam();
    const ViewGrid a = build(c);
    // 2 s_(L-1) is a whole number of snap steps on every level: the grid moves rigidly.
    const double step = 2 * a.levelSpacing(c.levels - 1);
    for (const auto& [jx, jz] : std::vector<std::pair<int, int>>{{1, 0}, {-3, 5}, {1000, -1000}}) {
        GridCase moved = c;
        moved.viewX += jx * step;
        moved.viewZ += jz * step;
        const ViewGrid b = build(moved);
        ASSERT_EQ(b.vertexCount(), a.vertexCount());
        EXPECT_EQ(b.triangles(), a.triangles());
        EXPECT_EQ(b.vertexLevel(), a.vertexLevel());
        EXPECT_EQ(b.fade(), a.fade());
        double worst = 0.0;
        const double scale = std::abs(moved.viewX) + std::abs(moved.viewZ) + a.levelSize(0) +
                             std::abs(c.viewX) + std::abs(c.viewZ);
        for (std::size_t v = 0; v < a.vertexCount(); ++v) {
            worst = std::max(worst, std::abs(b.restX()[v] - a.restX()[v] - jx * step));
            worst = std::max(worst, std::abs(b.restZ()[v] - a.restZ()[v] - jz * step));
        }
        EXPECT_LE(worst, 8 * kEps * scale);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Configurations, ViewGridCases,
    ::testing::Values(GridCase{8, 1, 1.0, 0.0, 0.0}, GridCase{8, 3, 1.0, 0.0, 0.0},
                      GridCase{8, 3, 0.3, 1e6, -1e6}, GridCase{10, 2, 0.7, -3.3, 12.9},
                      GridCase{12, 3, 0.25, 5.6, -0.4}, GridCase{16, 4, 1.0, 0.0, 0.0},
                      GridCase{16, 4, 0.37, -1e6, 1e6}, GridCase{8, 6, 0.5, 17.0, 3.0},
                      GridCase{128, 3, 1.2315, 0.0, 0.0}, GridCase{128, 3, 1.2315, 1e6, -1e6}));

TEST(ViewGrid, DefaultGridFor10MetresPerSecond) {
    // w_max = 2.5 rad/s (class 3 band edge), g = 9.8: d = (2 pi 9.8 / 2.5^2) / 8.
    const ViewGrid g(ViewGridParams{}, 2.5, 9.8);
    const double d = 2.0 * 3.14159265358979323846 * 9.8 / 6.25 / 8.0;
    EXPECT_NEAR(g.spacing(), d, 1e-15 * d);
    EXPECT_NEAR(d, 1.2315, 1e-4);
    EXPECT_EQ(g.vertexCount(), 41473U);
    EXPECT_EQ(g.triangleCount(), 82432U);
    EXPECT_NEAR(g.maxX() - g.minX(), 512 * d, 1e-12);
    EXPECT_NEAR(g.maxX() - g.minX(), 630.5, 0.1);
    EXPECT_EQ(g.fadeBandCells(), 16);
    // The band edge's wave is 8 d = 2 s_2 long, exactly at level 2's limit: kept on every level.
    EXPECT_EQ(g.levelsKept(2.5 * 2.5 / 9.8), 3);
    EXPECT_EQ(g.levelsKept(2.5 * 2.5 / 9.8 * 1.001), 2);
}

TEST(ViewGrid, AutomaticSpacingIsAFractionOfTheShortestWaveClamped) {
    const double pi = 3.14159265358979323846;
    EXPECT_DOUBLE_EQ(automaticSpacing(2.5, 9.8), 2 * pi * 9.8 / 6.25 * kAutoSpacingFraction);
    EXPECT_DOUBLE_EQ(automaticSpacing(1.0, 9.81), 2 * pi * 9.81 / 8);
    EXPECT_EQ(automaticSpacing(0.5, 9.8), kAutoSpacingMax);  // unclamped: 30.8 m
    EXPECT_EQ(automaticSpacing(20.0, 9.8), kAutoSpacingMin); // unclamped: 1.9 cm
    EXPECT_THROW(automaticSpacing(0.0, 9.8), std::invalid_argument);
    EXPECT_THROW(automaticSpacing(2.5, -1.0), std::invalid_argument);
    EXPECT_THROW(automaticSpacing(std::nan(""), 9.8), std::invalid_argument);
}

TEST(ViewGrid, LevelsKeptFollowTheNyquistRule) {
    ViewGridParams p;
    p.cellsPerLevel = 8;
    p.spacing = 1.0; // s = 1, 2, 4 m
    const ViewGrid g(p, 0.0, 0.0);
    const double pi = 3.14159265358979323846;
    EXPECT_EQ(g.levelsKept(0.0), 3);
    EXPECT_EQ(g.levelsKept(pi / 4), 3);          // wavelength 8 m = 2 s_2
    EXPECT_EQ(g.levelsKept(pi / 4 * 1.0001), 2); // just below 2 s_2
    EXPECT_EQ(g.levelsKept(pi / 2), 2);          // 4 m = 2 s_1
    EXPECT_EQ(g.levelsKept(pi), 1);              // 2 m = 2 s_0
    EXPECT_EQ(g.levelsKept(pi * 1.0001), 0);     // shorter than two finest spacings
    EXPECT_THROW(g.levelsKept(-1.0), std::invalid_argument);
}

TEST(ViewGrid, IsCurrentWithinASnapStep) {
    // M/4 = 32: level 0 of the grid at the origin snaps to -64 d and changes when the viewpoint
    // passes an odd multiple of d, so it stays current on [-d, d) along each axis.
    ViewGridParams p;
    p.spacing = 1.0;
    const ViewGrid g(p, 0.0, 0.0);
    EXPECT_EQ(g.levelMinX(0), -64.0);
    EXPECT_TRUE(g.isCurrentFor(0.999, -0.999));
    EXPECT_TRUE(g.isCurrentFor(-1.0, 0.0));
    EXPECT_FALSE(g.isCurrentFor(1.0, 0.0));
    EXPECT_FALSE(g.isCurrentFor(0.0, -1.001));
    EXPECT_FALSE(g.isCurrentFor(std::nan(""), 0.0));
}

TEST(ViewGrid, RebuildEqualsAFreshGrid) {
    ViewGridParams p;
    p.cellsPerLevel = 16;
    p.levels = 3;
    p.spacing = 0.5;
    ViewGrid g(p, 0.0, 0.0);
    for (const auto& [cells, levels, x] : std::vector<std::tuple<int, int, double>>{
             {16, 3, 3.7}, {16, 3, -1e6}, {24, 2, 0.2}, {8, 5, 17.0}}) {
        p.cellsPerLevel = cells;
        p.levels = levels;
        p.viewX = x;
        g.rebuild(p, 0.0, 0.0);
        const ViewGrid fresh(p, 0.0, 0.0);
        EXPECT_EQ(g.restX(), fresh.restX());
        EXPECT_EQ(g.restZ(), fresh.restZ());
        EXPECT_EQ(g.triangles(), fresh.triangles());
        EXPECT_EQ(g.fade(), fresh.fade());
        EXPECT_EQ(g.vertexLevel(), fresh.vertexLevel());
        ASSERT_EQ(g.blocks().size(), fresh.blocks().size());
        for (std::size_t b = 0; b < g.blocks().size(); ++b) {
            EXPECT_EQ(g.blocks()[b].firstVertex, fresh.blocks()[b].firstVertex);
            EXPECT_EQ(g.blocks()[b].originX, fresh.blocks()[b].originX);
            EXPECT_EQ(g.blocks()[b].nx, fresh.blocks()[b].nx);
        }
        EXPECT_EQ(g.maxZ(), fresh.maxZ());
    }
    // A rejected rebuild leaves the grid untouched.
    const std::vector<double> before = g.restX();
    ViewGridParams bad = p;
    bad.cellsPerLevel = 9;
    EXPECT_THROW(g.rebuild(bad, 0.0, 0.0), std::invalid_argument);
    EXPECT_EQ(g.restX(), before);
    EXPECT_EQ(g.params().cellsPerLevel, p.cellsPerLevel);
}

TEST(ViewGrid, RejectsBadParameters) {
    auto make = [](int cells, int levels, double spacing, double x, double z) {
        ViewGridParams p;
        p.cellsPerLevel = cells;
        p.levels = levels;
        p.spacing = spacing;
        p.viewX = x;
        p.viewZ = z;
        return ViewGrid(p, 2.5, 9.8);
    };
    EXPECT_NO_THROW(make(8, 1, 1.0, 0.0, 0.0));
    EXPECT_THROW(make(7, 3, 1.0, 0.0, 0.0), std::invalid_argument);
    EXPECT_THROW(make(6, 3, 1.0, 0.0, 0.0), std::invalid_argument);
    EXPECT_THROW(make(4098, 3, 1.0, 0.0, 0.0), std::invalid_argument);
    EXPECT_THROW(make(128, 0, 1.0, 0.0, 0.0), std::invalid_argument);
    EXPECT_THROW(make(128, 17, 1.0, 0.0, 0.0), std::invalid_argument);
    EXPECT_THROW(make(4096, 3, 1.0, 0.0, 0.0), std::invalid_argument); // 42 million vertices
    EXPECT_THROW(make(2048, 16, 1.0, 0.0, 0.0), std::invalid_argument);
    EXPECT_THROW(make(128, 3, -1.0, 0.0, 0.0), std::invalid_argument);
    EXPECT_THROW(make(128, 3, 1e-4, 0.0, 0.0), std::invalid_argument);
    EXPECT_THROW(make(128, 3, 1.0, std::nan(""), 0.0), std::invalid_argument);
    EXPECT_THROW(make(128, 3, 1.0, 0.0, 2e9), std::invalid_argument);
    // The automatic spacing needs a valid w_max; an explicit spacing does not.
    EXPECT_THROW(ViewGrid(ViewGridParams{}, 0.0, 9.8), std::invalid_argument);
    try {
        make(9, 3, 1.0, 0.0, 0.0);
        FAIL() << "odd M accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("cellsPerLevel"), std::string::npos);
    }
}

// Horizon levels are levels like the others: a grid of L levels and H horizon levels is the grid
// of L + H levels, vertex for vertex, and only its detail size remembers L.
TEST(ViewGridHorizon, HorizonLevelsExtendTheGridOutward) {
    ViewGridParams detail;
    detail.cellsPerLevel = 16;
    detail.levels = 3;
    detail.spacing = 0.5;
    detail.viewX = 13.7;
    detail.viewZ = -4.2;
    ViewGridParams horizon = detail;
    horizon.horizonLevels = 4;
    ViewGridParams whole = detail;
    whole.levels = 7;
    const ViewGrid withHorizon(horizon, 1.0, 9.8);
    const ViewGrid plain(whole, 1.0, 9.8);
    EXPECT_EQ(withHorizon.levelCount(), 7);
    EXPECT_EQ(withHorizon.restX(), plain.restX());
    EXPECT_EQ(withHorizon.restZ(), plain.restZ());
    EXPECT_EQ(withHorizon.triangles(), plain.triangles());
    EXPECT_EQ(withHorizon.fade(), plain.fade());
    EXPECT_DOUBLE_EQ(withHorizon.maxX() - withHorizon.minX(), 16 * 0.5 * 64);
    // The detail size is the 3 levels' square, M d 2^2; the whole grid is 16 times as wide.
    EXPECT_DOUBLE_EQ(withHorizon.detailSize(), 16 * 0.5 * 4);
    EXPECT_DOUBLE_EQ(plain.detailSize(), 16 * 0.5 * 64);
    // A wave of 2 spacings of level 6 is kept on all 7 levels.
    const double k = 3.14159265358979323846 / withHorizon.levelSpacing(6);
    EXPECT_EQ(withHorizon.levelsKept(k), 7);
}

TEST(ViewGridHorizon, RejectsHorizonLevelsOutOfRange) {
    ViewGridParams params;
    params.cellsPerLevel = 8;
    params.spacing = 1.0;
    params.horizonLevels = -1;
    EXPECT_THROW(ViewGrid(params, 1.0, 9.8), std::invalid_argument);
    params.horizonLevels = kMaxHorizonLevels + 1;
    EXPECT_THROW(ViewGrid(params, 1.0, 9.8), std::invalid_argument);
    params.levels = 10;
    params.horizonLevels = 7; // 17 levels in all
    EXPECT_THROW(ViewGrid(params, 1.0, 9.8), std::invalid_argument);
    params.horizonLevels = 6;
    EXPECT_NO_THROW(ViewGrid(params, 1.0, 9.8));
}
