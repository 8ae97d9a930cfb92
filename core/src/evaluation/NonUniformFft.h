// A two-dimensional type-1 non-uniform FFT: sums sum_c q_c exp(i (xi_c . n)) of sources at
// arbitrary frequencies xi_c in [-pi, pi]^2 on a centred square lattice of integer n, for several
// coefficient planes at once. Spreading with the exponential-of-semicircle kernel, one FFTW
// transform per plane, deconvolution by the kernel's Fourier transform (Barnett, Magland and
// af Klinteberg 2019, "A parallel non-uniform fast Fourier transform library based on an
// 'exponential of semicircle' kernel", SIAM J. Sci. Comput. 41(5), eqs. 1.7-1.12, 3.1).
#pragma once

#include <complex>
#include <cstddef>
#include <utility>
#include <vector>

namespace seastate::core::detail {

/// The oversampling range the kernel and its width rule are used over.
inline constexpr double kNufftMinSigma = 1.25;
inline constexpr double kNufftMaxSigma = 2.5;

/// Kernel width (taps per dimension) for a relative tolerance at oversampling sigma: the kernel
/// error falls as exp(-pi w sqrt(1 - 1/sigma)) (Barnett et al. 2019, eq. 3.4), about
/// 10^-(w - 1) at sigma = 2, so w = ceil(log10(1 / tolerance)) + 1 there and
/// ceil(log10(1 / tolerance) sqrt(0.5 / (1 - 1/sigma))) + 1 in general, clamped to [2, 16].
/// tolerance in (0, 1), sigma in [kNufftMinSigma, kNufftMaxSigma].
int nufftWidth(double tolerance, double sigma);

/// The oversampled FFT size for `modes` outputs per side: the smallest size FFTW transforms fast
/// (even, 2^a 3^b 5^c with b, c <= 2) at least sigma * modes and at least 2 * width.
int nufftGridSize(int modes, double sigma, int width);

/// Whether FFTW transforms a grid of this side fast: even, 2^a 3^b 5^c with b, c <= 2.
bool nufftFastSize(int n);
/// The even sizes [lowest, highest] from kNufftMinSigma modes to kNufftMaxSigma modes.
std::pair<int, int> nufftGridRange(int modes);
/// Every fast size in that range, ascending: the oversamplings n / modes the grid path chooses
/// from (cheaperSettings walks the range itself: it runs every frame and must not allocate).
std::vector<int> nufftGridCandidates(int modes);

/// One transform shape: `modes` (odd) outputs per side, centred (n in [-(modes-1)/2,
/// (modes-1)/2]), `planes` coefficient sets sharing the sources, a kernel of `width` taps on a
/// grid oversampled by `sigma`. The FFTW plan is made once in the constructor (under a lock:
/// FFTW's planner is not thread-safe); after that spreading and transforming allocate nothing.
/// One transform at a time per object; several objects may run on several threads.
class NonUniformFft2d {
public:
    /// Throws std::invalid_argument for an even or non-positive modes, planes outside [1, 16] or
    /// width outside [2, 16]; std::runtime_error if FFTW cannot plan.
    NonUniformFft2d(int modes, int planes, int width, double sigma);
    ~NonUniformFft2d();
    NonUniformFft2d(const NonUniformFft2d&) = delete;
    NonUniformFft2d& operator=(const NonUniformFft2d&) = delete;

    int modes() const { return m_modes; }
    int planes() const { return m_planes; }
    int width() const { return m_width; }
    int gridSize() const { return m_grid; }

    /// Zeroes the spreading grid before a new set of sources.
    void clear();
    /// Adds a source at (xiX, xiZ) (rad per lattice step, each in [-pi, pi]) with one coefficient
    /// per plane (`plus`), and its mirror at (-xiX, -xiZ) with `minus` on the first `mirrored`
    /// planes (minus null or mirrored 0: none). The mirror reuses the kernel values, so a
    /// Hermitian pair costs one kernel evaluation.
    void spreadPair(double xiX, double xiZ, const std::complex<double>* plus,
                    const std::complex<double>* minus, int mirrored);
    /// FFT and deconvolution: afterwards value(ix, iz, p) is plane p's sum at
    /// n = (ix - (modes-1)/2, iz - (modes-1)/2).
    void transform();
    std::complex<double> value(int ix, int iz, int plane) const {
        return m_out[(static_cast<std::size_t>(iz) * m_modes + ix) * m_planes + plane];
    }
    /// The outputs, plane-interleaved: index ((iz modes + ix) planes + p).
    const std::complex<double>* values() const { return m_out.data(); }

    /// The kernel phi(z) = exp(beta (sqrt(1 - z^2) - 1)) on [-1, 1] (0 outside).
    double kernel(double z) const;
    /// The w tap weights phi((frac + j - w/2) / (w/2)), j < w, of a source whose first tap lies
    /// frac grid steps (in [0, 1)) above it, from a Chebyshev fit (no exp per tap).
    void kernelTaps(double frac, double* taps) const;
    /// The same for two offsets at once (a source's two dimensions), as fast as one.
    void kernelTapsPair(double fracA, double fracB, double* tapsA, double* tapsB) const;

private:
    int m_modes = 0, m_planes = 0, m_width = 0, m_grid = 0;
    double m_beta = 0.0;
    double m_toGrid = 0.0; // grid steps per radian
    // Per tap j, Chebyshev coefficients of tap j's weight as a function of the fractional offset
    // (kDegree + 1 each, tap-major by degree: m_cheb[d * width + j]).
    std::vector<double> m_cheb;
    std::vector<double> m_poly;       // the same in monomials of x = 2 frac - 1 (Horner)
    std::vector<double> m_deconvolve; // 1 / phi_hat(n) (with the grid step), n = 0..(modes-1)/2
    std::vector<int> m_bin;           // per output index (either dimension): its FFT bin
    std::vector<double> m_scale;      // and its deconvolution factor, signed
    std::complex<double>* m_data = nullptr; // fftw_malloc'd grid^2 cells of `planes` (interleaved)
    std::complex<double>* m_fft = nullptr;  // the transform, plane after plane of grid^2
    void* m_plan = nullptr;                 // fftw_plan
    std::vector<std::complex<double>> m_out;
};

} // namespace seastate::core::detail
