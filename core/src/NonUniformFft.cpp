// The type-1 non-uniform FFT of NonUniformFft.h: exponential-of-semicircle spreading, FFTW
// (double precision), deconvolution by the kernel's numerically integrated Fourier transform.
#include "NonUniformFft.h"

#include <seastate/core/Angles.h>
#include <seastate/core/Quadrature.h>

#include <algorithm>
#include <cmath>
#include <fftw3.h>
#include <mutex>
#include <stdexcept>
#include <string>

namespace seastate::core::detail {

namespace {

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
    // FFTW_MEASURE: planning costs 0.1-0.3 s once per size and the transforms run about 20 %
    // faster than with FFTW_ESTIMATE (measured with bench_evaluate, docs/evaluator.md).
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

// The w tap weights at fractional offset frac in [0, 1) by Clenshaw's recurrence, taps inner
// so that the loop vectorises.
void NonUniformFft2d::kernelTaps(double frac, double* taps) const {
    const int w = m_width;
    const int degree = chebDegree(w);
    const double x2 = 2.0 * (2.0 * frac - 1.0);
    double b1[16] = {};
    double b2[16] = {};
    for (int d = degree; d >= 1; --d) {
        const double* c = m_cheb.data() + static_cast<std::size_t>(d) * w;
        for (int j = 0; j < w; ++j) {
            const double b0 = x2 * b1[j] - b2[j] + c[j];
            b2[j] = b1[j];
            b1[j] = b0;
        }
    }
    for (int j = 0; j < w; ++j) {
        taps[j] = 0.5 * x2 * b1[j] - b2[j] + m_cheb[j];
    }
}

void NonUniformFft2d::clear() {
    std::fill(m_data, m_data + static_cast<std::size_t>(m_grid) * m_grid * m_planes,
              std::complex<double>());
}

void NonUniformFft2d::spreadPair(double xiX, double xiZ, const std::complex<double>* plus,
                                 const std::complex<double>* minus) {
    const int w = m_width;
    const int nf = m_grid;
    const int np = m_planes;
    const double toGrid = nf / (2.0 * kPi);
    const double half = 0.5 * w;
    double tapX[16], tapZ[16];
    int indexX[16], indexZ[16], mirrorX[16], mirrorZ[16];
    const auto setUp = [&](double xi, double* taps, int* index, int* mirror) {
        const double u = xi * toGrid; // in [-nf/2, nf/2]
        const double start = std::ceil(u - half);
        kernelTaps(start - (u - half), taps);
        // Grid indices mod nf; the mirror source -u has the same weights at -(l0 + j).
        int l = static_cast<int>(start) + 2 * nf;
        for (int j = 0; j < w; ++j, ++l) {
            index[j] = l % nf;
            mirror[j] = (nf - index[j]) % nf;
        }
    };
    setUp(xiX, tapX, indexX, mirrorX);
    setUp(xiZ, tapZ, indexZ, mirrorZ);
    std::complex<double>* data = m_data;
    for (int jz = 0; jz < w; ++jz) {
        std::complex<double>* row = data + static_cast<std::size_t>(indexZ[jz]) * nf * np;
        std::complex<double>* mirrorRow = data + static_cast<std::size_t>(mirrorZ[jz]) * nf * np;
        for (int jx = 0; jx < w; ++jx) {
            const double weight = tapZ[jz] * tapX[jx];
            std::complex<double>* cell = row + static_cast<std::size_t>(indexX[jx]) * np;
            for (int p = 0; p < np; ++p) {
                cell[p] += weight * plus[p];
            }
            if (minus != nullptr) {
                std::complex<double>* mcell =
                    mirrorRow + static_cast<std::size_t>(mirrorX[jx]) * np;
                for (int p = 0; p < np; ++p) {
                    mcell[p] += weight * minus[p];
                }
            }
        }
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
