// The viewer-centred multi-resolution grid (seed paper section 4): nested square levels around
// the viewpoint, level i with spacing d 2^i, each a ring around the finer one (a geometry clipmap).
// Formulas (counts, extent, snapping, fade) are derived in docs/grid.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace seastate::core {

/// Parameters of the view grid. Plain values; ViewGrid's constructor validates them.
struct ViewGridParams {
    int cellsPerLevel = 128; ///< M, cells along each side of a level; even, in [8, 4096]
    int levels = 3;          ///< L, in [1, 16]; M and L together give at most 2^25 vertices
    double spacing =
        0.0;            ///< finest spacing d (m), in [1e-3, 1e4]; 0 = automatic (automaticSpacing)
    double viewX = 0.0; ///< viewpoint x (m), |viewX| <= 1e9
    double viewZ = 0.0; ///< viewpoint z (m), |viewZ| <= 1e9
    /// H extra outer levels, each twice as coarse as the one inside it, that carry the sea on to
    /// the horizon (a view's far field; an export has none), in [0, kMaxHorizonLevels], with
    /// L + H <= 16. The grid then has L + H levels: every formula below uses levelCount().
    int horizonLevels = 0;
};

/// At most this many horizon levels: 8 make a grid 256 times as wide as its L levels.
constexpr int kMaxHorizonLevels = 8;

/// Fraction of the shortest simulated wavelength used as the automatic finest spacing: 1/8 gives
/// the shortest wave 8 vertices per wavelength on level 0 (4 times the Nyquist limit of 2).
constexpr double kAutoSpacingFraction = 1.0 / 8.0;
/// Range the automatic spacing is clamped to (m): below 5 cm the finest level of a 128-cell grid
/// covers less than 6.4 m; above 10 m even a calm swell is drawn by a handful of vertices.
constexpr double kAutoSpacingMin = 0.05;
constexpr double kAutoSpacingMax = 10.0;

/// The default finest spacing d (m) for a sea whose highest simulated frequency is wMax (rad/s):
/// kAutoSpacingFraction times the shortest deep-water wavelength 2 pi g / wMax^2 (k = w^2 / g),
/// clamped to [kAutoSpacingMin, kAutoSpacingMax]. gravity in m/s^2.
/// Throws std::invalid_argument when wMax or gravity is not a finite number > 0.
double automaticSpacing(double wMax, double gravity);

/// An axis-aligned regular lattice of grid vertices: vertex (ix, iz), 0 <= ix < nx, 0 <= iz < nz,
/// rests at (originX + ix spacing, originZ + iz spacing) and has index firstVertex + iz nx + ix in
/// the grid's vertex arrays. The blocks of a grid cover every vertex exactly once, in order: block
/// b + 1 starts where block b ends. Level 0 is one (M+1) x (M+1) block; each ring is four blocks.
struct GridBlock {
    int level = 0;               ///< 0 = finest
    double originX = 0.0;        ///< (m)
    double originZ = 0.0;        ///< (m)
    double spacing = 0.0;        ///< (m), d 2^level
    int nx = 0;                  ///< vertices along x
    int nz = 0;                  ///< vertices along z
    std::size_t firstVertex = 0; ///< index of vertex (0, 0)
};

/// A built grid for one viewpoint: rest positions, triangles, blocks and per-vertex fade weights.
///
/// Geometry: level i (spacing s_i = d 2^i) is the square of M x M cells whose lower corner is
/// the multiple of 2 s_i nearest to view - (M/2) s_i; level 0 is that full square, level i >= 1
/// the square minus the (closed) square of level i - 1, which lies on level i's lattice and may sit
/// one cell of level i off-centre. Every vertex exists once; vertices on a seam belong to the finer
/// level. Coarse cells along a seam are split into 3 triangles that include the fine level's odd
/// border vertex, so the mesh has no cracks and no T-junctions.
///   vertices  V = (M+1)^2 + (L-1) (3 M^2 / 4 + M)
///   triangles T = 2 M^2 + (L-1) (3 M^2 / 2 + 2 M)
///   extent    the outermost square, side M d 2^(L-1)
/// Rest positions are exact multiples of d computed as (integer) * d, so a world point has
/// bit-identical coordinates in every grid that contains it: moving the viewpoint never moves a
/// rest point that stays in view (no swimming).
///
/// Anti-aliasing contract with the evaluator: a component of wave number k (wavelength 2 pi / k)
/// contributes at level i only if its wavelength is at least two spacings, k s_i <= pi (the
/// Nyquist limit of the level's lattice). A component that level i keeps and level i + 1 drops
/// (2 s_i <= wavelength < 2 s_(i+1)) is multiplied at level-i vertices by fade(). The fade is 1
/// inside a level and falls by a smoothstep over its outer fadeBandCells() cells to exactly 0 on
/// its outer border; the outermost level has fade 1 everywhere. Seam vertices belong to the finer
/// level, where the fade is 0, so each component's weight is continuous over the whole sea.
/// levelsKept() applies the rule.
///
/// Rebuild when isCurrentFor() says the viewpoint has moved to another snapped position; only
/// rebuild() changes a grid. Building 128 x 3 costs 0.2-0.4 ms when rebuild() reuses the arrays;
/// a fresh grid may also pay for first-touching ~2 MB of new pages (docs/grid.md).
class ViewGrid {
public:
    /// wMax (rad/s) and gravity (m/s^2) give the automatic spacing when params.spacing is 0 and
    /// are not used otherwise. Throws std::invalid_argument naming the parameter when one is out
    /// of range.
    ViewGrid(const ViewGridParams& params, double wMax, double gravity);

