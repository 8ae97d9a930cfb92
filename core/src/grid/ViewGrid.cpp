// Construction of the view grid: snapped level squares, their vertex blocks, the crack-free
// triangulation of the rings and the anti-aliasing fade (docs/grid.md derives every formula).
#include "common/Validate.h"

#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/grid/ViewGrid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace seastate::core {

namespace {

constexpr double kMaxView = limits::kMaxViewpoint; // (m)
constexpr double kMaxVertices = 33554432.0;        // 2^25: about 0.7 GB of vertex and index arrays

// Lower corner, in units of the level's spacing s, of the M-cell square centred on the viewpoint
// coordinate v (m) and snapped to a multiple of 2 s: 2 round((v / s - M/2) / 2). The viewpoint
// then lies within one cell of the square's centre.
std::int64_t snappedOrigin(double v, double s, int cells) {
    const double half = 0.5 * (v / s - 0.5 * cells);
    return 2 * static_cast<std::int64_t>(std::floor(half + 0.5));
}

// Snapped origin of level i >= 1 given level i-1's, adjusted (never needed in exact arithmetic,
// see docs/grid.md) so that level i-1 sits at least `band` cells of level i inside level i.
std::int64_t snappedOrigin(double v, double s, int cells, int band, std::int64_t finer) {
    std::int64_t a = snappedOrigin(v, s, cells);
    const std::int64_t fineCorner = finer / 2; // finer is even: exact
    while (fineCorner - a < band) {
        a -= 2;
    }
    while (fineCorner - a > cells / 2 - band) {
        a += 2;
    }
    return a;
}

// Snapped origins of every level for the viewpoint coordinate v (m).
void snapLevels(double v, double spacing, int cells, int levels, int band,
                std::vector<std::int64_t>& origin) {
    origin.resize(static_cast<std::size_t>(levels));
    origin[0] = snappedOrigin(v, spacing, cells);
    for (int i = 1; i < levels; ++i) {
        const auto li = static_cast<std::size_t>(i);
        origin[li] = snappedOrigin(v, std::ldexp(spacing, i), cells, band, origin[li - 1]);
    }
}

// Where one level's vertices sit in the arrays. A ring's four blocks, in this order: bottom
// (iz < cz, full width), top (iz > cz + M/2, full width), left (ix < cx) and right (ix > cx + M/2),
// the last two spanning cz <= iz <= cz + M/2. (cx, cz) is the finer square's lower corner in this
// level's cells.
struct LevelLayout {
    int cx = 0;
    int cz = 0;
    std::array<std::uint32_t, 4> first{};
};

class VertexIndexer {
public:
    VertexIndexer(const std::vector<LevelLayout>& layout, int cells)
        : m_layout(layout), m_cells(cells), m_half(cells / 2) {}

