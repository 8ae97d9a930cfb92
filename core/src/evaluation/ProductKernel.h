// The real matrix product of the separable evaluation, C = A B with column-major A (rows x depth),
// B (depth x cols) and C (rows x cols), as a register-blocked AVX2/FMA kernel that needs no
// packing (the evaluator writes A and B in the layout it reads), with Eigen's product beside it.
// The portable build carries an AVX-512 form too (ProductKernelAvx512.cpp) and picks it at run
// time where the CPU has AVX-512.
#pragma once

#include <cstddef>

namespace seastate::core::detail {

/// Row counts passed to multiply must be multiples of this: the vector width in floats (16 with
/// AVX-512 in -march=native builds, 8 otherwise).
#if defined(__AVX512F__)
inline constexpr int kProductRowMultiple = 16;
#else
inline constexpr int kProductRowMultiple = 8;
#endif

/// Whether this CPU runs the AVX-512 kernels (AVX-512 F, DQ, BW and VL; checked once).
bool hasAvx512();

/// C = A B. rows must be a multiple of kProductRowMultiple; lda, ldc >= rows, ldb >= depth
/// (floats). depth 0 gives C = 0. Uses the AVX-512 kernel when `wide` is set and the CPU has
/// AVX-512, the AVX2 kernel otherwise in builds with AVX2, Eigen's product in builds without.
/// Both kernels add the same products in the same order (one FMA chain over depth per element),
/// so their results are bit-identical.
void multiply(const float* a, std::size_t lda, const float* b, std::size_t ldb, float* c,
              std::size_t ldc, int rows, int cols, int depth, bool wide = true);

/// The AVX2 kernel (rows a multiple of 8) and the AVX-512 one (rows a multiple of 8; call only
/// when hasAvx512()); each falls back to Eigen's product in builds without AVX2.
void multiplyAvx2(const float* a, std::size_t lda, const float* b, std::size_t ldb, float* c,
                  std::size_t ldc, int rows, int cols, int depth);
void multiplyAvx512(const float* a, std::size_t lda, const float* b, std::size_t ldb, float* c,
                    std::size_t ldc, int rows, int cols, int depth);

/// C = A B through Eigen's general matrix product (for comparison and non-AVX2 builds). Eigen
/// allocates its packing buffers on the heap for large operands.
void multiplyEigen(const float* a, std::size_t lda, const float* b, std::size_t ldb, float* c,
                   std::size_t ldc, int rows, int cols, int depth);

} // namespace seastate::core::detail
