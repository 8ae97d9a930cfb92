// The type-1 non-uniform FFT against its defining sum: the kernel fit, the width rule, random
// sources with Hermitian mirrors over several widths and oversamplings, and a negative control
// (a too narrow kernel misses the tolerance).
#include "evaluation/NonUniformFft.h"

#include <seastate/core/common/Angles.h>

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <utility>
#include <vector>

using seastate::core::kPi;
using seastate::core::detail::NonUniformFft2d;
using seastate::core::detail::nufftGridCandidates;
using seastate::core::detail::nufftGridSize;
using seastate::core::detail::nufftWidth;

namespace {

struct Sources {
    std::vector<double> x, z;
    std::vector<std::complex<double>> plus, minus; // planes per source
};

Sources randomSources(int count, int planes, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> xi(-kPi, kPi);
    std::normal_distribution<double> q(0.0, 1.0);
    Sources s;
    for (int c = 0; c < count; ++c) {
        s.x.push_back(xi(rng));
        s.z.push_back(xi(rng));
        for (int p = 0; p < planes; ++p) {
            s.plus.emplace_back(q(rng), q(rng));
            s.minus.emplace_back(q(rng), q(rng));
        }
    }
    // The Nyquist edge itself (k s = pi, kept by the anti-aliasing rule).
    s.x[0] = kPi;
    s.z[1] = -kPi;
    return s;
}

// Largest error over all outputs relative to sum |q| (the bound of every output), with the
// mirrors on the first `mirrored` planes (-1: all).
double relativeError(NonUniformFft2d& fft, const Sources& s, int mirrored = -1) {
    const int planes = fft.planes();
    mirrored = mirrored < 0 ? planes : mirrored;
    const auto count = static_cast<int>(s.x.size());
    fft.clear();
    for (int c = 0; c < count; ++c) {
        fft.spreadPair(s.x[c], s.z[c], &s.plus[static_cast<std::size_t>(c) * planes],
                       &s.minus[static_cast<std::size_t>(c) * planes], mirrored);
    }
    fft.transform();
    double norm = 0.0;
    for (const auto& q : s.plus) {
        norm += std::abs(q);
    }
    for (const auto& q : s.minus) {
        norm += std::abs(q);
    }
    norm /= planes;
    const int half = (fft.modes() - 1) / 2;
    double worst = 0.0;
    // Every fifth output row and column, and the corners, against the direct sum.
    for (int iz = 0; iz < fft.modes(); iz += (iz == fft.modes() - 2 ? 1 : 5)) {
        for (int ix = 0; ix < fft.modes(); ix += (ix == fft.modes() - 2 ? 1 : 5)) {
            for (int p = 0; p < planes; ++p) {
                std::complex<double> sum;
                for (int c = 0; c < count; ++c) {
                    const double arg = s.x[c] * (ix - half) + s.z[c] * (iz - half);
                    const std::complex<double> e(std::cos(arg), std::sin(arg));
                    const std::size_t q = static_cast<std::size_t>(c) * planes + p;
                    sum += s.plus[q] * e + (p < mirrored ? s.minus[q] * std::conj(e) : 0.0);
                }
                worst = std::max(worst, std::abs(sum - fft.value(ix, iz, p)) / norm);
            }
        }
    }
    return worst;
}

} // namespace

TEST(NonUniformFft, KernelTapsMatchTheKernel) {
    for (const int w : {4, 7, 10, 13}) {
        const NonUniformFft2d fft(9, 1, w, 2.0);
        double worst = 0.0;
        double taps[16];
        for (int i = 0; i < 200; ++i) {
            const double frac = i / 200.0;
            fft.kernelTaps(frac, taps);
            for (int j = 0; j < w; ++j) {
                worst = std::max(worst,
                                 std::abs(taps[j] - fft.kernel((frac + j - 0.5 * w) / (0.5 * w))));
            }
        }
        // The fit must take at most a tenth of the width rule's error budget 10^-(w-1).
        EXPECT_LT(worst, 0.1 * std::pow(10.0, 1 - w)) << "width " << w;
    }
}

