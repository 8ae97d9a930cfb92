// The type-1 non-uniform FFT of NonUniformFft.h: exponential-of-semicircle spreading, FFTW
// (double precision), deconvolution by the kernel's numerically integrated Fourier transform.
#include "evaluation/NonUniformFft.h"

#include "evaluation/Sincos.h"

#include <seastate/core/common/Angles.h>
#include <seastate/core/spectra/Quadrature.h>

#include <algorithm>
#include <cmath>
#include <fftw3.h>
#include <mutex>
#include <stdexcept>
#include <string>

namespace seastate::core::detail {

namespace {

constexpr int kMaxTaps = 16;

// Degree of the Chebyshev fit of each tap's weight over the fractional offset [0, 1): the
// weights are entire but for the e^-beta-small sqrt edge, so w + 6 terms reach 1e-12
// (NonUniformFft.KernelTapsMatchTheKernel measures it).
int chebDegree(int width) {
    return width + 6;
}

// FFTW's planner keeps global state and is not thread-safe (FFTW manual 5.4, "Thread safety");
// fftw_execute on distinct plans is. Every plan creation and destruction in SeaState takes this.
std::mutex& plannerMutex() {
    static std::mutex mutex;
    return mutex;
}

bool smooth235(int n) {
    for (const int p : {2, 3, 5}) {
        while (n % p == 0) {
            n /= p;
        }
    }
    return n == 1;
}

} // namespace

int nufftWidth(double tolerance, double sigma) {
    if (!(tolerance > 0.0 && tolerance < 1.0)) {
        throw std::invalid_argument("NUFFT tolerance must be in (0, 1)");
    }
    if (!(sigma >= 1.25 && sigma <= 2.0)) {
        throw std::invalid_argument("NUFFT oversampling must be in [1.25, 2]");
    }
    // Barnett et al. 2019 eq. 3.4: error ~ exp(-pi w sqrt(1 - 1/sigma)). At sigma = 2 that is
    // about one decade per tap, and the measured rule is 10^-(w-1): w = decades + 1. Other sigma
    // scale the taps by the ratio of the rates.
    const double decades = -std::log10(tolerance);
    const double rate = std::sqrt(0.5) / std::sqrt(1.0 - 1.0 / sigma);
    const int w = static_cast<int>(std::ceil(decades * rate - 1e-9)) + 1;
    return std::clamp(w, 2, 16);
}

int nufftGridSize(int modes, double sigma, int width) {
    int n = std::max(static_cast<int>(std::ceil(sigma * modes)), 2 * width);
    n += n % 2;
    while (!smooth235(n)) {
        n += 2;
    }
    return n;
}

NonUniformFft2d::NonUniformFft2d(int modes, int planes, int width, double sigma)
    : m_modes(modes), m_planes(planes), m_width(width) {
    if (modes <= 0 || modes % 2 == 0) {
        throw std::invalid_argument("NUFFT modes must be odd and > 0 (got " +
                                    std::to_string(modes) + ")");
    }
    if (planes < 1 || planes > 16) {
        throw std::invalid_argument("NUFFT planes must be in [1, 16]");
    }
    if (width < 2 || width > 16) {
        throw std::invalid_argument("NUFFT width must be in [2, 16]");
    }
    m_grid = nufftGridSize(modes, sigma, width);
    // beta = 2.30 w at sigma = 2 (Barnett et al. 2019, section 3.1: beta = gamma pi (1 - 1/(2
    // sigma)) w with gamma ~ 0.98 gives 2.30 w at sigma = 2 and 1.85 w at sigma = 1.25).
    const double actualSigma = static_cast<double>(m_grid) / modes;
    m_beta = 0.97 * kPi * (1.0 - 0.5 / actualSigma) * width;

    // Chebyshev coefficients of each tap's weight over the fractional offset f in [0, 1]:
    // tap j sits at z = (f + j - w/2) / (w/2).
    const int degree = chebDegree(width);
    const int nodes = degree + 1;
    m_cheb.assign(static_cast<std::size_t>(nodes) * width, 0.0);
    const double half = 0.5 * width;
    for (int j = 0; j < width; ++j) {
        for (int m = 0; m < nodes; ++m) {
            const double angle = kPi * (m + 0.5) / nodes;
            const double f = 0.5 * (std::cos(angle) + 1.0);
            const double g = kernel((f + j - half) / half);
            for (int d = 0; d < nodes; ++d) {
                m_cheb[static_cast<std::size_t>(d) * width + j] +=
                    2.0 / nodes * g * std::cos(d * angle);
            }
        }
        m_cheb[j] *= 0.5;
    }
    // The same polynomials in monomial form for Horner's rule (T_d by T_{d+1} = 2 x T_d - T_{d-1};
    // the coefficients stay below 2^degree, so the conversion loses under 1e-12).
    m_poly.assign(static_cast<std::size_t>(nodes) * kMaxTaps, 0.0);
    std::vector<double> tPrev(static_cast<std::size_t>(nodes), 0.0), tCur(tPrev), tNext(tPrev);
    tPrev[0] = 1.0; // T_0
    tCur[1] = 1.0;  // T_1
    for (int d = 0; d < nodes; ++d) {
        const std::vector<double>& t = d == 0 ? tPrev : tCur;
        for (int e = 0; e <= d; ++e) {
            for (int j = 0; j < width; ++j) {
                m_poly[static_cast<std::size_t>(e) * kMaxTaps + j] +=
                    m_cheb[static_cast<std::size_t>(d) * width + j] * t[e];
            }
        }
        if (d >= 1) {
            for (int e = 0; e < nodes; ++e) {
                tNext[e] = (e > 0 ? 2.0 * tCur[e - 1] : 0.0) - tPrev[e];
            }
            tPrev.swap(tCur);
            tCur.swap(tNext);
        }
    }

    // Deconvolution (Barnett et al. 2019, eq. 1.10-1.12): spreading phi((xi - l h) / alpha),
    // alpha = w h / 2, h = 2 pi / grid, then sum_l b_l e^{i n l h} = (1/h) e^{i n xi} psi(n) per
    // dimension, psi(n) = alpha int_{-1}^{1} phi(z) cos(n alpha z) dz. The output is scaled by
    // h / psi(n) per dimension.
    const double h = 2.0 * kPi / m_grid;
    const double alpha = half * h;
    const int halfModes = (modes - 1) / 2;
    m_deconvolve.resize(static_cast<std::size_t>(halfModes) + 1);
    for (int n = 0; n <= halfModes; ++n) {
        const double psi =
            alpha * integrate([&](double z) { return kernel(z) * std::cos(n * alpha * z); }, -1.0,
                              1.0, 1e-13);
        m_deconvolve[n] = h / psi;
    }

    const std::size_t cells = static_cast<std::size_t>(m_grid) * m_grid * m_planes;
    m_out.assign(static_cast<std::size_t>(modes) * modes * planes, {});
    const std::lock_guard<std::mutex> lock(plannerMutex());
    m_data = reinterpret_cast<std::complex<double>*>(fftw_malloc(sizeof(fftw_complex) * cells));
    if (m_data == nullptr) {
        throw std::runtime_error("NUFFT: fftw_malloc failed");
    }
    const int n[2] = {m_grid, m_grid};
    auto* data = reinterpret_cast<fftw_complex*>(m_data);
    // FFTW_MEASURE: the transforms run 1.5-1.8 times faster than with FFTW_ESTIMATE (270^2 x 2
    // planes: 0.66 against 1.15 ms; 162^2 x 4: 0.50 against 0.75 ms), for 0.4-0.8 s of planning
    // once per shape instead of 10-50 ms (measured on the reference machine under load).
    m_plan = fftw_plan_many_dft(2, n, m_planes, data, nullptr, m_planes, 1, data, nullptr, m_planes,
                                1, FFTW_BACKWARD, FFTW_MEASURE);
    if (m_plan == nullptr) {
        fftw_free(m_data);
        throw std::runtime_error("NUFFT: FFTW could not plan a " + std::to_string(m_grid) +
                                 "^2 transform");
    }
    std::fill(m_data, m_data + cells, std::complex<double>());
}

NonUniformFft2d::~NonUniformFft2d() {
    const std::lock_guard<std::mutex> lock(plannerMutex());
    if (m_plan != nullptr) {
        fftw_destroy_plan(static_cast<fftw_plan>(m_plan));
    }
    fftw_free(m_data);
}

double NonUniformFft2d::kernel(double z) const {
    if (std::abs(z) > 1.0) {
        return 0.0;
    }
    return std::exp(m_beta * (std::sqrt(1.0 - z * z) - 1.0));
}

// The w tap weights at fractional offset frac in [0, 1) by Horner's rule in x = 2 frac - 1, taps
// inner so that the loop vectorises.
void NonUniformFft2d::kernelTaps(double frac, double* taps) const {
    // All 16 lanes (the unused ones have zero coefficients): a fixed trip count vectorises.
    const int degree = chebDegree(m_width);
    const double x = 2.0 * frac - 1.0;
    const double* top = m_poly.data() + static_cast<std::size_t>(degree) * kMaxTaps;
    alignas(32) double acc[kMaxTaps];
#ifdef SEASTATE_HAVE_AVX2
    // Four independent Horner chains of four lanes (GCC leaves the loop below scalar).
    const __m256d vx = _mm256_set1_pd(x);
    __m256d a0 = _mm256_loadu_pd(top), a1 = _mm256_loadu_pd(top + 4);
    __m256d a2 = _mm256_loadu_pd(top + 8), a3 = _mm256_loadu_pd(top + 12);
    const bool wide = m_width > 8;
    for (int d = degree - 1; d >= 0; --d) {
        const double* c = m_poly.data() + static_cast<std::size_t>(d) * kMaxTaps;
        a0 = _mm256_fmadd_pd(a0, vx, _mm256_loadu_pd(c));
        a1 = _mm256_fmadd_pd(a1, vx, _mm256_loadu_pd(c + 4));
        if (wide) {
            a2 = _mm256_fmadd_pd(a2, vx, _mm256_loadu_pd(c + 8));
            a3 = _mm256_fmadd_pd(a3, vx, _mm256_loadu_pd(c + 12));
        }
    }
    _mm256_store_pd(acc, a0);
    _mm256_store_pd(acc + 4, a1);
    _mm256_store_pd(acc + 8, a2);
    _mm256_store_pd(acc + 12, a3);
#else
    for (int j = 0; j < kMaxTaps; ++j) {
        acc[j] = top[j];
    }
    for (int d = degree - 1; d >= 0; --d) {
        const double* c = m_poly.data() + static_cast<std::size_t>(d) * kMaxTaps;
        for (int j = 0; j < kMaxTaps; ++j) {
            acc[j] = std::fma(acc[j], x, c[j]);
        }
    }
#endif
    std::copy(acc, acc + m_width, taps);
}

void NonUniformFft2d::clear() {
    std::fill(m_data, m_data + static_cast<std::size_t>(m_grid) * m_grid * m_planes,
              std::complex<double>());
}

namespace {

// Adds tapZ[jz] tapX[jx] q[p] to plane p of the cell (indexZ[jz], indexX[jx]) (planes
// interleaved: a cell's planes are adjacent, 2 Planes doubles, so each tap is one or two vector
// FMAs; GCC leaves the generic loop scalar, hence the intrinsics).
template <int Planes>
void spreadTaps(std::complex<double>* data, int nf, int w, const double* tapZ, const double* tapX,
                const int* indexZ, const int* indexX, const std::complex<double>* q, int planes) {
    const int np = Planes > 0 ? Planes : planes;
    alignas(32) double qz[2 * 16];
    for (int jz = 0; jz < w; ++jz) {
        for (int p = 0; p < np; ++p) {
            qz[2 * static_cast<std::size_t>(p)] = tapZ[jz] * q[p].real();
            qz[2 * static_cast<std::size_t>(p) + 1] = tapZ[jz] * q[p].imag();
        }
        auto* row =
            reinterpret_cast<double*>(data + static_cast<std::size_t>(indexZ[jz]) * nf * np);
#ifdef SEASTATE_HAVE_AVX2
        if constexpr (Planes == 2 || Planes == 4) {
            const __m256d q0 = _mm256_load_pd(qz);
            const __m256d q1 = Planes == 4 ? _mm256_load_pd(qz + 4) : q0;
            for (int jx = 0; jx < w; ++jx) {
                double* cell = row + static_cast<std::size_t>(2 * Planes) * indexX[jx];
                const __m256d t = _mm256_broadcast_sd(tapX + jx);
                _mm256_storeu_pd(cell, _mm256_fmadd_pd(t, q0, _mm256_loadu_pd(cell)));
                if constexpr (Planes == 4) {
                    _mm256_storeu_pd(cell + 4, _mm256_fmadd_pd(t, q1, _mm256_loadu_pd(cell + 4)));
                }
            }
            continue;
        }
#endif
        for (int jx = 0; jx < w; ++jx) {
            double* cell = row + static_cast<std::size_t>(2 * np) * indexX[jx];
            const double t = tapX[jx];
            for (int e = 0; e < 2 * np; ++e) {
                cell[e] += t * qz[e];
            }
        }
    }
}

} // namespace

void NonUniformFft2d::spreadPair(double xiX, double xiZ, const std::complex<double>* plus,
                                 const std::complex<double>* minus) {
    const int w = m_width;
    const int nf = m_grid;
    const double toGrid = nf / (2.0 * kPi);
    const double half = 0.5 * w;
    double tapX[16], tapZ[16];
    int indexX[16], indexZ[16], mirrorX[16], mirrorZ[16];
    const auto setUp = [&](double xi, double* taps, int* index, int* mirror) {
        const double u = xi * toGrid; // in [-nf/2, nf/2]
        const double start = std::ceil(u - half);
        kernelTaps(start - (u - half), taps);
        // Grid indices mod nf; the mirror source -u has the same weights at -(l0 + j).
        int l = static_cast<int>(start); // in [-nf/2 - w/2, nf/2]
        l += l < 0 ? nf : 0;
        for (int j = 0; j < w; ++j, ++l) {
            l -= l >= nf ? nf : 0;
            index[j] = l;
            mirror[j] = l == 0 ? 0 : nf - l;
        }
    };
    setUp(xiX, tapX, indexX, mirrorX);
    setUp(xiZ, tapZ, indexZ, mirrorZ);
    const auto spread = [&](const int* iz, const int* ix, const std::complex<double>* q) {
        switch (m_planes) {
        case 2:
            spreadTaps<2>(m_data, nf, w, tapZ, tapX, iz, ix, q, 2);
            break;
        case 4:
            spreadTaps<4>(m_data, nf, w, tapZ, tapX, iz, ix, q, 4);
            break;
        default:
            spreadTaps<0>(m_data, nf, w, tapZ, tapX, iz, ix, q, m_planes);
            break;
        }
    };
    spread(indexZ, indexX, plus);
    if (minus != nullptr) {
        spread(mirrorZ, mirrorX, minus);
    }
}

void NonUniformFft2d::transform() {
    fftw_execute(static_cast<fftw_plan>(m_plan));
    const int halfModes = (m_modes - 1) / 2;
    const int nf = m_grid;
    const int np = m_planes;
    for (int iz = 0; iz < m_modes; ++iz) {
        const int nz = iz - halfModes;
        const double dz = m_deconvolve[std::abs(nz)];
        const std::size_t rz = static_cast<std::size_t>((nz + nf) % nf) * nf;
        for (int ix = 0; ix < m_modes; ++ix) {
            const int nx = ix - halfModes;
            const double scale = dz * m_deconvolve[std::abs(nx)];
            const std::complex<double>* cell =
                m_data + (rz + static_cast<std::size_t>((nx + nf) % nf)) * np;
            std::complex<double>* out =
                m_out.data() + (static_cast<std::size_t>(iz) * m_modes + ix) * np;
            for (int p = 0; p < np; ++p) {
                out[p] = scale * cell[p];
            }
        }
    }
}

} // namespace seastate::core::detail
