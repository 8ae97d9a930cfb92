// Nested square levels described as GridBlocks, with rest positions and a linear fade band, built
// by hand so the evaluator can be tested on the default grid's shape independently of ViewGrid.
#pragma once

#include <seastate/core/ViewGrid.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace seastate::test {

/// Level i: (M + 1)^2 vertices of spacing d 2^i; levels i >= 1 leave out the square of level
/// i - 1, which covers their cells [M/4, 3M/4] (its border vertices are the seam, owned by the
/// finer level). The fade falls linearly from 1 to 0 over the outer M/8 cells of every level.
struct NestedBlocks {
    std::vector<core::GridBlock> blocks;
    std::vector<double> spacings, restX, restZ;
    std::vector<float> fade;
    std::vector<std::uint8_t> level;
    std::vector<std::size_t> seam; ///< vertices on a level's outer border or inner edge

    NestedBlocks(int m, int levels, double d, double viewX, double viewZ) {
        for (int i = 0; i < levels; ++i) {
            spacings.push_back(d * std::ldexp(1.0, i));
        }
        // Outermost level centred on the viewpoint snapped to twice its spacing; inner levels
        // sit at its cells [M/4, 3M/4].
        const double outer = spacings.back();
        double x0 = std::round(viewX / (2 * outer)) * 2 * outer - m / 2 * outer;
        double z0 = std::round(viewZ / (2 * outer)) * 2 * outer - m / 2 * outer;
        std::vector<double> originX(levels), originZ(levels);
        for (int i = levels - 1; i >= 0; --i) {
            originX[i] = x0;
            originZ[i] = z0;
            x0 += m / 4 * spacings[i];
            z0 += m / 4 * spacings[i];
        }
        for (int i = 0; i < levels; ++i) {
            const double s = spacings[i];
            const auto add = [&](int ix0, int iz0, int nx, int nz) {
                core::GridBlock b;
                b.level = i;
                b.originX = originX[i] + ix0 * s;
                b.originZ = originZ[i] + iz0 * s;
                b.spacing = s;
                b.nx = nx;
                b.nz = nz;
                b.firstVertex = restX.size();
                blocks.push_back(b);
                for (int iz = 0; iz < nz; ++iz) {
                    for (int ix = 0; ix < nx; ++ix) {
                        const int gx = ix0 + ix, gz = iz0 + iz;
                        restX.push_back(originX[i] + gx * s);
                        restZ.push_back(originZ[i] + gz * s);
                        level.push_back(static_cast<std::uint8_t>(i));
                        const int border = std::min({gx, gz, m - gx, m - gz});
                        fade.push_back(std::clamp(
                            static_cast<float>(border) / static_cast<float>(m / 8), 0.0F, 1.0F));
                        const bool innerEdge = i > 0 && (gx == m / 4 - 1 || gx == 3 * m / 4 + 1 ||
                                                         gz == m / 4 - 1 || gz == 3 * m / 4 + 1);
                        if (border == 0 || innerEdge) {
                            seam.push_back(restX.size() - 1);
                        }
                    }
                }
            };
            if (i == 0) {
                add(0, 0, m + 1, m + 1);
            } else {
                const int a = m / 4, b = 3 * m / 4;
                add(0, 0, m + 1, a);             // below the hole
                add(0, b + 1, m + 1, m - b);     // above
                add(0, a, a, b - a + 1);         // left
                add(b + 1, a, m - b, b - a + 1); // right
            }
        }
    }
};

} // namespace seastate::test
