// The viewer-centred multi-resolution grid (seed paper section 4): nested square levels around
// the viewpoint, level i with spacing d 2^i, each a ring around the finer one (a geometry clipmap).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace seastate::core {

/// Parameters of the view grid. Plain values; ViewGrid's constructor validates them.
struct ViewGridParams {
    int cellsPerLevel = 128; ///< M, cells along each side of a level; even, in [8, 4096]
    int levels = 3;          ///< L, in [1, 16]
    double spacing = 0.0;    ///< finest spacing d (m); 0 = automatic (see automaticSpacing)
    double viewX = 0.0;      ///< viewpoint x (m)
    double viewZ = 0.0;      ///< viewpoint z (m)
};

/// The default finest spacing for a sea whose highest simulated frequency is wMax (rad/s):
/// a documented fraction of the shortest simulated wavelength 2 pi g / wMax^2, clamped to a
/// documented range (m).
double automaticSpacing(double wMax, double gravity);

/// An axis-aligned regular lattice of grid vertices: vertex (ix, iz), 0 <= ix < nx, 0 <= iz < nz,
/// rests at (originX + ix spacing, originZ + iz spacing) and has index firstVertex + iz nx + ix in
/// the grid's vertex arrays. The blocks of a grid cover every vertex exactly once.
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
/// Immutable; rebuild (cheaply) when the viewpoint moves to another snapped position.
class ViewGrid {
public:
    /// Throws std::invalid_argument naming the parameter when one is out of range.
    ViewGrid(const ViewGridParams& params, double wMax, double gravity);

    const ViewGridParams& params() const { return m_params; }
    /// The finest spacing actually used (m).
    double spacing() const { return m_spacing; }
    /// Spacing of level i (m): spacing() * 2^i.
    double levelSpacing(int level) const;

    std::size_t vertexCount() const { return m_restX.size(); }
    std::size_t triangleCount() const { return m_triangles.size() / 3; }
    /// Rest positions of the vertices (m).
    const std::vector<double>& restX() const { return m_restX; }
    const std::vector<double>& restZ() const { return m_restZ; }
    /// Level of each vertex.
    const std::vector<std::uint8_t>& vertexLevel() const { return m_vertexLevel; }
    /// Fade weight in [0, 1] of each vertex for the components its level drops at the next coarser
    /// level (see SurfaceEvaluator): 1 inside a level, falling to 0 at its outer border.
    const std::vector<float>& fade() const { return m_fade; }
    /// Triangle vertex indices, three per triangle, counter-clockwise seen from above (+y).
    const std::vector<std::uint32_t>& triangles() const { return m_triangles; }
    /// The blocks covering all vertices, for separable evaluation.
    const std::vector<GridBlock>& blocks() const { return m_blocks; }

    /// Covered extent: the outermost level's square [minX, maxX] x [minZ, maxZ] (m).
    double minX() const { return m_minX; }
    double maxX() const { return m_maxX; }
    double minZ() const { return m_minZ; }
    double maxZ() const { return m_maxZ; }

private:
    ViewGridParams m_params;
    double m_spacing = 0.0;
    std::vector<double> m_restX, m_restZ;
    std::vector<std::uint8_t> m_vertexLevel;
    std::vector<float> m_fade;
    std::vector<std::uint32_t> m_triangles;
    std::vector<GridBlock> m_blocks;
    double m_minX = 0.0, m_maxX = 0.0, m_minZ = 0.0, m_maxZ = 0.0;
};

} // namespace seastate::core