    // Index of the vertex at local lattice position (ix, iz), 0 <= ix, iz <= M, of level `level`;
    // points on or inside the finer square are handed down to the finer level.
    std::uint32_t operator()(int level, int ix, int iz) const {
        const int row = m_cells + 1;
        while (level > 0) {
            const LevelLayout& l = m_layout[static_cast<std::size_t>(level)];
            const int fx = ix - l.cx;
            const int fz = iz - l.cz;
            if (fx >= 0 && fx <= m_half && fz >= 0 && fz <= m_half) {
                ix = 2 * fx;
                iz = 2 * fz;
                --level;
                continue;
            }
            if (fz < 0) {
                return l.first[0] + static_cast<std::uint32_t>(iz * row + ix);
            }
            if (fz > m_half) {
                return l.first[1] + static_cast<std::uint32_t>((fz - m_half - 1) * row + ix);
            }
            if (fx < 0) {
                return l.first[2] + static_cast<std::uint32_t>(fz * l.cx + ix);
            }
            return l.first[3] + static_cast<std::uint32_t>(fz * (m_half - l.cx) + fx - m_half - 1);
        }
        return m_layout[0].first[0] + static_cast<std::uint32_t>(iz * row + ix);
    }

private:
    const std::vector<LevelLayout>& m_layout;
    int m_cells;
    int m_half;
};

// Throws std::invalid_argument unless the grid parameters are in range (see ViewGrid.h).
void validateParams(const ViewGridParams& params) {
    const int cells = params.cellsPerLevel;
    if (!limits::kGridCells.contains(cells) || cells % 2 != 0) {
        detail::fail("cellsPerLevel", "an even integer in " + limits::toString(limits::kGridCells),
                     cells);
    }
    if (!limits::kGridLevels.contains(params.levels)) {
        detail::fail("levels", "an integer in " + limits::toString(limits::kGridLevels),
                     params.levels);
    }
    if (params.horizonLevels < 0 || params.horizonLevels > kMaxHorizonLevels ||
        !limits::kGridLevels.contains(params.levels + params.horizonLevels)) {
        detail::fail("horizonLevels",
                     "an integer in [0, " + std::to_string(kMaxHorizonLevels) +
                         "] with levels + horizonLevels in " +
                         limits::toString(limits::kGridLevels),
                     params.horizonLevels);
    }
    const int levels = params.levels + params.horizonLevels;
    // V = (M+1)^2 + (L-1)(3 M^2/4 + M) (docs/grid.md), capped so a typo cannot ask for gigabytes.
    const double vertices =
        (cells + 1.0) * (cells + 1.0) + (levels - 1.0) * (0.75 * cells * cells + cells);
    if (vertices > kMaxVertices) {
        detail::fail("cellsPerLevel and levels", "such that the grid has at most 2^25 vertices",
                     vertices);
    }
    if (params.spacing != 0.0) {
        detail::requireInRange("spacing (m)", params.spacing, limits::kGridSpacing.lo,
                               limits::kGridSpacing.hi,
                               "0 (automatic) or in " + limits::toString(limits::kGridSpacing));
    }
    detail::requireIn("viewX (m)", params.viewX, limits::kViewpoint);
    detail::requireIn("viewZ (m)", params.viewZ, limits::kViewpoint);
}

// Fade weights of one level by local position: smoothstep of the distance (in cells) to the
// level's outer border over the band; the outermost level keeps every component it has.
std::vector<float> fadeTable(int half, int band) {
    std::vector<float> fadeOfDistance(static_cast<std::size_t>(half + 1));
    for (int distance = 0; distance <= half; ++distance) {
        const double t = std::min(1.0, static_cast<double>(distance) / band);
        fadeOfDistance[static_cast<std::size_t>(distance)] =
            static_cast<float>(t * t * (3.0 - 2.0 * t));
    }
    return fadeOfDistance;
}

// Writes the triangle (a, b, c) at out and moves out past it.
void putTriangle(std::uint32_t*& out, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    out[0] = a;
    out[1] = b;
    out[2] = c;
    out += 3;
}

// Level 0: two triangles per cell; corners in counter-clockwise order seen from +y are
// (ix, iz), (ix, iz+1), (ix+1, iz+1), (ix+1, iz), since (z-hat x x-hat) = +y.
void triangulateLevel0(int cells, std::uint32_t*& out) {
    const int row = cells + 1;
    for (int iz = 0; iz < cells; ++iz) {
        for (int ix = 0; ix < cells; ++ix) {
            const auto p00 = static_cast<std::uint32_t>(iz * row + ix);
            const std::uint32_t p01 = p00 + static_cast<std::uint32_t>(row);
            putTriangle(out, p00, p01, p01 + 1);
            putTriangle(out, p00, p01 + 1, p00 + 1);
        }
    }
}

// Rings: cells outside the finer square. A cell sharing an edge with the finer square has that
// edge's midpoint m (an odd vertex of the finer level) on its boundary; it becomes a fan of 3
// triangles from m around the cell's counter-clockwise boundary, so no T-junction remains.
void triangulateRings(const std::vector<LevelLayout>& layout, int cells, int levels,
                      std::uint32_t*& out) {
    const int half = cells / 2;
    const VertexIndexer vertex(layout, cells);
    for (int level = 1; level < levels; ++level) {
        const LevelLayout& l = layout[static_cast<std::size_t>(level)];
        for (int iz = 0; iz < cells; ++iz) {
            const bool inZ = iz >= l.cz && iz < l.cz + half;
            for (int ix = 0; ix < cells; ++ix) {
                const bool inX = ix >= l.cx && ix < l.cx + half;
                if (inX && inZ) {
                    continue;
                }
                const std::uint32_t p00 = vertex(level, ix, iz);
                const std::uint32_t p01 = vertex(level, ix, iz + 1);
                const std::uint32_t p11 = vertex(level, ix + 1, iz + 1);
                const std::uint32_t p10 = vertex(level, ix + 1, iz);
                // Boundary in counter-clockwise order starting after m, when there is an m.
                std::array<std::uint32_t, 4> fan{};
                std::uint32_t m = 0;
                bool seam = true;
                if (inX && iz == l.cz - 1) { // top edge on the finer square's bottom border
                    m = vertex(level - 1, 2 * (ix - l.cx) + 1, 0);
                    fan = {p11, p10, p00, p01};
                } else if (inX && iz == l.cz + half) { // bottom edge on its top border
                    m = vertex(level - 1, 2 * (ix - l.cx) + 1, cells);
                    fan = {p00, p01, p11, p10};
                } else if (inZ && ix == l.cx - 1) { // right edge on its left border
                    m = vertex(level - 1, 0, 2 * (iz - l.cz) + 1);
                    fan = {p10, p00, p01, p11};
                } else if (inZ && ix == l.cx + half) { // left edge on its right border
                    m = vertex(level - 1, cells, 2 * (iz - l.cz) + 1);
                    fan = {p01, p11, p10, p00};
                } else {
                    seam = false;
                }
                if (seam) {
                    putTriangle(out, m, fan[0], fan[1]);
                    putTriangle(out, m, fan[1], fan[2]);
                    putTriangle(out, m, fan[2], fan[3]);
                } else {
                    putTriangle(out, p00, p01, p11);
                    putTriangle(out, p00, p11, p10);
                }
            }
        }
    }
}

} // namespace

