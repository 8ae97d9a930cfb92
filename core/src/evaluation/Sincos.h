// A vectorised sine/cosine that stays exact for large arguments, and the double-precision angle
// reductions the fast evaluator keeps per component (docs/evaluator.md, "Precision").
//
// sin and cos of x: n = round(x 2/pi), r = x - n pi/2 by a two-constant Cody-Waite reduction with
// fused multiply-adds (error about 1e-16 |n| pi/2 ulp, i.e. exact to 1e-15 rad for |x| < 1e6),
// then the fdlibm kernel polynomials __kernel_sin / __kernel_cos on |r| <= pi/4 (error < 1 ulp),
// and the quadrant n mod 4 selects and signs them. Unlike the vectorised sincos of Eigen or xsimd
// there is no slow scalar path for large |x|.
#pragma once

#include <cmath>
#include <cstddef>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#define SEASTATE_HAVE_AVX2 1
#endif

namespace seastate::core::detail {

// pi/2 = kPio2Hi + kPio2Lo to about 1e-33 (kPio2Hi = double(pi/2)).
inline constexpr double kPio2Hi = 1.5707963267948965579989817342720925807952880859375;
inline constexpr double kPio2Lo = 6.123233995736766035868820147291818e-17;
inline constexpr double kTwoOverPi = 0.63661977236758134308;
// 2 pi = kTwoPiHi + kTwoPiLo to about 3e-33.
inline constexpr double kTwoPiHi = 6.28318530717958623199592693708837032318115234375;
inline constexpr double kTwoPiLo = 2.4492935982947064e-16;
inline constexpr double kOneOverTwoPi = 0.15915494309189533577;

// fdlibm k_sin.c / k_cos.c minimax coefficients on [-pi/4, pi/4].
inline constexpr double kS1 = -1.66666666666666324348e-01;
inline constexpr double kS2 = 8.33333333332248946124e-03;
inline constexpr double kS3 = -1.98412698298579493134e-04;
inline constexpr double kS4 = 2.75573137070700676789e-06;
inline constexpr double kS5 = -2.50507602534068634195e-08;
inline constexpr double kS6 = 1.58969099521155010221e-10;
inline constexpr double kC1 = 4.16666666666666019037e-02;
inline constexpr double kC2 = -1.38888888888741095749e-03;
inline constexpr double kC3 = 2.48015872894767294178e-05;
inline constexpr double kC4 = -2.75573143513906633035e-07;
inline constexpr double kC5 = 2.08757232129817482790e-09;
inline constexpr double kC6 = -1.13596475577881948265e-11;

/// x mod 2 pi in about [-pi, pi] (rad), exact to about 1e-16 |x| / 2 pi ulp of 2 pi.
inline double reduceTwoPi(double x) {
    const double n = std::nearbyint(x * kOneOverTwoPi);
    return std::fma(-n, kTwoPiLo, std::fma(-n, kTwoPiHi, x));
}

/// a b mod 2 pi (rad), with the product's rounding error recovered by a fused multiply-add
/// (Dekker's two-product), so w t mod 2 pi stays exact to 1e-15 rad for any t a double holds.
inline double productModTwoPi(double a, double b) {
    const double hi = a * b;
    const double lo = std::fma(a, b, -hi);
    return reduceTwoPi(reduceTwoPi(hi) + lo);
}

/// Scalar sin and cos of x (rad), the same algorithm as the vector version.
inline void sincos(double x, double& s, double& c) {
    const double n = std::nearbyint(x * kTwoOverPi);
    const double r = std::fma(-n, kPio2Lo, std::fma(-n, kPio2Hi, x));
    const double z = r * r;
    const double sr = r + r * z * (kS1 + z * (kS2 + z * (kS3 + z * (kS4 + z * (kS5 + z * kS6)))));
    const double cr =
        1.0 - 0.5 * z + z * z * (kC1 + z * (kC2 + z * (kC3 + z * (kC4 + z * (kC5 + z * kC6)))));
    const long long q = static_cast<long long>(n) & 3;
    const double sq = (q & 1) != 0 ? cr : sr;
    const double cq = (q & 1) != 0 ? sr : cr;
    s = (q & 2) != 0 ? -sq : sq;
    c = ((q + 1) & 2) != 0 ? -cq : cq;
}

#ifdef SEASTATE_HAVE_AVX2
/// Four sines and cosines of x (rad); |x| must be below 2^31 pi/2 (the quadrant is an int32).
inline void sincos4(__m256d x, __m256d& s, __m256d& c) {
    const __m256d n = _mm256_round_pd(_mm256_mul_pd(x, _mm256_set1_pd(kTwoOverPi)),
                                      _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    __m256d r = _mm256_fnmadd_pd(n, _mm256_set1_pd(kPio2Hi), x);
    r = _mm256_fnmadd_pd(n, _mm256_set1_pd(kPio2Lo), r);
    const __m256d z = _mm256_mul_pd(r, r);
    __m256d ps = _mm256_fmadd_pd(z, _mm256_set1_pd(kS6), _mm256_set1_pd(kS5));
    ps = _mm256_fmadd_pd(z, ps, _mm256_set1_pd(kS4));
    ps = _mm256_fmadd_pd(z, ps, _mm256_set1_pd(kS3));
    ps = _mm256_fmadd_pd(z, ps, _mm256_set1_pd(kS2));
    ps = _mm256_fmadd_pd(z, ps, _mm256_set1_pd(kS1));
    const __m256d sr = _mm256_fmadd_pd(_mm256_mul_pd(r, z), ps, r);
    __m256d pc = _mm256_fmadd_pd(z, _mm256_set1_pd(kC6), _mm256_set1_pd(kC5));
    pc = _mm256_fmadd_pd(z, pc, _mm256_set1_pd(kC4));
    pc = _mm256_fmadd_pd(z, pc, _mm256_set1_pd(kC3));
    pc = _mm256_fmadd_pd(z, pc, _mm256_set1_pd(kC2));
    pc = _mm256_fmadd_pd(z, pc, _mm256_set1_pd(kC1));
    const __m256d cr = _mm256_fmadd_pd(
        _mm256_mul_pd(z, z), pc, _mm256_fnmadd_pd(_mm256_set1_pd(0.5), z, _mm256_set1_pd(1.0)));
    // Quadrant masks, widened from int32 to 64-bit lanes.
    const __m128i q = _mm256_cvtpd_epi32(n);
    const __m128i one = _mm_set1_epi32(1);
    const __m128i two = _mm_set1_epi32(2);
    const __m256d swap =
        _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm_cmpeq_epi32(_mm_and_si128(q, one), one)));
    const __m256d sinNeg =
        _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm_cmpeq_epi32(_mm_and_si128(q, two), two)));
    const __m256d cosNeg = _mm256_castsi256_pd(
        _mm256_cvtepi32_epi64(_mm_cmpeq_epi32(_mm_and_si128(_mm_add_epi32(q, one), two), two)));
    const __m256d signBit = _mm256_set1_pd(-0.0);
    const __m256d sq = _mm256_blendv_pd(sr, cr, swap);
    const __m256d cq = _mm256_blendv_pd(cr, sr, swap);
    s = _mm256_xor_pd(sq, _mm256_and_pd(sinNeg, signBit));
    c = _mm256_xor_pd(cq, _mm256_and_pd(cosNeg, signBit));
}

