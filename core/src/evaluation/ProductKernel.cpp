// The evaluator's matrix product: a 16 x 6 register block of float FMAs (12 accumulators, two
// row vectors of A and one broadcast of B per step), reading A's columns and B's six column
// streams directly, so no packing pass runs; Eigen's product is the fallback. multiply picks the
// AVX-512 form (ProductKernelAvx512.cpp) at run time where the CPU has it.
#include "evaluation/ProductKernel.h"

#include "evaluation/Sincos.h" // SEASTATE_HAVE_AVX2

#include <Eigen/Core>

#include <algorithm>

namespace seastate::core::detail {

void multiplyEigen(const float* a, std::size_t lda, const float* b, std::size_t ldb, float* c,
                   std::size_t ldc, int rows, int cols, int depth) {
    using Stride = Eigen::OuterStride<>;
    using Const = Eigen::Map<const Eigen::MatrixXf, Eigen::Unaligned, Stride>;
    Eigen::Map<Eigen::MatrixXf, Eigen::Unaligned, Stride> result(
        c, rows, cols, Stride(static_cast<Eigen::Index>(ldc)));
    if (depth == 0) {
        result.setZero();
        return;
    }
    result.noalias() = Const(a, rows, depth, Stride(static_cast<Eigen::Index>(lda))) *
                       Const(b, depth, cols, Stride(static_cast<Eigen::Index>(ldb)));
}

#if defined(SEASTATE_HAVE_AVX2)
namespace {

// A Rows x Cols block (Rows 8 or 16, Cols 1..6) with named accumulators: GCC keeps an array of
// vectors in registers but also stores it back every iteration, which halves the speed.
template <int Rows, int Cols>
void block(const float* a, std::size_t lda, const float* b, std::size_t ldb, float* c,
           std::size_t ldc, int depth) {
    static_assert((Rows == 8 || Rows == 16) && Cols >= 1 && Cols <= 6);
    __m256 c00 = _mm256_setzero_ps(), c01 = c00, c02 = c00, c03 = c00, c04 = c00, c05 = c00;
    __m256 c10 = c00, c11 = c00, c12 = c00, c13 = c00, c14 = c00, c15 = c00;
    const float* b0 = b;
    const float* b1 = b + (Cols > 1 ? 1 : 0) * ldb;
    const float* b2 = b + (Cols > 2 ? 2 : 0) * ldb;
    const float* b3 = b + (Cols > 3 ? 3 : 0) * ldb;
    const float* b4 = b + (Cols > 4 ? 4 : 0) * ldb;
    const float* b5 = b + (Cols > 5 ? 5 : 0) * ldb;
    const auto step = [](const __m256& a0, const __m256& a1, const float* bj, __m256& lo,
                         __m256& hi) {
        const __m256 bv = _mm256_broadcast_ss(bj);
        lo = _mm256_fmadd_ps(a0, bv, lo);
        if constexpr (Rows == 16) {
            hi = _mm256_fmadd_ps(a1, bv, hi);
        }
    };
    for (int k = 0; k < depth; ++k) {
        const __m256 a0 = _mm256_loadu_ps(a);
        const __m256 a1 = Rows == 16 ? _mm256_loadu_ps(a + 8) : a0;
        a += lda;
        step(a0, a1, b0 + k, c00, c10);
        if constexpr (Cols > 1) {
            step(a0, a1, b1 + k, c01, c11);
        }
        if constexpr (Cols > 2) {
            step(a0, a1, b2 + k, c02, c12);
        }
        if constexpr (Cols > 3) {
            step(a0, a1, b3 + k, c03, c13);
        }
        if constexpr (Cols > 4) {
            step(a0, a1, b4 + k, c04, c14);
        }
        if constexpr (Cols > 5) {
            step(a0, a1, b5 + k, c05, c15);
        }
    }
    const __m256 lo[6] = {c00, c01, c02, c03, c04, c05};
    const __m256 hi[6] = {c10, c11, c12, c13, c14, c15};
    for (int j = 0; j < Cols; ++j) {
        _mm256_storeu_ps(c + j * ldc, lo[j]);
        if constexpr (Rows == 16) {
            _mm256_storeu_ps(c + j * ldc + 8, hi[j]);
        }
    }
}

template <int Rows>
void blockColumns(int cols, const float* a, std::size_t lda, const float* b, std::size_t ldb,
                  float* c, std::size_t ldc, int depth) {
    switch (cols) {
    case 1:
        block<Rows, 1>(a, lda, b, ldb, c, ldc, depth);
        break;
    case 2:
        block<Rows, 2>(a, lda, b, ldb, c, ldc, depth);
        break;
    case 3:
        block<Rows, 3>(a, lda, b, ldb, c, ldc, depth);
        break;
    case 4:
        block<Rows, 4>(a, lda, b, ldb, c, ldc, depth);
        break;
    case 5:
        block<Rows, 5>(a, lda, b, ldb, c, ldc, depth);
        break;
    default:
        block<Rows, 6>(a, lda, b, ldb, c, ldc, depth);
        break;
    }
}

} // namespace

void multiplyAvx2(const float* a, std::size_t lda, const float* b, std::size_t ldb, float* c,
                  std::size_t ldc, int rows, int cols, int depth) {
    // Column panels outside, row panels inside: the six B columns (depth floats each) stay in L1
    // while A's row panels stream from L2.
    for (int j0 = 0; j0 < cols; j0 += 6) {
        const int nc = std::min(6, cols - j0);
        const float* bj = b + static_cast<std::size_t>(j0) * ldb;
        float* cj = c + static_cast<std::size_t>(j0) * ldc;
        int r0 = 0;
        for (; r0 + 16 <= rows; r0 += 16) {
            blockColumns<16>(nc, a + r0, lda, bj, ldb, cj + r0, ldc, depth);
        }
        for (; r0 + 8 <= rows; r0 += 8) {
            blockColumns<8>(nc, a + r0, lda, bj, ldb, cj + r0, ldc, depth);
        }
    }
}

void multiply(const float* a, std::size_t lda, const float* b, std::size_t ldb, float* c,
              std::size_t ldc, int rows, int cols, int depth, bool wide) {
    if (wide && hasAvx512()) {
        multiplyAvx512(a, lda, b, ldb, c, ldc, rows, cols, depth);
    } else {
        multiplyAvx2(a, lda, b, ldb, c, ldc, rows, cols, depth);
    }
}
#else
void multiplyAvx2(const float* a, std::size_t lda, const float* b, std::size_t ldb, float* c,
                  std::size_t ldc, int rows, int cols, int depth) {
    multiplyEigen(a, lda, b, ldb, c, ldc, rows, cols, depth);
}

void multiply(const float* a, std::size_t lda, const float* b, std::size_t ldb, float* c,
              std::size_t ldc, int rows, int cols, int depth, bool /*wide*/) {
    multiplyEigen(a, lda, b, ldb, c, ldc, rows, cols, depth);
}
#endif

} // namespace seastate::core::detail