    /// Makes this grid equal to ViewGrid(params, wMax, gravity), reusing its arrays' storage (no
    /// allocation when M and L are unchanged). Throws like the constructor, leaving the grid as
    /// it was.
    void rebuild(const ViewGridParams& params, double wMax, double gravity);

    const ViewGridParams& params() const { return m_params; }
    /// Levels of the built grid: params().levels + params().horizonLevels.
    int levelCount() const { return m_levels; }
    /// Side (m) of the outermost of the params().levels detail levels: the grid's size without
    /// its horizon levels.
    double detailSize() const { return levelSize(m_params.levels - 1); }
    /// The finest spacing actually used (m).
    double spacing() const { return m_spacing; }
    /// Spacing of level i (m): spacing() * 2^i.
    double levelSpacing(int level) const;
    /// Lower corner (m) and side (m) of level i's full square (M levelSpacing(i)).
    double levelMinX(int level) const;
    double levelMinZ(int level) const;
    double levelSize(int level) const;

    /// Number of fine levels a component of wave number k (rad/m) contributes to: it contributes
    /// at levels 0 .. n-1 (k s_i <= pi, to 1e-12 relative so that a wave of exactly two spacings
    /// is kept whatever the rounding) and not at the coarser ones; when 0 < n < levels it is
    /// multiplied by fade() at level n-1. 0 means it is dropped everywhere.
    int levelsKept(double waveNumber) const;
    /// Width of the fade band, in cells of the level: max(1, floor(M / 8)). Proven to lie within
    /// each ring's own vertices (docs/grid.md).
    int fadeBandCells() const { return m_fadeBand; }

    /// Whether a grid built for the viewpoint (viewX, viewZ) (m) would equal this one (same snapped
    /// origins on every level); rebuild when it returns false. Allocation-free: call it every
    /// frame. False for a viewpoint the constructor would reject.
    bool isCurrentFor(double viewX, double viewZ) const;

    std::size_t vertexCount() const { return m_restX.size(); }
    std::size_t triangleCount() const { return m_triangles.size() / 3; }
    /// Rest positions of the vertices (m).
    const std::vector<double>& restX() const { return m_restX; }
    const std::vector<double>& restZ() const { return m_restZ; }
    /// Level of each vertex.
    const std::vector<std::uint8_t>& vertexLevel() const { return m_vertexLevel; }
    /// Fade weight in [0, 1] of each vertex for the components its level drops at the next coarser
    /// level (see the class comment): 1 inside a level, falling to 0 at its outer border.
    const std::vector<float>& fade() const { return m_fade; }
    /// Triangle vertex indices, three per triangle, counter-clockwise seen from above (+y):
    /// (b - a) x (c - a) has a positive y component.
    const std::vector<std::uint32_t>& triangles() const { return m_triangles; }
    /// The blocks covering all vertices, for separable evaluation.
    const std::vector<GridBlock>& blocks() const { return m_blocks; }

    /// Covered extent: the outermost level's square [minX, maxX] x [minZ, maxZ] (m).
    double minX() const { return m_minX; }
    double maxX() const { return m_maxX; }
    double minZ() const { return m_minZ; }
    double maxZ() const { return m_maxZ; }

private:
    std::uint32_t addBlock(int level, int ix0, int iz0, int nx, int nz, std::size_t& next,
                           const std::vector<float>& fadeOfDistance);

    ViewGridParams m_params;
    double m_spacing = 0.0;
    int m_fadeBand = 1;
    int m_levels = 1;
    // Lower corner of each level in units of that level's spacing (always even).
    std::vector<std::int64_t> m_originX, m_originZ;
    std::vector<double> m_restX, m_restZ;
    std::vector<std::uint8_t> m_vertexLevel;
    std::vector<float> m_fade;
    std::vector<std::uint32_t> m_triangles;
    std::vector<GridBlock> m_blocks;
    double m_minX = 0.0, m_maxX = 0.0, m_minZ = 0.0, m_maxZ = 0.0;
};

} // namespace seastate::core