/// Eight sines and cosines in float of the angles lo (lanes 0-3) and hi (lanes 4-7) (rad): the
/// reduction by pi/2 in double as in sincos4, then the cephes sinf/cosf polynomials in float on
/// |r| <= pi/4 (error about 1 float ulp). |x| must be below 2^31 pi/2.
inline void sincos8f(__m256d lo, __m256d hi, __m256& s, __m256& c) {
    const __m256d twoOverPi = _mm256_set1_pd(kTwoOverPi);
    const __m256d nLo = _mm256_round_pd(_mm256_mul_pd(lo, twoOverPi),
                                        _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    const __m256d nHi = _mm256_round_pd(_mm256_mul_pd(hi, twoOverPi),
                                        _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    const __m256d pio2Hi = _mm256_set1_pd(kPio2Hi);
    const __m256d pio2Lo = _mm256_set1_pd(kPio2Lo);
    const __m256d rLo = _mm256_fnmadd_pd(nLo, pio2Lo, _mm256_fnmadd_pd(nLo, pio2Hi, lo));
    const __m256d rHi = _mm256_fnmadd_pd(nHi, pio2Lo, _mm256_fnmadd_pd(nHi, pio2Hi, hi));
    const __m256 r = _mm256_set_m128(_mm256_cvtpd_ps(rHi), _mm256_cvtpd_ps(rLo));
    const __m256i q = _mm256_set_m128i(_mm256_cvtpd_epi32(nHi), _mm256_cvtpd_epi32(nLo));
    const __m256 z = _mm256_mul_ps(r, r);
    __m256 ps =
        _mm256_fmadd_ps(z, _mm256_set1_ps(-1.9515295891e-4F), _mm256_set1_ps(8.3321608736e-3F));
    ps = _mm256_fmadd_ps(z, ps, _mm256_set1_ps(-1.6666654611e-1F));
    const __m256 sr = _mm256_fmadd_ps(_mm256_mul_ps(r, z), ps, r);
    __m256 pc = _mm256_fmadd_ps(z, _mm256_set1_ps(2.443315711809948e-5F),
                                _mm256_set1_ps(-1.388731625493765e-3F));
    pc = _mm256_fmadd_ps(z, pc, _mm256_set1_ps(4.166664568298827e-2F));
    const __m256 cr = _mm256_fmadd_ps(
        _mm256_mul_ps(z, z), pc, _mm256_fnmadd_ps(_mm256_set1_ps(0.5F), z, _mm256_set1_ps(1.0F)));
    const __m256i one = _mm256_set1_epi32(1);
    const __m256i two = _mm256_set1_epi32(2);
    const __m256 swap = _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(q, one), one));
    const __m256 sinNeg = _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(q, two), two));
    const __m256 cosNeg = _mm256_castsi256_ps(
        _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_add_epi32(q, one), two), two));
    const __m256 signBit = _mm256_set1_ps(-0.0F);
    const __m256 sq = _mm256_blendv_ps(sr, cr, swap);
    const __m256 cq = _mm256_blendv_ps(cr, sr, swap);
    s = _mm256_xor_ps(sq, _mm256_and_ps(sinNeg, signBit));
    c = _mm256_xor_ps(cq, _mm256_and_ps(cosNeg, signBit));
}
#endif

