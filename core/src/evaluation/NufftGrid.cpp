// The grid's NUFFT path (NufftGrid.h): per level, the fields of seed paper eq. 5 as type-1
// non-uniform FFTs of the components, two real fields per complex transform.
#include "evaluation/NufftGrid.h"

#include "evaluation/NufftSpread.h"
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
// a source at xi and its mirror at -xi (one kernel evaluation for both). An odd field count's
// last field is the real part of sum_c q1 e^{i xi . n} alone: no mirror, half the spreading.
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
    const int mirrored = m_set.count / 2; // the planes that hold two fields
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
            if (p < mirrored) { // (q1 + i q2) / 2 and (conj q1 + i conj q2) / 2
                m_plus[p] = {0.5 * (re[0] - im[1]), 0.5 * (im[0] + re[1])};
                m_minus[p] = {0.5 * (re[0] + im[1]), 0.5 * (re[1] - im[0])};
            } else { // q1 alone
                m_plus[p] = {re[0], im[0]};
            }
        }
        fft.spreadPair(prep.kx()[c] * s, prep.kz()[c] * s, m_plus.data(), m_minus.data(), mirrored);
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
    // Slot k is the real (even k) or imaginary part of plane k / 2: double k / 2 * 2 + k % 2 of
    // a cell read as doubles.
    const auto* keep = reinterpret_cast<const double*>(m_keep->values());
    const auto* faded = m_hasFade ? reinterpret_cast<const double*>(m_fade->values()) : nullptr;
    const int count = m_set.count;
    double f[kFieldCount] = {};
    for (int iz = 0; iz < g.nz; ++iz) {
        const std::size_t row = g.firstVertex + static_cast<std::size_t>(iz) * g.nx;
        const std::size_t first = 2 * (static_cast<std::size_t>(oz + iz) * modes + ox) * planes;
        for (int ix = 0; ix < g.nx; ++ix) {
            const std::size_t v = row + ix;
            const double* a = keep + first + static_cast<std::size_t>(2 * planes) * ix;
            if (faded == nullptr) {
                for (int slot = 0; slot < count; ++slot) {
                    f[m_set.ids[slot]] = a[slot];
                }
            } else {
                const double* b = faded + first + static_cast<std::size_t>(2 * planes) * ix;
                const double weight = fade[v];
                for (int slot = 0; slot < count; ++slot) {
                    f[m_set.ids[slot]] = a[slot] + weight * b[slot];
                }
            }
            writeOutputs(f, v, fields, out);
        }
    }
}

// Cost model. Constants from bench_evaluate's denseSea cases on the reference machine (2-core AMD
// EPYC Zen 5, default x86-64-v3 build with the run-time AVX-512 product kernel, one thread;
// docs/evaluator.md, "The NUFFT path"):
//  - direct: 1.3-1.4e-11 s per component-vertex-field for K = 336 to 2688 on 128 and 256 cells
//    (displacement and all fields alike), 1.9-2.5e-11 at K = 21 504 as the tables outgrow the
//    caches (the 1 + K / 40000 factor);
//  - NUFFT, one level's transform timed alone with 21 504 sources and 2 planes: spreading 90,
//    124, 129 and 151 ns a source for w = 8, 9, 10 and 11 (the x taps padded to the unrolled
//    width: 8, 10, 10, 12), 4.65e-9 s per tap per dimension (kernel fit, indices) plus 4.1e-10 s
//    per tap^2 and plane; the FFT (FFTW_NO_BUFFERING, 2 planes) 0.26, 0.39, 0.66 ms for 180^2,
//    240^2, 300^2 and 1.0-1.2, 2.5, 3.7-4.0 ms for 360^2-400^2, 450^2-512^2,
//    576^2-640^2: 2.1-2.6e-10 s per cell, log2(cells) and plane up to 300^2, 2.1-3.5e-10 above as
//    the planes outgrow the caches (the 1 + cells / 4e5 factor, which errs high there rather than
//    low);
//  - writing a vertex from the lattice (normals normalised): 8e-9 s.
namespace {
constexpr double kDirectPerTerm = 1.3e-11;
constexpr double kDirectCacheComponents = 40000.0;
constexpr double kSpreadPerComponentTap = 4.65e-9;
constexpr double kSpreadPerTapPlane = 4.1e-10;
constexpr double kFftPerCellLog = 2.0e-10;
constexpr double kFftCacheCells = 4e5;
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
    return components * (kSpreadPerComponentTap * width +
                         kSpreadPerTapPlane * width * spread::unrolledWidth(width) * planes) +
           transforms * planes * kFftPerCellLog * (1.0 + cells / kFftCacheCells) * cells *
               std::log2(cells) +
           kWritePerVertex * static_cast<double>(vertices);
}

NufftSettings cheaperSettings(int components, int modes, std::size_t vertices, int fieldCount,
                              bool fades, double relativeTolerance, const NufftSettings* previous) {
    NufftSettings best{relativeTolerance, 2.0};
    double bestCost = std::numeric_limits<double>::infinity();
    const auto [lowest, highest] = nufftGridRange(modes);
    for (int grid = lowest; grid <= highest; grid += 2) {
        if (!nufftFastSize(grid)) {
            continue;
        }
        const NufftSettings s{relativeTolerance, static_cast<double>(grid) / modes};
        const double cost = nufftCost(components, modes, vertices, fieldCount, fades, s);
        if (cost < bestCost) {
            best = s;
            bestCost = cost;
        }
    }
    // Hysteresis: a new shape costs an FFTW plan (0.3-0.4 s with FFTW_MEASURE), so the level keeps
    // its oversampling while that stays within kKeepShape of the best, and a component count
    // drifting across a boundary between two candidates does not re-plan.
    if (previous != nullptr && previous->relativeTolerance == relativeTolerance &&
        previous->sigma >= kNufftMinSigma && previous->sigma <= kNufftMaxSigma &&
        nufftCost(components, modes, vertices, fieldCount, fades, *previous) <=
            kKeepShape * bestCost) {
        return *previous;
    }
    return best;
}

} // namespace seastate::core::detail
