// The NUFFT's spreading loops (NonUniformFft.h): a source's w x w kernel taps added to the
// planes of the cells they cover. The oversampled grid is row-major in z, x with a cell's planes
// adjacent (2 Stride doubles); Count of the Stride planes take this source (an unmirrored last
// plane takes no mirror).
//
// Two forms. The generic one reads each tap's cell index from a table, so it handles a source
// whose taps wrap around the periodic grid. The unrolled one, for the common source whose taps
// lie in one stretch of each row (all but about 2 w / grid of them), keeps the x weights in
// registers and steps through the row with constant offsets: a third of the instructions per tap.
#pragma once

#include "evaluation/Sincos.h" // SEASTATE_HAVE_AVX2 and <immintrin.h>

#include <complex>
#include <cstddef>

namespace seastate::core::detail::spread {

/// Adds tapZ[jz] tapX[jx] q[p] to plane p < count of the cell (indexZ[jz], indexX[jx]), for
/// jz, jx < w. Stride and Count 0: the run-time `stride` and `count`.
template <int Stride, int Count>
void tabulated(std::complex<double>* data, int nf, int w, const double* tapZ, const double* tapX,
               const int* indexZ, const int* indexX, const std::complex<double>* q, int stride,
               int count) {
    const int np = Stride > 0 ? Stride : stride;
    const int nq = Count > 0 ? Count : count;
    alignas(32) double qz[2 * 16];
    for (int jz = 0; jz < w; ++jz) {
        for (int p = 0; p < nq; ++p) {
            qz[2 * static_cast<std::size_t>(p)] = tapZ[jz] * q[p].real();
            qz[2 * static_cast<std::size_t>(p) + 1] = tapZ[jz] * q[p].imag();
        }
        auto* row =
            reinterpret_cast<double*>(data + static_cast<std::size_t>(indexZ[jz]) * nf * np);
        for (int jx = 0; jx < w; ++jx) {
            double* cell = row + static_cast<std::size_t>(2 * np) * indexX[jx];
            const double t = tapX[jx];
            for (int e = 0; e < 2 * nq; ++e) {
                cell[e] += t * qz[e];
            }
        }
    }
}

/// The unrolled widths (AVX2 builds; the cost model counts the padding): a kernel of w taps runs as
/// the smallest of these at least w.
inline int unrolledWidth(int w) {
    return w <= 8 ? 8 : w <= 10 ? 10 : w <= 12 ? 12 : 16;
}

#ifdef SEASTATE_HAVE_AVX2

/// The same for taps whose x cells are firstX + Step j, j < W (Step +1, or -1 for a mirror),
/// all inside the row: tapX holds W weights (those past the kernel's w are 0, so that W takes
/// few values and the loop unrolls).
template <int W, int Stride, int Count, int Step>
void unrolled(std::complex<double>* data, int nf, int w, const double* tapZ, const double* tapX,
              const int* indexZ, int firstX, const std::complex<double>* q) {
    static_assert(Count >= 1 && Count <= Stride && Stride <= 4 && (Step == 1 || Step == -1));
    constexpr int kCell = 2 * Stride; // doubles per cell
    __m256d tx[W];
    for (int j = 0; j < W; ++j) {
        tx[j] = _mm256_broadcast_sd(tapX + j);
    }
    const auto* qd = reinterpret_cast<const double*>(q);
    // Planes 0-1 and 2-3 of the source, zero where Count ends.
    const __m256d qa = Count >= 2 ? _mm256_loadu_pd(qd) : _mm256_setr_pd(qd[0], qd[1], 0.0, 0.0);
    const __m256d qb = Count == 4   ? _mm256_loadu_pd(qd + 4)
                       : Count == 3 ? _mm256_setr_pd(qd[4], qd[5], 0.0, 0.0)
                                    : _mm256_setzero_pd();
    for (int jz = 0; jz < w; ++jz) {
        const __m256d tz = _mm256_broadcast_sd(tapZ + jz);
        const __m256d a = _mm256_mul_pd(tz, qa);
        const __m256d b = _mm256_mul_pd(tz, qb);
        double* row = reinterpret_cast<double*>(data) +
                      (static_cast<std::size_t>(indexZ[jz]) * nf + firstX) * kCell;
        for (int j = 0; j < W; ++j) {
            double* cell = row + static_cast<std::ptrdiff_t>(Step * kCell) * j;
            if constexpr (Count == 1) {
                _mm_storeu_pd(cell, _mm_fmadd_pd(_mm256_castpd256_pd128(tx[j]),
                                                 _mm256_castpd256_pd128(a), _mm_loadu_pd(cell)));
            } else {
                _mm256_storeu_pd(cell, _mm256_fmadd_pd(tx[j], a, _mm256_loadu_pd(cell)));
            }
            if constexpr (Count == 3) {
                _mm_storeu_pd(cell + 4,
                              _mm_fmadd_pd(_mm256_castpd256_pd128(tx[j]), _mm256_castpd256_pd128(b),
                                           _mm_loadu_pd(cell + 4)));
            } else if constexpr (Count == 4) {
                _mm256_storeu_pd(cell + 4, _mm256_fmadd_pd(tx[j], b, _mm256_loadu_pd(cell + 4)));
            }
        }
    }
}

/// unrolled<> for the run-time width bucket W = unrolledWidth(w).
template <int Stride, int Count, int Step>
void unrolledAnyWidth(int width, std::complex<double>* data, int nf, int w, const double* tapZ,
                      const double* tapX, const int* indexZ, int firstX,
                      const std::complex<double>* q) {
    switch (width) {
    case 8:
        unrolled<8, Stride, Count, Step>(data, nf, w, tapZ, tapX, indexZ, firstX, q);
        break;
    case 10:
        unrolled<10, Stride, Count, Step>(data, nf, w, tapZ, tapX, indexZ, firstX, q);
        break;
    case 12:
        unrolled<12, Stride, Count, Step>(data, nf, w, tapZ, tapX, indexZ, firstX, q);
        break;
    default:
        unrolled<16, Stride, Count, Step>(data, nf, w, tapZ, tapX, indexZ, firstX, q);
        break;
    }
}

/// Whether (stride, count) has an unrolled form, and runs it: displacement (2 planes, the mirror
/// on one), all fields (4 planes, the mirror on 3), one plane.
template <int Step>
bool unrolledShape(int stride, int count, int width, std::complex<double>* data, int nf, int w,
                   const double* tapZ, const double* tapX, const int* indexZ, int firstX,
                   const std::complex<double>* q) {
    switch (16 * stride + count) {
    case 16 * 1 + 1:
        unrolledAnyWidth<1, 1, Step>(width, data, nf, w, tapZ, tapX, indexZ, firstX, q);
        return true;
    case 16 * 2 + 2:
        unrolledAnyWidth<2, 2, Step>(width, data, nf, w, tapZ, tapX, indexZ, firstX, q);
        return true;
    case 16 * 2 + 1:
        unrolledAnyWidth<2, 1, Step>(width, data, nf, w, tapZ, tapX, indexZ, firstX, q);
        return true;
    case 16 * 4 + 4:
        unrolledAnyWidth<4, 4, Step>(width, data, nf, w, tapZ, tapX, indexZ, firstX, q);
        return true;
    case 16 * 4 + 3:
        unrolledAnyWidth<4, 3, Step>(width, data, nf, w, tapZ, tapX, indexZ, firstX, q);
        return true;
    default:
        return false;
    }
}

#endif // SEASTATE_HAVE_AVX2

} // namespace seastate::core::detail::spread
