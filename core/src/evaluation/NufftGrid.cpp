// The grid's NUFFT path (NufftGrid.h): per level, the fields of seed paper eq. 5 as type-1
// non-uniform FFTs of the components, two real fields per complex transform.
#include "evaluation/NufftGrid.h"

#include "evaluation/Sincos.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace seastate::core::detail {

LevelLattice latticeOf(const std::vector<GridBlock>& blocks, int level) {
    LevelLattice lattice;
    double minX = std::numeric_limits<double>::infinity(), minZ = minX;
    double maxX = -minX, maxZ = -minX;
    for (const GridBlock& g : blocks) {
        if (g.level != level || g.nx == 0 || g.nz == 0) {
            continue;
        }
        lattice.spacing = g.spacing;
        minX = std::min(minX, g.originX);
        minZ = std::min(minZ, g.originZ);
        maxX = std::max(maxX, g.originX + (g.nx - 1) * g.spacing);
        maxZ = std::max(maxZ, g.originZ + (g.nz - 1) * g.spacing);
    }
    if (lattice.spacing == 0.0) {
        return lattice;
    }
    const auto extent = [&](double lo, double hi) {
        return static_cast<int>(std::lround((hi - lo) / lattice.spacing)) + 1;
    };
    int modes = std::max(extent(minX, maxX), extent(minZ, maxZ));
    modes += 1 - modes % 2; // centred modes: an odd count
    lattice.modes = modes;
    lattice.minX = minX;
    lattice.minZ = minZ;
    lattice.centreX = minX + 0.5 * (modes - 1) * lattice.spacing;
    lattice.centreZ = minZ + 0.5 * (modes - 1) * lattice.spacing;
    return lattice;
}

// A cached transform of this shape for role 0 (A) or 1 (B), made if there is none. Every shape
// the level has used is kept (at most kMaxShapes, the oldest replaced): a sea whose component
// count wanders about the cost model's switch between the oversamplings, or a request switching
// between field sets, must not re-plan FFTW (0.4-0.8 s with FFTW_MEASURE) on every switch.
NonUniformFft2d& NufftLevel::transformFor(int modes, int planes, int width, double sigma,
                                          int role) {
    const int grid = nufftGridSize(modes, sigma, width);
    for (Shape& shape : m_shapes) {
        const NonUniformFft2d& f = *shape.fft;
        if (shape.role == role && f.modes() == modes && f.planes() == planes &&
            f.width() == width && f.gridSize() == grid) {
            return *shape.fft;
        }
    }
    if (m_shapes.size() >= kMaxShapes) {
        m_shapes.erase(m_shapes.begin());
    }
    m_shapes.push_back({role, std::make_unique<NonUniformFft2d>(modes, planes, width, sigma)});
    return *m_shapes.back().fft;
}

void NufftLevel::evaluate(const PreparedComponents& prep, const LevelLattice& lattice, int kAll,
                          int kKeep, const FieldSet& set, const NufftSettings& settings) {
    m_lattice = lattice;
    m_set = set;
    m_hasFade = kAll > kKeep;
    const int planes = (set.count + 1) / 2;
    const int width = nufftWidth(settings.relativeTolerance, settings.sigma);
    m_keep = &transformFor(lattice.modes, planes, width, settings.sigma, 0);
    m_fade = m_hasFade ? &transformFor(lattice.modes, planes, width, settings.sigma, 1) : nullptr;
    m_plus.resize(static_cast<std::size_t>(planes));
    m_minus.resize(static_cast<std::size_t>(planes));
    run(prep, 0, kKeep, *m_keep);
    if (m_hasFade) {
        run(prep, kKeep, kAll, *m_fade);
    }
}

// Field f is Re(sum_c q_c e^{i xi_c . n}) with xi = k s and, for the phase psi = k . centre +
// phi - w t, q = w e^{i psi} (cosine type) or -i w e^{i psi} (sine type). Two real fields F1, F2
// pack into one complex sum: Re(Z) = (Z + conj Z) / 2 gives
//   F1 + i F2 = sum_c (q1 + i q2)/2 e^{i xi . n} + (conj q1 + i conj q2)/2 e^{-i xi . n},
// a source at xi and its mirror at -xi (one kernel evaluation for both).
void NufftLevel::run(const PreparedComponents& prep, int first, int last, NonUniformFft2d& fft) {
    const std::size_t n = prep.size();
    const double s = m_lattice.spacing;
    const int planes = fft.planes();
    const auto count = static_cast<std::size_t>(last - first);
    // The phases of all components first (double, reduced), then their sines and cosines four at
    // a time (sincosArray), then the coefficients and the spreading.
    m_psi.resize(count);
    m_sinPsi.resize(count);
    m_cosPsi.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t c = first + i;
        m_psi[i] =
            reduceTwoPi(productModTwoPi(prep.kx()[c], m_lattice.centreX) +
                        productModTwoPi(prep.kz()[c], m_lattice.centreZ) + prep.phaseAtT()[c]);
    }
    sincosArray(m_psi.data(), count, m_sinPsi.data(), m_cosPsi.data());
    // Per slot (two per plane): the field's weights and type; a missing second field is 0.
    const double* weight[2 * kFieldCount] = {};
    bool sine[2 * kFieldCount] = {};
    for (int slot = 0; slot < 2 * planes; ++slot) {
        if (slot < m_set.count) {
            const int id = m_set.ids[slot];
            weight[slot] = prep.weight().data() + static_cast<std::size_t>(id) * n;
            sine[slot] = kSineField[id];
        }
    }
    fft.clear();
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t c = first + i;
        const double cosPsi = m_cosPsi[i], sinPsi = m_sinPsi[i];
        for (int p = 0; p < planes; ++p) {
            // q = w e^{i psi} (cosine type) or -i w e^{i psi} = w (sin psi - i cos psi) (sine).
            double re[2] = {}, im[2] = {};
            for (int h = 0; h < 2; ++h) {
                const int slot = 2 * p + h;
                if (weight[slot] == nullptr) {
                    continue;
                }
                const double w = weight[slot][c];
                re[h] = sine[slot] ? w * sinPsi : w * cosPsi;
                im[h] = sine[slot] ? -w * cosPsi : w * sinPsi;
            }
            // (q1 + i q2) / 2 and (conj q1 + i conj q2) / 2.
            m_plus[p] = {0.5 * (re[0] - im[1]), 0.5 * (im[0] + re[1])};
            m_minus[p] = {0.5 * (re[0] + im[1]), 0.5 * (re[1] - im[0])};
        }
        fft.spreadPair(prep.kx()[c] * s, prep.kz()[c] * s, m_plus.data(), m_minus.data());
    }
    fft.transform();
}

