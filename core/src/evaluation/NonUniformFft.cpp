// The type-1 non-uniform FFT of NonUniformFft.h: exponential-of-semicircle spreading, FFTW
// (double precision), deconvolution by the kernel's numerically integrated Fourier transform.
#include "evaluation/NonUniformFft.h"

#include "evaluation/NufftSpread.h"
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

// Degree of the Chebyshev fit of each tap's weight over the fractional offset [0, 1). The fit's
// error falls to the kernel's own edge value e^-beta (the kink at |z| = 1, about 10^-w at sigma =
// 2) by degree w and stays there: w + 2 is there for every width and oversampling with a margin,
// and costs 9 Horner steps fewer than a fit to 1e-12 at w = 8
// (NonUniformFft.KernelTapsMatchTheKernel measures it against the width rule's budget).
int chebDegree(int width) {
    return width + 2;
}

// FFTW's planner keeps global state and is not thread-safe (FFTW manual 5.4, "Thread safety");
// fftw_execute on distinct plans is. Every plan creation and destruction in SeaState takes this.
std::mutex& plannerMutex() {
    static std::mutex mutex;
    return mutex;
}

} // namespace

int nufftWidth(double tolerance, double sigma) {
    if (!(tolerance > 0.0 && tolerance < 1.0)) {
        throw std::invalid_argument("NUFFT tolerance must be in (0, 1)");
    }
    if (!(sigma >= kNufftMinSigma && sigma <= kNufftMaxSigma)) {
        throw std::invalid_argument("NUFFT oversampling must be in [1.25, 2.5]");
    }
    // Barnett et al. 2019 eq. 3.4: error ~ exp(-pi w sqrt(1 - 1/sigma)). At sigma = 2 that is
    // about one decade per tap, and the measured rule is 10^-(w-1): w = decades + 1. Other sigma
    // scale the taps by the ratio of the rates.
    const double decades = -std::log10(tolerance);
    const double rate = std::sqrt(0.5) / std::sqrt(1.0 - 1.0 / sigma);
    const int w = static_cast<int>(std::ceil(decades * rate - 1e-9)) + 1;
    return std::clamp(w, 2, 16);
}

// FFTW runs fastest per cell on sizes 2^a 3^b 5^c with few threes and fives: measured here
// (2 planes, FFTW_MEASURE), 3.1-3.4 ns a cell for 160, 180, 192, 200, 240 and 256, but 4.2-4.3
// for 162 = 2 3^4 and 270 = 2 3^3 5, and 3.8 for 216 = 2^3 3^3.
bool nufftFastSize(int n) {
    if (n <= 0 || n % 2 != 0) {
        return false;
    }
    int threes = 0, fives = 0;
    while (n % 2 == 0) {
        n /= 2;
    }
    for (; n % 3 == 0; n /= 3) {
        ++threes;
    }
    for (; n % 5 == 0; n /= 5) {
        ++fives;
    }
    return n == 1 && threes <= 2 && fives <= 2;
}

int nufftGridSize(int modes, double sigma, int width) {
    // sigma may be an exact ratio n / modes (nufftGridCandidates): the margin keeps n.
    int n = std::max(static_cast<int>(std::ceil(sigma * modes - 1e-9)), 2 * width);
    n += n % 2;
    while (!nufftFastSize(n)) {
        n += 2;
    }
    return n;
}

std::pair<int, int> nufftGridRange(int modes) {
    const auto lowest = static_cast<int>(std::ceil(kNufftMinSigma * modes - 1e-9));
    return {lowest + lowest % 2, static_cast<int>(std::floor(kNufftMaxSigma * modes + 1e-9))};
}

