// The AVX-512 form of the evaluator's matrix product (ProductKernel.cpp), compiled for AVX-512
// through function target attributes so that the portable x86-64-v3 build carries it and runs it
// only where the CPU has AVX-512 (multiply dispatches on hasAvx512()). A 32 x 6 register block:
// 12 zmm accumulators, two row vectors of A and one broadcast of B per step, as the AVX2 block.
#include "evaluation/ProductKernel.h"
#include "evaluation/Sincos.h" // SEASTATE_HAVE_AVX2

#include <algorithm>

#if defined(SEASTATE_HAVE_AVX2)
#include <immintrin.h>

#define SEASTATE_AVX512 __attribute__((target("avx512f,avx512dq,avx512bw,avx512vl,avx2,fma")))

namespace seastate::core::detail {

bool hasAvx512() {
    static const bool has =
        __builtin_cpu_supports("avx512f") != 0 && __builtin_cpu_supports("avx512dq") != 0 &&
        __builtin_cpu_supports("avx512bw") != 0 && __builtin_cpu_supports("avx512vl") != 0;
    return has;
}

namespace {

// Rows 16 or 32 (one or two zmm) x Cols 1..6, named accumulators (an array of vectors is stored
// back every iteration by GCC, see ProductKernel.cpp).
template <int Rows, int Cols>
SEASTATE_AVX512 void block512(const float* a, std::size_t lda, const float* b, std::size_t ldb,
                              float* c, std::size_t ldc, int depth) {
    static_assert((Rows == 16 || Rows == 32) && Cols >= 1 && Cols <= 6);
    __m512 c00 = _mm512_setzero_ps(), c01 = c00, c02 = c00, c03 = c00, c04 = c00, c05 = c00;
    __m512 c10 = c00, c11 = c00, c12 = c00, c13 = c00, c14 = c00, c15 = c00;
    const float* b0 = b;
    const float* b1 = b + (Cols > 1 ? 1 : 0) * ldb;
    const float* b2 = b + (Cols > 2 ? 2 : 0) * ldb;
    const float* b3 = b + (Cols > 3 ? 3 : 0) * ldb;
    const float* b4 = b + (Cols > 4 ? 4 : 0) * ldb;
    const float* b5 = b + (Cols > 5 ? 5 : 0) * ldb;
    for (int k = 0; k < depth; ++k) {
        const __m512 a0 = _mm512_loadu_ps(a);
        const __m512 a1 = Rows == 32 ? _mm512_loadu_ps(a + 16) : a0;
        a += lda;
        __m512 bv = _mm512_set1_ps(b0[k]);
        c00 = _mm512_fmadd_ps(a0, bv, c00);
        if constexpr (Rows == 32) {
            c10 = _mm512_fmadd_ps(a1, bv, c10);
        }
        if constexpr (Cols > 1) {
            bv = _mm512_set1_ps(b1[k]);
            c01 = _mm512_fmadd_ps(a0, bv, c01);
            if constexpr (Rows == 32) {
                c11 = _mm512_fmadd_ps(a1, bv, c11);
            }
        }
        if constexpr (Cols > 2) {
            bv = _mm512_set1_ps(b2[k]);
            c02 = _mm512_fmadd_ps(a0, bv, c02);
            if constexpr (Rows == 32) {
                c12 = _mm512_fmadd_ps(a1, bv, c12);
            }
        }
        if constexpr (Cols > 3) {
            bv = _mm512_set1_ps(b3[k]);
            c03 = _mm512_fmadd_ps(a0, bv, c03);
            if constexpr (Rows == 32) {
                c13 = _mm512_fmadd_ps(a1, bv, c13);
            }
        }
        if constexpr (Cols > 4) {
            bv = _mm512_set1_ps(b4[k]);
            c04 = _mm512_fmadd_ps(a0, bv, c04);
            if constexpr (Rows == 32) {
                c14 = _mm512_fmadd_ps(a1, bv, c14);
            }
        }
        if constexpr (Cols > 5) {
            bv = _mm512_set1_ps(b5[k]);
            c05 = _mm512_fmadd_ps(a0, bv, c05);
            if constexpr (Rows == 32) {
                c15 = _mm512_fmadd_ps(a1, bv, c15);
            }
        }
    }
    const __m512 lo[6] = {c00, c01, c02, c03, c04, c05};
    const __m512 hi[6] = {c10, c11, c12, c13, c14, c15};
    for (int j = 0; j < Cols; ++j) {
        _mm512_storeu_ps(c + j * ldc, lo[j]);
        if constexpr (Rows == 32) {
            _mm512_storeu_ps(c + j * ldc + 16, hi[j]);
        }
    }
}

template <int Rows>
SEASTATE_AVX512 void blockColumns512(int cols, const float* a, std::size_t lda, const float* b,
                                     std::size_t ldb, float* c, std::size_t ldc, int depth) {
    switch (cols) {
    case 1:
        block512<Rows, 1>(a, lda, b, ldb, c, ldc, depth);
        break;
    case 2:
        block512<Rows, 2>(a, lda, b, ldb, c, ldc, depth);
        break;
    case 3:
        block512<Rows, 3>(a, lda, b, ldb, c, ldc, depth);
        break;
    case 4:
        block512<Rows, 4>(a, lda, b, ldb, c, ldc, depth);
        break;
    case 5:
        block512<Rows, 5>(a, lda, b, ldb, c, ldc, depth);
        break;
    default:
        block512<Rows, 6>(a, lda, b, ldb, c, ldc, depth);
        break;
    }
}

} // namespace

SEASTATE_AVX512 void multiplyAvx512(const float* a, std::size_t lda, const float* b,
                                    std::size_t ldb, float* c, std::size_t ldc, int rows, int cols,
                                    int depth) {
    // The AVX2 kernel's order: column panels outside, 32- then 16-row panels inside; the last 8
    // rows (rows is a multiple of 8) go to the AVX2 kernel.
    int r0 = 0;
    for (int j0 = 0; j0 < cols; j0 += 6) {
        const int nc = std::min(6, cols - j0);
        const float* bj = b + static_cast<std::size_t>(j0) * ldb;
        float* cj = c + static_cast<std::size_t>(j0) * ldc;
        r0 = 0;
        for (; r0 + 32 <= rows; r0 += 32) {
            blockColumns512<32>(nc, a + r0, lda, bj, ldb, cj + r0, ldc, depth);
        }
        for (; r0 + 16 <= rows; r0 += 16) {
            blockColumns512<16>(nc, a + r0, lda, bj, ldb, cj + r0, ldc, depth);
        }
    }
    if (r0 < rows) {
        multiplyAvx2(a + r0, lda, b, ldb, c + r0, ldc, rows - r0, cols, depth);
    }
}

} // namespace seastate::core::detail

#else

namespace seastate::core::detail {

bool hasAvx512() {
    return false;
}

void multiplyAvx512(const float* a, std::size_t lda, const float* b, std::size_t ldb, float* c,
                    std::size_t ldc, int rows, int cols, int depth) {
    multiplyEigen(a, lda, b, ldb, c, ldc, rows, cols, depth);
}

} // namespace seastate::core::detail

#endif
