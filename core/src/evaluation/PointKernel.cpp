// The arbitrary-point path: per point and component, p = kx x + kz z + psi_c in double with
// origin-relative x, z, reduced by pi/2 in double (Sincos.h), sin/cos polynomials and the field
// sums in float, eight points per AVX2 vector.
#include "evaluation/PointKernel.h"

#include "evaluation/Sincos.h"

#include <algorithm>

namespace seastate::core::detail {
namespace {

constexpr std::size_t kLanes = 8;

// Field masks (bit = FieldId) of the five distinct requests.
constexpr unsigned kMaskDisplacement = 0x07U;
constexpr unsigned kMaskJacobian = 0x38U;
constexpr unsigned kMaskNormals = 0xF8U;
constexpr unsigned kMaskDisplacementJacobian = 0x3FU;
constexpr unsigned kMaskAll = 0xFFU;

unsigned fieldMask(const FieldSet& set) {
    unsigned mask = 0;
    for (int s = 0; s < set.count; ++s) {
        mask |= 1U << static_cast<unsigned>(set.ids[s]);
    }
    return mask;
}

#ifdef SEASTATE_HAVE_AVX2
template <unsigned Mask, int F>
inline void accumulate(__m256* acc, const float* w, std::size_t n, std::size_t c, __m256 s,
                       __m256 co) {
    if constexpr (((Mask >> F) & 1U) != 0U) {
        acc[F] =
            _mm256_fmadd_ps(_mm256_broadcast_ss(w + F * n + c), kSineField[F] ? s : co, acc[F]);
    }
}

// Field sums of eight points (lanes of xr, zr) into f[field][lane]: phases and their reduction
// in double, sin/cos and the sums in float (the sums err by ~1e-6 m, as on the grid).
template <unsigned Mask>
void evaluateLanes(const PreparedComponents& prep, const double* psi, const double* xr,
                   const double* zr, float f[kFieldCount][kLanes]) {
    const std::size_t n = prep.size();
    const double* kx = prep.kx().data();
    const double* kz = prep.kz().data();
    const float* w = prep.weightFloat().data();
    const __m256d xLo = _mm256_loadu_pd(xr);
    const __m256d xHi = _mm256_loadu_pd(xr + 4);
    const __m256d zLo = _mm256_loadu_pd(zr);
    const __m256d zHi = _mm256_loadu_pd(zr + 4);
    __m256 acc[kFieldCount];
    for (__m256& a : acc) {
        a = _mm256_setzero_ps();
    }
    for (std::size_t c = 0; c < n; ++c) {
        const __m256d kxc = _mm256_set1_pd(kx[c]);
        const __m256d kzc = _mm256_set1_pd(kz[c]);
        const __m256d psic = _mm256_set1_pd(psi[c]);
        const __m256d pLo = _mm256_fmadd_pd(kxc, xLo, _mm256_fmadd_pd(kzc, zLo, psic));
        const __m256d pHi = _mm256_fmadd_pd(kxc, xHi, _mm256_fmadd_pd(kzc, zHi, psic));
        __m256 s, co;
        sincos8f(pLo, pHi, s, co);
        accumulate<Mask, 0>(acc, w, n, c, s, co);
        accumulate<Mask, 1>(acc, w, n, c, s, co);
        accumulate<Mask, 2>(acc, w, n, c, s, co);
        accumulate<Mask, 3>(acc, w, n, c, s, co);
        accumulate<Mask, 4>(acc, w, n, c, s, co);
        accumulate<Mask, 5>(acc, w, n, c, s, co);
        accumulate<Mask, 6>(acc, w, n, c, s, co);
        accumulate<Mask, 7>(acc, w, n, c, s, co);
    }
    for (int id = 0; id < kFieldCount; ++id) {
        _mm256_storeu_ps(f[id], acc[id]);
    }
}
#else
template <unsigned Mask>
void evaluateLanes(const PreparedComponents& prep, const double* psi, const double* xr,
                   const double* zr, float f[kFieldCount][kLanes]) {
    const std::size_t n = prep.size();
    for (int id = 0; id < kFieldCount; ++id) {
        std::fill(f[id], f[id] + kLanes, 0.0F);
    }
    for (std::size_t c = 0; c < n; ++c) {
        for (std::size_t l = 0; l < kLanes; ++l) {
            double s, co;
            sincos(prep.kx()[c] * xr[l] + prep.kz()[c] * zr[l] + psi[c], s, co);
            for (int id = 0; id < kFieldCount; ++id) {
                if (((Mask >> id) & 1U) != 0U) {
                    f[id][l] +=
                        static_cast<float>(prep.weight()[id * n + c] * (kSineField[id] ? s : co));
                }
            }
        }
    }
}
#endif

// Points per pool item: 8 vectors, enough to make the claim negligible.
constexpr std::size_t kItemPoints = 64;

template <unsigned Mask>
void evaluateRange(const PreparedComponents& prep, const PointScratch& scratch, std::size_t count,
                   unsigned fields, WorkerPool& pool, const SurfaceOutput& out) {
    auto task = [&](std::size_t item, int) {
        const std::size_t end = std::min(count, (item + 1) * kItemPoints);
        for (std::size_t first = item * kItemPoints; first < end; first += kLanes) {
            float f[kFieldCount][kLanes];
            evaluateLanes<Mask>(prep, scratch.phase.data(), scratch.x.data() + first,
                                scratch.z.data() + first, f);
            for (std::size_t l = 0; l < kLanes && first + l < count; ++l) {
                float v[kFieldCount];
                for (int id = 0; id < kFieldCount; ++id) {
                    v[id] = f[id][l];
                }
                writeOutputs(v, first + l, fields, out);
            }
        }
    };
    pool.run((count + kItemPoints - 1) / kItemPoints, task);
}

} // namespace

void evaluatePointsKernel(const PreparedComponents& prep, PointScratch& scratch, const double* x0,
                          const double* z0, std::size_t count, unsigned fields, WorkerPool& pool,
                          const SurfaceOutput& out) {
    if (count == 0) {
        return;
    }
    const auto [minX, maxX] = std::minmax_element(x0, x0 + count);
    const auto [minZ, maxZ] = std::minmax_element(z0, z0 + count);
    const double originX = 0.5 * (*minX + *maxX);
    const double originZ = 0.5 * (*minZ + *maxZ);
    const std::size_t padded = (count + kLanes - 1) / kLanes * kLanes;
    scratch.x.resize(padded);
    scratch.z.resize(padded);
    for (std::size_t i = 0; i < padded; ++i) {
        scratch.x[i] = i < count ? x0[i] - originX : 0.0;
        scratch.z[i] = i < count ? z0[i] - originZ : 0.0;
    }
    const std::size_t n = prep.size();
    scratch.phase.resize(n);
    for (std::size_t c = 0; c < n; ++c) {
        scratch.phase[c] = reduceTwoPi(productModTwoPi(prep.kx()[c], originX) +
                                       productModTwoPi(prep.kz()[c], originZ) + prep.phaseAtT()[c]);
    }
    switch (fieldMask(activeFields(fields))) {
    case kMaskDisplacement:
        evaluateRange<kMaskDisplacement>(prep, scratch, count, fields, pool, out);
        break;
    case kMaskJacobian:
        evaluateRange<kMaskJacobian>(prep, scratch, count, fields, pool, out);
        break;
    case kMaskNormals:
        evaluateRange<kMaskNormals>(prep, scratch, count, fields, pool, out);
        break;
    case kMaskDisplacementJacobian:
        evaluateRange<kMaskDisplacementJacobian>(prep, scratch, count, fields, pool, out);
        break;
    case kMaskAll:
        evaluateRange<kMaskAll>(prep, scratch, count, fields, pool, out);
        break;
    default: // no field requested
        break;
    }
}

} // namespace seastate::core::detail
