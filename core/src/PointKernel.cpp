// The arbitrary-point path: per point and component, p = kx x + kz z + psi_c in double with
// origin-relative x, z, sin/cos by the vectorised Cody-Waite + polynomial sincos (Sincos.h), and
// the field sums accumulated in double, four points per AVX2 vector.
#include "PointKernel.h"

#include "Sincos.h"

#include <algorithm>

namespace seastate::core::detail {
namespace {

constexpr std::size_t kLanes = 4;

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
inline void accumulate(__m256d* acc, const double* w, std::size_t n, std::size_t c, __m256d s,
                       __m256d co) {
    if constexpr (((Mask >> F) & 1U) != 0U) {
        acc[F] = _mm256_fmadd_pd(_mm256_set1_pd(w[F * n + c]), kSineField[F] ? s : co, acc[F]);
    }
}

// Field sums of four points (lanes of xr, zr) into f[field][lane].
template <unsigned Mask>
void evaluateFour(const PreparedComponents& prep, const double* psi, const double* xr,
                  const double* zr, double f[kFieldCount][kLanes]) {
    const std::size_t n = prep.size();
    const double* kx = prep.kx().data();
    const double* kz = prep.kz().data();
    const double* w = prep.weight().data();
    const __m256d x = _mm256_loadu_pd(xr);
    const __m256d z = _mm256_loadu_pd(zr);
    __m256d acc[kFieldCount];
    for (__m256d& a : acc) {
        a = _mm256_setzero_pd();
    }
    for (std::size_t c = 0; c < n; ++c) {
        const __m256d p =
            _mm256_fmadd_pd(_mm256_set1_pd(kx[c]), x,
                            _mm256_fmadd_pd(_mm256_set1_pd(kz[c]), z, _mm256_set1_pd(psi[c])));
        __m256d s, co;
        sincos4(p, s, co);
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
        _mm256_storeu_pd(f[id], acc[id]);
    }
}
#else
template <unsigned Mask>
void evaluateFour(const PreparedComponents& prep, const double* psi, const double* xr,
                  const double* zr, double f[kFieldCount][kLanes]) {
    const std::size_t n = prep.size();
    for (int id = 0; id < kFieldCount; ++id) {
        std::fill(f[id], f[id] + kLanes, 0.0);
    }
    for (std::size_t c = 0; c < n; ++c) {
        for (std::size_t l = 0; l < kLanes; ++l) {
            double s, co;
            sincos(prep.kx()[c] * xr[l] + prep.kz()[c] * zr[l] + psi[c], s, co);
            for (int id = 0; id < kFieldCount; ++id) {
                if (((Mask >> id) & 1U) != 0U) {
                    f[id][l] += prep.weight()[id * n + c] * (kSineField[id] ? s : co);
                }
            }
        }
    }
}
#endif

template <unsigned Mask>
void evaluateRange(const PreparedComponents& prep, const PointScratch& scratch, std::size_t count,
                   unsigned fields, int threads, const SurfaceOutput& out) {
    const auto groups = static_cast<long>((count + kLanes - 1) / kLanes);
    // Small requests (a probe's single point) are not worth waking the other threads.
    const bool parallel = threads > 1 && count * prep.size() >= 65536;
#pragma omp parallel for schedule(static) num_threads(threads) if (parallel)
    for (long g = 0; g < groups; ++g) {
        const std::size_t first = static_cast<std::size_t>(g) * kLanes;
        double f[kFieldCount][kLanes];
        evaluateFour<Mask>(prep, scratch.phase.data(), scratch.x.data() + first,
                           scratch.z.data() + first, f);
        for (std::size_t l = 0; l < kLanes && first + l < count; ++l) {
            double v[kFieldCount];
            for (int id = 0; id < kFieldCount; ++id) {
                v[id] = f[id][l];
            }
            writeOutputs(v, first + l, fields, out);
        }
    }
}

} // namespace

void evaluatePointsKernel(const PreparedComponents& prep, PointScratch& scratch, const double* x0,
                          const double* z0, std::size_t count, unsigned fields, int threads,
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
        evaluateRange<kMaskDisplacement>(prep, scratch, count, fields, threads, out);
        break;
    case kMaskJacobian:
        evaluateRange<kMaskJacobian>(prep, scratch, count, fields, threads, out);
        break;
    case kMaskNormals:
        evaluateRange<kMaskNormals>(prep, scratch, count, fields, threads, out);
        break;
    case kMaskDisplacementJacobian:
        evaluateRange<kMaskDisplacementJacobian>(prep, scratch, count, fields, threads, out);
        break;
    case kMaskAll:
        evaluateRange<kMaskAll>(prep, scratch, count, fields, threads, out);
        break;
    default: // no field requested
        break;
    }
}

} // namespace seastate::core::detail