void NufftLevel::writeBlock(const GridBlock& g, const float* fade, unsigned fields,
                            const SurfaceOutput& out) const {
    const double s = m_lattice.spacing;
    const int ox = static_cast<int>(std::lround((g.originX - m_lattice.minX) / s));
    const int oz = static_cast<int>(std::lround((g.originZ - m_lattice.minZ) / s));
    const int modes = m_lattice.modes;
    const int planes = m_keep->planes();
    const std::complex<double>* keep = m_keep->values();
    const std::complex<double>* faded = m_hasFade ? m_fade->values() : nullptr;
    double f[kFieldCount] = {};
    for (int iz = 0; iz < g.nz; ++iz) {
        for (int ix = 0; ix < g.nx; ++ix) {
            const std::size_t v = g.firstVertex + static_cast<std::size_t>(iz) * g.nx + ix;
            const std::size_t cell =
                (static_cast<std::size_t>(oz + iz) * modes + (ox + ix)) * planes;
            const double weight = faded != nullptr ? fade[v] : 0.0;
            for (int slot = 0; slot < m_set.count; ++slot) {
                const std::complex<double> a = keep[cell + slot / 2];
                double value = slot % 2 == 0 ? a.real() : a.imag();
                if (faded != nullptr) {
                    const std::complex<double> b = faded[cell + slot / 2];
                    value += weight * (slot % 2 == 0 ? b.real() : b.imag());
                }
                f[m_set.ids[slot]] = value;
            }
            writeOutputs(f, v, fields, out);
        }
    }
}

// Cost model. Constants from bench_evaluate's denseSea cases on the reference machine (2-core AMD
// EPYC Zen 5, default x86-64-v3 build with the run-time AVX-512 product kernel, one thread,
// other builds running; docs/evaluator.md, "The NUFFT path"):
//  - direct: 1.44 ms for K = 336 and 8 fields on 41 473 vertices (1.3e-11 s per
//    component-vertex-field), rising to 2.5-3.7e-11 at K = 2688 as the tables outgrow the caches
//    (the 1 + K / 3000 factor);
//  - NUFFT (sigma 2, 8 taps), one level of the default grid timed alone: 0.74 / 1.34 ms at K = 336
//    for 2 / 4 planes (about 0.34 ms per plane of 270^2 cells: 3.1e-10 s per cell and log2(cells),
//    with the grid's zeroing and the deconvolution), 3.2 / 4.8 ms at K = 21 504: per component
//    9e-9 s per tap per dimension (kernel fit, phases, indices) plus 3.5e-10 s per tap^2 and
//    plane; at sigma = 1.25 (13 taps) the same constants give 0.33 / 5.3 ms against 0.38 / 6.0;
//  - writing a vertex from the lattice (normals normalised): 8e-9 s.
namespace {
constexpr double kDirectPerTerm = 1.3e-11;
constexpr double kDirectCacheComponents = 3000.0;
constexpr double kSpreadPerComponentTap = 9e-9;
constexpr double kSpreadPerTapPlane = 3.5e-10;
constexpr double kFftPerCellLog = 3.1e-10;
constexpr double kWritePerVertex = 8e-9;
} // namespace

double directCost(int components, std::size_t vertices, int fieldCount, int threads) {
    return kDirectPerTerm * (1.0 + components / kDirectCacheComponents) * components *
           static_cast<double>(vertices) * fieldCount / std::max(1, threads);
}

double nufftCost(int components, int modes, std::size_t vertices, int fieldCount, bool fades,
                 const NufftSettings& settings) {
    const int width = nufftWidth(settings.relativeTolerance, settings.sigma);
    const int grid = nufftGridSize(modes, settings.sigma, width);
    const int planes = (fieldCount + 1) / 2;
    const double cells = static_cast<double>(grid) * grid;
    const int transforms = fades ? 2 : 1;
    return components *
               (kSpreadPerComponentTap * width + kSpreadPerTapPlane * width * width * planes) +
           transforms * planes * kFftPerCellLog * cells * std::log2(cells) +
           kWritePerVertex * static_cast<double>(vertices);
}

NufftSettings cheaperSettings(int components, int modes, std::size_t vertices, int fieldCount,
                              bool fades, double relativeTolerance) {
    NufftSettings best{relativeTolerance, kNufftSigmas[0]};
    double bestCost = nufftCost(components, modes, vertices, fieldCount, fades, best);
    for (const double sigma : kNufftSigmas) {
        const NufftSettings s{relativeTolerance, sigma};
        const double cost = nufftCost(components, modes, vertices, fieldCount, fades, s);
        if (cost < bestCost) {
            best = s;
            bestCost = cost;
        }
    }
    return best;
}

} // namespace seastate::core::detail
