// The grid's NUFFT path (NufftGrid.h): per level, the fields of seed paper eq. 5 as type-1
// non-uniform FFTs of the components, two real fields per complex transform.
#include "NufftGrid.h"

#include "Sincos.h"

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

void NufftLevel::evaluate(const PreparedComponents& prep, const LevelLattice& lattice, int kAll,
                          int kKeep, const FieldSet& set, const NufftSettings& settings) {
    m_lattice = lattice;
    m_set = set;
    m_hasFade = kAll > kKeep;
    const int planes = (set.count + 1) / 2;
    const int width = nufftWidth(settings.relativeTolerance, settings.sigma);
    const auto fits = [&](const std::unique_ptr<NonUniformFft2d>& fft) {
        return fft && fft->modes() == lattice.modes && fft->planes() == planes &&
               fft->width() == width;
    };
    if (!fits(m_keep)) {
        m_keep = std::make_unique<NonUniformFft2d>(lattice.modes, planes, width, settings.sigma);
    }
    if (m_hasFade && !fits(m_fade)) {
        m_fade = std::make_unique<NonUniformFft2d>(lattice.modes, planes, width, settings.sigma);
    }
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
    const double* weights = prep.weight().data();
    fft.clear();
    for (int c = first; c < last; ++c) {
        const double psi =
            reduceTwoPi(productModTwoPi(prep.kx()[c], m_lattice.centreX) +
                        productModTwoPi(prep.kz()[c], m_lattice.centreZ) + prep.phaseAtT()[c]);
        double sinPsi = 0.0, cosPsi = 0.0;
        sincos(psi, sinPsi, cosPsi);
        const std::complex<double> e(cosPsi, sinPsi);
        for (int p = 0; p < planes; ++p) {
            std::complex<double> q[2];
            for (int h = 0; h < 2; ++h) {
                const int slot = 2 * p + h;
                if (slot >= m_set.count) {
                    q[h] = 0.0;
                    continue;
                }
                const int id = m_set.ids[slot];
                const double w = weights[static_cast<std::size_t>(id) * n + c];
                q[h] = kSineField[id] ? std::complex<double>(0.0, -w) * e : w * e;
            }
            const std::complex<double> i(0.0, 1.0);
            m_plus[p] = 0.5 * (q[0] + i * q[1]);
            m_minus[p] = 0.5 * (std::conj(q[0]) + i * std::conj(q[1]));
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

// Cost model, measured with bench_evaluate on the reference machine (2-core AMD EPYC Zen 5,
// default x86-64-v3 build, one thread, shared with other builds): see docs/evaluator.md.
namespace {
// Direct sum: seconds per component-vertex-field (2 flops at ~70 % of one core's AVX2 FMA peak).
constexpr double kDirectPerTerm = 1.0 / 50e9;
// NUFFT: seconds per kernel tap per complex plane (a source and its mirror), per FFT
// cell-plane per log2(cells), and per lattice vertex-plane for deconvolution and writing.
constexpr double kSpreadPerTap = 1.0e-9;
constexpr double kFftPerCellLog = 0.6e-9;
constexpr double kOutputPerVertex = 5e-9;
} // namespace

double directCost(int components, std::size_t vertices, int fieldCount, int threads) {
    return kDirectPerTerm * components * static_cast<double>(vertices) * fieldCount /
           std::max(1, threads);
}

double nufftCost(int components, int modes, int fieldCount, bool fades,
                 const NufftSettings& settings) {
    const int width = nufftWidth(settings.relativeTolerance, settings.sigma);
    const int grid = nufftGridSize(modes, settings.sigma, width);
    const int planes = (fieldCount + 1) / 2;
    const double cells = static_cast<double>(grid) * grid;
    const int transforms = fades ? 2 : 1;
    return kSpreadPerTap * components * width * width * planes +
           transforms * planes *
               (kFftPerCellLog * cells * std::log2(cells) +
                kOutputPerVertex * static_cast<double>(modes) * modes);
}

} // namespace seastate::core::detail