double automaticSpacing(double wMax, double gravity) {
    detail::requirePositive("wMax (rad/s)", wMax);
    detail::requirePositive("gravity (m/s^2)", gravity);
    // Shortest deep-water wavelength: k = w^2 / g (DESIGN.md 2.5), lambda = 2 pi / k.
    const double shortest = 2.0 * kPi * gravity / (wMax * wMax);
    return std::clamp(kAutoSpacingFraction * shortest, kAutoSpacingMin, kAutoSpacingMax);
}

ViewGrid::ViewGrid(const ViewGridParams& params, double wMax, double gravity) {
    rebuild(params, wMax, gravity);
}

// Appends the nx x nz vertex block of `level` whose lower corner is its lattice point (ix0, iz0):
// rest positions, level and fade; returns the block's first vertex index. next is the next free
// vertex index (advanced past the block).
std::uint32_t ViewGrid::addBlock(int level, int ix0, int iz0, int nx, int nz, std::size_t& next,
                                 const std::vector<float>& fadeOfDistance) {
    const int cells = m_params.cellsPerLevel;
    const int levels = m_levels;
    const auto li = static_cast<std::size_t>(level);
    const double s = levelSpacing(level);
    const bool outermost = level == levels - 1;
    GridBlock block;
    block.level = level;
    block.spacing = s;
    block.nx = nx;
    block.nz = nz;
    block.firstVertex = next;
    // Rest positions as (integer multiple of d) * d: bit-identical in every grid (no swimming).
    const std::int64_t gx0 = (m_originX[li] + ix0) * (std::int64_t{1} << level);
    const std::int64_t gz0 = (m_originZ[li] + iz0) * (std::int64_t{1} << level);
    block.originX = static_cast<double>(gx0) * m_spacing;
    block.originZ = static_cast<double>(gz0) * m_spacing;
    for (int jz = 0; jz < nz; ++jz) {
        const int iz = iz0 + jz;
        const double z = static_cast<double>(gz0 + (std::int64_t{jz} << level)) * m_spacing;
        const int dz = std::min(iz, cells - iz);
        for (int jx = 0; jx < nx; ++jx) {
            const int ix = ix0 + jx;
            m_restX[next] = static_cast<double>(gx0 + (std::int64_t{jx} << level)) * m_spacing;
            m_restZ[next] = z;
            m_vertexLevel[next] = static_cast<std::uint8_t>(level);
            const int distance = std::min(dz, std::min(ix, cells - ix));
            m_fade[next] = outermost ? 1.0F : fadeOfDistance[static_cast<std::size_t>(distance)];
            ++next;
        }
    }
    m_blocks.push_back(block);
    return static_cast<std::uint32_t>(block.firstVertex);
}

