// Per-frame component preparation for the fast evaluator and the output checks it shares.
#include "evaluation/SurfaceFields.h"

#include "evaluation/Sincos.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace seastate::core::detail {

void checkOutput(unsigned fields, const SurfaceOutput& out) {
    if ((fields & ~static_cast<unsigned>(kAllFields)) != 0U) {
        throw std::invalid_argument("fields must combine kDisplacement, kNormals and kJacobian");
    }
    const auto require = [](const float* p, const char* name) {
        if (p == nullptr) {
            throw std::invalid_argument(std::string("SurfaceOutput::") + name +
                                        " must not be null when its field is requested");
        }
    };
    if ((fields & kDisplacement) != 0U) {
        require(out.dx, "dx");
        require(out.dy, "dy");
        require(out.dz, "dz");
    }
    if ((fields & kNormals) != 0U) {
        require(out.nx, "nx");
        require(out.ny, "ny");
        require(out.nz, "nz");
    }
    if ((fields & kJacobian) != 0U) {
        require(out.jacobian, "jacobian");
    }
}

void PreparedComponents::prepare(const std::vector<WaveComponent>& components, double t,
                                 double choppiness) {
    const std::size_t n = components.size();
    bool same = m_lastK.size() == n;
    for (std::size_t c = 0; same && c < n; ++c) {
        same = m_lastK[c] == components[c].k && m_lastTheta[c] == components[c].theta;
    }
    if (!same) {
        // Wind changes add and remove components; the angles and the order only change then.
        ++m_generation;
        m_lastK.resize(n);
        m_lastTheta.resize(n);
        m_cos.resize(n);
        m_sin.resize(n);
        m_order.resize(n);
        for (std::size_t c = 0; c < n; ++c) {
            m_lastK[c] = components[c].k;
            m_lastTheta[c] = components[c].theta;
            m_cos[c] = std::cos(components[c].theta);
            m_sin[c] = std::sin(components[c].theta);
        }
        std::iota(m_order.begin(), m_order.end(), 0);
        std::stable_sort(m_order.begin(), m_order.end(),
                         [&](int a, int b) { return components[a].k < components[b].k; });
    }
    m_k.resize(n);
    m_kx.resize(n);
    m_kz.resize(n);
    m_phaseAtT.resize(n);
    m_weight.resize(n * kFieldCount);
    for (std::size_t i = 0; i < n; ++i) {
        const int c = m_order[i];
        const WaveComponent& wave = components[c];
        const double kx = wave.k * m_cos[c];
        const double kz = wave.k * m_sin[c];
        m_k[i] = wave.k;
        m_kx[i] = kx;
        m_kz[i] = kz;
        // phi - w t mod 2 pi, exact for large t (DESIGN.md section 5).
        m_phaseAtT[i] = reduceTwoPi(wave.phase - productModTwoPi(wave.w, t));
        const double a = wave.amplitude;
        const double horizontal = choppiness * a * wave.horizontalScale; // coth(k h) orbits
        double* w = m_weight.data() + i;
        w[kFieldDx * n] = -horizontal * m_cos[c];
        w[kFieldDy * n] = a;
        w[kFieldDz * n] = -horizontal * m_sin[c];
        w[kFieldXx * n] = -horizontal * m_cos[c] * kx;
        w[kFieldXz * n] = -horizontal * m_cos[c] * kz;
        w[kFieldZz * n] = -horizontal * m_sin[c] * kz;
        w[kFieldYx * n] = -a * kx;
        w[kFieldYz * n] = -a * kz;
    }
    m_weightFloat.assign(m_weight.begin(), m_weight.end());
}

} // namespace seastate::core::detail