/// s[i] = sin(x[i]), c[i] = cos(x[i]) for i < n, in double.
inline void sincosArray(const double* x, std::size_t n, double* s, double* c) {
    std::size_t i = 0;
#ifdef SEASTATE_HAVE_AVX2
    for (; i + 4 <= n; i += 4) {
        __m256d sv, cv;
        sincos4(_mm256_loadu_pd(x + i), sv, cv);
        _mm256_storeu_pd(s + i, sv);
        _mm256_storeu_pd(c + i, cv);
    }
#endif
    for (; i < n; ++i) {
        sincos(x[i], s[i], c[i]);
    }
}

/// s[i] = sin(x[i]), c[i] = cos(x[i]) for i < n, rounded to float.
inline void sincosToFloat(const double* x, std::size_t n, float* s, float* c) {
    std::size_t i = 0;
#ifdef SEASTATE_HAVE_AVX2
    for (; i + 4 <= n; i += 4) {
        __m256d sv, cv;
        sincos4(_mm256_loadu_pd(x + i), sv, cv);
        _mm_storeu_ps(s + i, _mm256_cvtpd_ps(sv));
        _mm_storeu_ps(c + i, _mm256_cvtpd_ps(cv));
    }
#endif
    for (; i < n; ++i) {
        double sv, cv;
        sincos(x[i], sv, cv);
        s[i] = static_cast<float>(sv);
        c[i] = static_cast<float>(cv);
    }
}

} // namespace seastate::core::detail