void ViewGrid::rebuild(const ViewGridParams& params, double wMax, double gravity) {
    // Validate everything before touching the grid, so a throw leaves it as it was.
    validateParams(params);
    const int cells = params.cellsPerLevel;
    const double spacing = params.spacing != 0.0 ? params.spacing : automaticSpacing(wMax, gravity);
    m_params = params;
    m_spacing = spacing;
    m_fadeBand = std::max(1, cells / 8);
    m_levels = params.levels + params.horizonLevels;
    const int levels = m_levels;
    const int half = cells / 2;
    const int row = cells + 1;
    snapLevels(params.viewX, m_spacing, cells, levels, m_fadeBand, m_originX);
    snapLevels(params.viewZ, m_spacing, cells, levels, m_fadeBand, m_originZ);

    // Vertex and triangle counts (docs/grid.md): a ring has (M+1)^2 - (M/2+1)^2 vertices and
    // 3 M^2 / 4 cells, 2 M of them along the seam with 3 triangles each.
    const std::size_t ringVertices = static_cast<std::size_t>(half) * (3 * half + 2);
    const std::size_t vertexTotal =
        static_cast<std::size_t>(row) * row + static_cast<std::size_t>(levels - 1) * ringVertices;
    const auto halfCells = static_cast<std::size_t>(half);
    const std::size_t ringTriangles = 6 * halfCells * halfCells + 4 * halfCells;
    const std::size_t triangleTotal = 2 * static_cast<std::size_t>(cells) * cells +
                                      static_cast<std::size_t>(levels - 1) * ringTriangles;
    m_restX.resize(vertexTotal);
    m_restZ.resize(vertexTotal);
    m_vertexLevel.resize(vertexTotal);
    m_fade.resize(vertexTotal);
    m_triangles.resize(3 * triangleTotal);
    m_blocks.clear();

    const std::vector<float> fadeOfDistance = fadeTable(half, m_fadeBand);
    std::vector<LevelLayout> layout(static_cast<std::size_t>(levels));
    std::size_t next = 0;
    layout[0].first[0] = addBlock(0, 0, 0, row, row, next, fadeOfDistance);
    for (int level = 1; level < levels; ++level) {
        LevelLayout& l = layout[static_cast<std::size_t>(level)];
        const auto li = static_cast<std::size_t>(level);
        l.cx = static_cast<int>(m_originX[li - 1] / 2 - m_originX[li]);
        l.cz = static_cast<int>(m_originZ[li - 1] / 2 - m_originZ[li]);
        l.first[0] = addBlock(level, 0, 0, row, l.cz, next, fadeOfDistance);
        l.first[1] = addBlock(level, 0, l.cz + half + 1, row, half - l.cz, next, fadeOfDistance);
        l.first[2] = addBlock(level, 0, l.cz, l.cx, half + 1, next, fadeOfDistance);
        l.first[3] =
            addBlock(level, l.cx + half + 1, l.cz, half - l.cx, half + 1, next, fadeOfDistance);
    }

    std::uint32_t* out = m_triangles.data();
    triangulateLevel0(cells, out);
    triangulateRings(layout, cells, levels, out);
    const int outer = levels - 1;
    m_minX = levelMinX(outer);
    m_minZ = levelMinZ(outer);
    m_maxX =
        static_cast<double>((m_originX.back() + cells) * (std::int64_t{1} << outer)) * m_spacing;
    m_maxZ =
        static_cast<double>((m_originZ.back() + cells) * (std::int64_t{1} << outer)) * m_spacing;
}

double ViewGrid::levelSpacing(int level) const {
    return std::ldexp(m_spacing, level);
}

double ViewGrid::levelMinX(int level) const {
    return static_cast<double>(m_originX.at(static_cast<std::size_t>(level)) *
                               (std::int64_t{1} << level)) *
           m_spacing;
}

double ViewGrid::levelMinZ(int level) const {
    return static_cast<double>(m_originZ.at(static_cast<std::size_t>(level)) *
                               (std::int64_t{1} << level)) *
           m_spacing;
}

double ViewGrid::levelSize(int level) const {
    return m_params.cellsPerLevel * levelSpacing(level);
}

int ViewGrid::levelsKept(double waveNumber) const {
    detail::requireNonNegative("waveNumber (rad/m)", waveNumber);
    // Kept at level i while the wavelength 2 pi / k is at least two spacings: k s_i <= pi. The
    // 1e-12 keeps a wave of exactly two spacings (the automatic spacing makes the shortest wave
    // exactly 2 s_2) on the kept side whatever the rounding of k.
    for (int level = 0; level < m_levels; ++level) {
        if (waveNumber * levelSpacing(level) > kPi * (1.0 + 1e-12)) {
            return level;
        }
    }
    return m_levels;
}

bool ViewGrid::isCurrentFor(double viewX, double viewZ) const {
    if (!std::isfinite(viewX) || !std::isfinite(viewZ) || std::abs(viewX) > kMaxView ||
        std::abs(viewZ) > kMaxView) {
        return false;
    }
    // Level by level as snapLevels does, without allocating (this runs every frame).
    const int cells = m_params.cellsPerLevel;
    std::int64_t x = snappedOrigin(viewX, m_spacing, cells);
    std::int64_t z = snappedOrigin(viewZ, m_spacing, cells);
    for (std::size_t i = 0;; ++i) {
        if (x != m_originX[i] || z != m_originZ[i]) {
            return false;
        }
        if (i + 1 == m_originX.size()) {
            return true;
        }
        const double s = std::ldexp(m_spacing, static_cast<int>(i + 1));
        x = snappedOrigin(viewX, s, cells, m_fadeBand, x);
        z = snappedOrigin(viewZ, s, cells, m_fadeBand, z);
    }
}

} // namespace seastate::core
