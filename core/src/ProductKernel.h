// The real matrix product of the separable evaluation, C = A B with column-major A (rows x depth),
// B (depth x cols) and C (rows x cols), as a register-blocked AVX2/FMA kernel that needs no
// packing (the evaluator writes A and B in the layout it reads), with Eigen's product beside it.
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

/// C = A B. rows must be a multiple of kProductRowMultiple; lda, ldc >= rows, ldb >= depth
/// (floats). depth 0 gives C = 0. Uses the AVX-512 or AVX2 kernel when the build has it, Eigen's
/// product otherwise.
void multiply(const float* a, std::size_t lda, const float* b, std::size_t ldb, float* c,
              std::size_t ldc, int rows, int cols, int depth);

/// C = A B through Eigen's general matrix product (for comparison and non-AVX2 builds). Eigen
/// allocates its packing buffers on the heap for large operands.
void multiplyEigen(const float* a, std::size_t lda, const float* b, std::size_t ldb, float* c,
                   std::size_t ldc, int rows, int cols, int depth);

} // namespace seastate::core::detail