std::vector<int> nufftGridCandidates(int modes) {
    std::vector<int> sizes;
    const auto [lowest, highest] = nufftGridRange(modes);
    for (int n = lowest; n <= highest; n += 2) {
        if (nufftFastSize(n)) {
            sizes.push_back(n);
        }
    }
    return sizes;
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
    m_toGrid = m_grid / (2.0 * kPi);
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

    // Output n per dimension: the FFT bin (n mod grid) and the factor (-1)^n h / psi(|n|), the sign
    // undoing spreadPair's grid shift by grid / 2.
    m_bin.resize(static_cast<std::size_t>(modes));
    m_scale.resize(static_cast<std::size_t>(modes));
    for (int i = 0; i < modes; ++i) {
        const int n = i - halfModes;
        m_bin[i] = (n + m_grid) % m_grid;
        m_scale[i] = (n % 2 == 0 ? 1.0 : -1.0) * m_deconvolve[std::abs(n)];
    }

    const std::size_t cells = static_cast<std::size_t>(m_grid) * m_grid * m_planes;
    m_out.assign(static_cast<std::size_t>(modes) * modes * planes, {});
    const std::lock_guard<std::mutex> lock(plannerMutex());
    m_data = reinterpret_cast<std::complex<double>*>(fftw_malloc(sizeof(fftw_complex) * cells));
    m_fft = reinterpret_cast<std::complex<double>*>(fftw_malloc(sizeof(fftw_complex) * cells));
    if (m_data == nullptr || m_fft == nullptr) {
        fftw_free(m_data);
        fftw_free(m_fft);
        throw std::runtime_error("NUFFT: fftw_malloc failed");
    }
    const int n[2] = {m_grid, m_grid};
    auto* data = reinterpret_cast<fftw_complex*>(m_data);
    auto* fft = reinterpret_cast<fftw_complex*>(m_fft);
    // FFTW_MEASURE: the transforms run 1.5-1.8 times faster than with FFTW_ESTIMATE (270^2 x 2
    // planes: 0.66 against 1.15 ms; 162^2 x 4: 0.50 against 0.75 ms), for 0.4-0.8 s of planning
    // once per shape instead of 10-50 ms (measured on the reference machine under load).
    // Out of place, from the interleaved spreading grid to one plane after another, and without
    // FFTW's buffered algorithms: those allocate a copy buffer per plane on every execute (the
    // grid path promises no allocation per frame; FrameAllocationTest). Measured here (2 planes):
    // 180^2 0.26 ms, 240^2 0.38, 300^2 0.63 (buffered: 0.18, 0.32, 0.57; in place and buffered as
    // before: 0.22, 0.39, 0.65). The input is zeroed before each spreading, so FFTW may overwrite
    // it.
    const int grid2 = m_grid * m_grid;
    m_plan =
        fftw_plan_many_dft(2, n, m_planes, data, nullptr, m_planes, 1, fft, nullptr, 1, grid2,
                           FFTW_BACKWARD, FFTW_MEASURE | FFTW_DESTROY_INPUT | FFTW_NO_BUFFERING);
    if (m_plan == nullptr) {
        fftw_free(m_data);
        fftw_free(m_fft);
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
    fftw_free(m_fft);
}

double NonUniformFft2d::kernel(double z) const {
    if (std::abs(z) > 1.0) {
        return 0.0;
    }
    return std::exp(m_beta * (std::sqrt(1.0 - z * z) - 1.0));
}

void NonUniformFft2d::kernelTaps(double frac, double* taps) const {
    double unused[kMaxTaps];
    kernelTapsPair(frac, frac, taps, unused);
}

// The w tap weights at two fractional offsets in [0, 1) by Horner's rule in x = 2 frac - 1, taps
// inner so that the loop vectorises, the two offsets' chains interleaved so that each hides the
// other's FMA latency.
void NonUniformFft2d::kernelTapsPair(double fracA, double fracB, double* tapsA,
                                     double* tapsB) const {
    // All 16 lanes (the unused ones have zero coefficients): a fixed trip count vectorises.
    const int degree = chebDegree(m_width);
    const double xA = 2.0 * fracA - 1.0, xB = 2.0 * fracB - 1.0;
    const double* top = m_poly.data() + static_cast<std::size_t>(degree) * kMaxTaps;
    alignas(32) double accA[kMaxTaps], accB[kMaxTaps];
#ifdef SEASTATE_HAVE_AVX2
    // Per offset, four chains of four lanes (GCC leaves the loop below scalar); the upper two only
    // for widths above 8.
    const __m256d vA = _mm256_set1_pd(xA), vB = _mm256_set1_pd(xB);
    __m256d a0 = _mm256_loadu_pd(top), a1 = _mm256_loadu_pd(top + 4);
    __m256d a2 = _mm256_loadu_pd(top + 8), a3 = _mm256_loadu_pd(top + 12);
    __m256d b0 = a0, b1 = a1, b2 = a2, b3 = a3;
    if (m_width > 8) {
        for (int d = degree - 1; d >= 0; --d) {
            const double* c = m_poly.data() + static_cast<std::size_t>(d) * kMaxTaps;
            const __m256d c0 = _mm256_loadu_pd(c), c1 = _mm256_loadu_pd(c + 4);
            const __m256d c2 = _mm256_loadu_pd(c + 8), c3 = _mm256_loadu_pd(c + 12);
            a0 = _mm256_fmadd_pd(a0, vA, c0);
            b0 = _mm256_fmadd_pd(b0, vB, c0);
            a1 = _mm256_fmadd_pd(a1, vA, c1);
            b1 = _mm256_fmadd_pd(b1, vB, c1);
            a2 = _mm256_fmadd_pd(a2, vA, c2);
            b2 = _mm256_fmadd_pd(b2, vB, c2);
            a3 = _mm256_fmadd_pd(a3, vA, c3);
            b3 = _mm256_fmadd_pd(b3, vB, c3);
        }
    } else {
        for (int d = degree - 1; d >= 0; --d) {
            const double* c = m_poly.data() + static_cast<std::size_t>(d) * kMaxTaps;
            const __m256d c0 = _mm256_loadu_pd(c), c1 = _mm256_loadu_pd(c + 4);
            a0 = _mm256_fmadd_pd(a0, vA, c0);
            b0 = _mm256_fmadd_pd(b0, vB, c0);
            a1 = _mm256_fmadd_pd(a1, vA, c1);
            b1 = _mm256_fmadd_pd(b1, vB, c1);
        }
    }
    _mm256_store_pd(accA, a0);
    _mm256_store_pd(accA + 4, a1);
    _mm256_store_pd(accA + 8, a2);
    _mm256_store_pd(accA + 12, a3);
    _mm256_store_pd(accB, b0);
    _mm256_store_pd(accB + 4, b1);
    _mm256_store_pd(accB + 8, b2);
    _mm256_store_pd(accB + 12, b3);
#else
    for (int j = 0; j < kMaxTaps; ++j) {
        accA[j] = top[j];
        accB[j] = top[j];
    }
    for (int d = degree - 1; d >= 0; --d) {
        const double* c = m_poly.data() + static_cast<std::size_t>(d) * kMaxTaps;
        for (int j = 0; j < kMaxTaps; ++j) {
            accA[j] = std::fma(accA[j], xA, c[j]);
            accB[j] = std::fma(accB[j], xB, c[j]);
        }
    }
#endif
    std::copy(accA, accA + m_width, tapsA);
    std::copy(accB, accB + m_width, tapsB);
}

void NonUniformFft2d::clear() {
    std::fill(m_data, m_data + static_cast<std::size_t>(m_grid) * m_grid * m_planes,
              std::complex<double>());
}

void NonUniformFft2d::spreadPair(double xiX, double xiZ, const std::complex<double>* plus,
                                 const std::complex<double>* minus, int mirrored) {
    const int w = m_width;
    const int nf = m_grid;
    const double toGrid = m_toGrid;
    const double half = 0.5 * w;
    alignas(32) double tapX[16] = {}, tapZ[16] = {};
    int indexX[16], indexZ[16], mirrorX[16], mirrorZ[16];
    // The first tap of each dimension and its offset; the two offsets' weights in one call.
    const double uX = xiX * toGrid - half, uZ = xiZ * toGrid - half; // in [-nf/2 - w/2, nf/2]
    const double startX = std::ceil(uX), startZ = std::ceil(uZ);
    kernelTapsPair(startX - uX, startZ - uZ, tapX, tapZ);
    // Grid indices, shifted by nf/2 so that xi = 0 lies mid-grid (transform() undoes the shift)
    // and only sources near the Nyquist edge wrap; the mirror -u has the same weights at -(l + j).
    const auto indices = [&](double start, int* index, int* mirror) {
        int l = static_cast<int>(start) + nf / 2; // in [-w/2, nf]
        l += l < 0 ? nf : 0;
        for (int j = 0; j < w; ++j, ++l) {
            l -= l >= nf ? nf : 0;
            index[j] = l;
            mirror[j] = l == 0 ? 0 : nf - l;
        }
    };
    indices(startX, indexX, mirrorX);
    indices(startZ, indexZ, mirrorZ);
    const int count = std::min(mirrored, m_planes);
    const bool mirror = minus != nullptr && count > 0;
#ifdef SEASTATE_HAVE_AVX2
    // A row's taps in one stretch (the unrolled width's padding taps included): the unrolled
    // loops, forward for the source and backward for its mirror.
    const int width = spread::unrolledWidth(w);
    const int first = indexX[0];
    bool plusDone = false, minusDone = !mirror;
    if (first + width <= nf) {
        plusDone = spread::unrolledShape<1>(m_planes, m_planes, width, m_data, nf, w, tapZ, tapX,
                                            indexZ, first, plus);
    }
    if (mirror && first >= 1 && first + width <= nf + 1) {
        minusDone = spread::unrolledShape<-1>(m_planes, count, width, m_data, nf, w, tapZ, tapX,
                                              mirrorZ, nf - first, minus);
    }
#else
    const bool plusDone = false, minusDone = !mirror;
#endif
    if (!plusDone) {
        spread::tabulated<0, 0>(m_data, nf, w, tapZ, tapX, indexZ, indexX, plus, m_planes,
                                m_planes);
    }
    if (!minusDone) {
        spread::tabulated<0, 0>(m_data, nf, w, tapZ, tapX, mirrorZ, mirrorX, minus, m_planes,
                                count);
    }
}

void NonUniformFft2d::transform() {
    fftw_execute(static_cast<fftw_plan>(m_plan));
    const int modes = m_modes;
    const int np = m_planes;
    const std::size_t grid2 = static_cast<std::size_t>(m_grid) * m_grid;
    for (int iz = 0; iz < modes; ++iz) {
        const double dz = m_scale[iz];
        std::complex<double>* out = m_out.data() + static_cast<std::size_t>(iz) * modes * np;
        for (int p = 0; p < np; ++p) {
            const std::complex<double>* row =
                m_fft + p * grid2 + static_cast<std::size_t>(m_bin[iz]) * m_grid;
            for (int ix = 0; ix < modes; ++ix) {
                out[static_cast<std::size_t>(ix) * np + p] = (dz * m_scale[ix]) * row[m_bin[ix]];
            }
        }
    }
}

} // namespace seastate::core::detail
