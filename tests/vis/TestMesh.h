// A small regular lattice mesh and filled evaluator buffers for vis tests that need no view grid.
#pragma once

#include <seastate/vis/datasets/SurfacePolyData.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace seastate::vis::test {

/// nx x nz vertices at spacing h (m), two triangles per cell, counter-clockwise seen from +y.
struct Lattice {
    std::vector<double> restX, restZ;
    std::vector<std::uint32_t> triangles;
};

inline Lattice makeLattice(int nx, int nz, double h) {
    Lattice mesh;
    for (int iz = 0; iz < nz; ++iz) {
        for (int ix = 0; ix < nx; ++ix) {
            mesh.restX.push_back(ix * h);
            mesh.restZ.push_back(iz * h);
        }
    }
    auto index = [nx](int ix, int iz) { return static_cast<std::uint32_t>(iz * nx + ix); };
    for (int iz = 0; iz + 1 < nz; ++iz) {
        for (int ix = 0; ix + 1 < nx; ++ix) {
            // (x, z) -> (x, z + h) -> (x + h, z) turns counter-clockwise seen from +y.
            mesh.triangles.insert(mesh.triangles.end(),
                                  {index(ix, iz), index(ix, iz + 1), index(ix + 1, iz)});
            mesh.triangles.insert(mesh.triangles.end(),
                                  {index(ix + 1, iz), index(ix, iz + 1), index(ix + 1, iz + 1)});
        }
    }
    return mesh;
}

/// Fills the requested buffers with smooth values that differ per vertex and per time t (s).
inline void fillOutput(const core::SurfaceOutput& out, const Lattice& mesh, double t) {
    for (std::size_t i = 0; i < mesh.restX.size(); ++i) {
        const double x = mesh.restX[i];
        const double z = mesh.restZ[i];
        out.dx[i] = static_cast<float>(0.3 * std::sin(0.2 * x + t));
        out.dy[i] = static_cast<float>(0.5 * std::cos(0.2 * x + 0.1 * z - t));
        out.dz[i] = static_cast<float>(-0.2 * std::sin(0.1 * z + t));
        if (out.nx != nullptr) {
            const double gx = 0.1 * std::sin(0.2 * x - t);
            const double gz = 0.05 * std::cos(0.1 * z);
            const double norm = std::sqrt(gx * gx + 1.0 + gz * gz);
            out.nx[i] = static_cast<float>(-gx / norm);
            out.ny[i] = static_cast<float>(1.0 / norm);
            out.nz[i] = static_cast<float>(-gz / norm);
        }
        if (out.jacobian != nullptr) {
            out.jacobian[i] = static_cast<float>(1.0 - 0.4 * std::cos(0.2 * x - t));
        }
    }
}

} // namespace seastate::vis::test