TEST(NonUniformFft, WidthFollowsTheToleranceRule) {
    // sigma = 2: w = ceil(log10(1/tol)) + 1.
    EXPECT_EQ(nufftWidth(1e-6, 2.0), 7);
    EXPECT_EQ(nufftWidth(1e-7, 2.0), 8);
    EXPECT_EQ(nufftWidth(1e-3, 2.0), 4);
    // sigma = 1.25 converges more slowly per tap: sqrt(0.5 / 0.2) = 1.58 times the taps.
    EXPECT_EQ(nufftWidth(1e-6, 1.25), 11);
    EXPECT_THROW(nufftWidth(0.0, 2.0), std::invalid_argument);
    EXPECT_THROW(nufftWidth(1e-6, 3.0), std::invalid_argument);
    EXPECT_THROW(nufftWidth(1e-6, 1.2), std::invalid_argument);
    // The FFT sizes skip 270 = 2 3^3 5 and 162 = 2 3^4 (slow per cell) and 250 = 2 5^3.
    EXPECT_EQ(nufftGridSize(129, 2.0, 7), 288);
    EXPECT_EQ(nufftGridSize(129, 1.25, 11), 180);
    EXPECT_EQ(nufftGridSize(9, 2.0, 13), 30); // at least two kernel widths
    EXPECT_EQ(nufftGridCandidates(129), (std::vector<int>{180, 192, 200, 240, 256, 288, 300, 320}));
    // An exact ratio n / modes gives n back.
    for (const int n : nufftGridCandidates(129)) {
        EXPECT_EQ(nufftGridSize(129, static_cast<double>(n) / 129, 8), n);
    }
}

TEST(NonUniformFft, MatchesTheDirectSumToTheWidthRule) {
    const Sources s = randomSources(300, 3, 7U);
    // Every oversampling the chooser may pick for this size (1.38 to 2.46), each exactly.
    for (const int grid : nufftGridCandidates(65)) {
        const double sigma = grid / 65.0;
        for (const double tol : {1e-4, 1e-6, 1e-7, 1e-9}) {
            NonUniformFft2d fft(65, 3, nufftWidth(tol, sigma), sigma);
            const double error = relativeError(fft, s);
            // The rule's tolerance bounds the error relative to sum |q| (the worst case; random
            // phases give a smaller error).
            EXPECT_LT(error, tol) << "sigma " << sigma << " tolerance " << tol;
            std::printf("sigma %.2f width %2d grid %3d: relative error %.2e (tolerance %.0e)\n",
                        sigma, fft.width(), fft.gridSize(), error, tol);
        }
    }
}

TEST(NonUniformFft, EveryPlaneShapeMatchesTheDirectSum) {
    // The vector kernels of the field counts a frame asks for (2 planes: displacement, one
    // mirrored; 4: all fields, three mirrored) and the generic loop, with and without mirrors.
    const std::pair<int, int> shapes[] = {{2, 2}, {2, 1}, {4, 4}, {4, 3}, {3, 1}, {1, 0}};
    for (const auto& [planes, mirrored] : shapes) {
        const Sources s = randomSources(200, planes, 13U);
        NonUniformFft2d fft(65, planes, nufftWidth(1e-7, 2.0), 2.0);
        EXPECT_LT(relativeError(fft, s, mirrored), 1e-7)
            << planes << " planes, " << mirrored << " mirrored";
    }
}

TEST(NonUniformFft, TooNarrowAKernelMissesTheTolerance) {
    // Negative control: the comparison above can fail. Three taps where the rule asks for seven.
    const Sources s = randomSources(300, 1, 11U);
    NonUniformFft2d narrow(65, 1, 3, 2.0);
    EXPECT_GT(relativeError(narrow, s), 1e-6);
}

TEST(NonUniformFft, RejectsBadShapes) {
    EXPECT_THROW(NonUniformFft2d(64, 1, 7, 2.0), std::invalid_argument);
    EXPECT_THROW(NonUniformFft2d(65, 0, 7, 2.0), std::invalid_argument);
    EXPECT_THROW(NonUniformFft2d(65, 1, 1, 2.0), std::invalid_argument);
}
