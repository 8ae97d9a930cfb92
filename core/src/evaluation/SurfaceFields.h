// The eight per-point sums the fast evaluator computes, the per-frame component data they need
// and the conversion of the sums into SurfaceOutput values (displacement, normal, Jacobian).
#pragma once

#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/spectra/WaveComponent.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace seastate::core::detail {

/// Each field is sum_c w_c cos p_c (cosine type) or sum_c w_c sin p_c (sine type), with
/// p = k (x0 cos theta + z0 sin theta) - w t + phi (seed paper eq. 5). Derivatives of the
/// displacement with respect to the rest position, as in evaluateReference; dZ/dx0 = dX/dz0.
enum FieldId : int {
    kFieldDx, ///< dx = -lambda sum a cos(theta) sin p
    kFieldDy, ///< dy = sum a cos p
    kFieldDz, ///< dz = -lambda sum a sin(theta) sin p
    kFieldXx, ///< dX/dx0 = -lambda sum a cos(theta) kx cos p
    kFieldXz, ///< dX/dz0 = dZ/dx0 = -lambda sum a cos(theta) kz cos p
    kFieldZz, ///< dZ/dz0 = -lambda sum a sin(theta) kz cos p
    kFieldYx, ///< dY/dx0 = -sum a kx sin p
    kFieldYz, ///< dY/dz0 = -sum a kz sin p
    kFieldCount
};

inline constexpr bool kSineField[kFieldCount] = {true,  false, true, false,
                                                 false, false, true, true};

/// The fields a request needs, in a fixed order; slot[id] is the position of field id or -1.
struct FieldSet {
    int count = 0;
    int ids[kFieldCount] = {};
    int slot[kFieldCount] = {-1, -1, -1, -1, -1, -1, -1, -1};
};

inline FieldSet activeFields(unsigned fields) {
    bool need[kFieldCount] = {};
    if ((fields & kDisplacement) != 0U) {
        need[kFieldDx] = need[kFieldDy] = need[kFieldDz] = true;
    }
    if ((fields & (kNormals | kJacobian)) != 0U) {
        need[kFieldXx] = need[kFieldXz] = need[kFieldZz] = true;
    }
    if ((fields & kNormals) != 0U) {
        need[kFieldYx] = need[kFieldYz] = true;
    }
    FieldSet set;
    for (int id = 0; id < kFieldCount; ++id) {
        if (need[id]) {
            set.slot[id] = set.count;
            set.ids[set.count++] = id;
        }
    }
    return set;
}

/// Throws std::invalid_argument when a requested output array is null or a field bit is unknown.
void checkOutput(unsigned fields, const SurfaceOutput& out);

/// Per-frame component data in order of increasing wave number (so the components a level keeps
/// are a prefix). Angles and the order are cached between frames while k and theta stay the same.
class PreparedComponents {
public:
    /// Prepares `components` at time t (s) with choppiness lambda.
    void prepare(const std::vector<WaveComponent>& components, double t, double choppiness);

    std::size_t size() const { return m_k.size(); }
    /// Changes whenever the order or the angles change (tables built from kx, kz are stale).
    std::size_t generation() const { return m_generation; }
    const std::vector<double>& k() const { return m_k; }   ///< (rad/m)
    const std::vector<double>& kx() const { return m_kx; } ///< k cos(theta) (rad/m)
    const std::vector<double>& kz() const { return m_kz; } ///< k sin(theta) (rad/m)
    /// phi - w t reduced mod 2 pi in double (rad).
    const std::vector<double>& phaseAtT() const { return m_phaseAtT; }
    /// Weight w_c of field id for component c: weight()[id * size() + c].
    const std::vector<double>& weight() const { return m_weight; }
    /// The same weights rounded to float, for the grid's float tables.
    const std::vector<float>& weightFloat() const { return m_weightFloat; }

private:
    std::vector<double> m_lastK, m_lastTheta; // inputs of the cached order and angles
    std::size_t m_generation = 0;
    std::vector<int> m_order;
    std::vector<double> m_cos, m_sin; // per input component
    std::vector<double> m_k, m_kx, m_kz, m_phaseAtT, m_weight;
    std::vector<float> m_weightFloat;
};

/// Writes the requested outputs of vertex or point i from its field sums f (indexed by FieldId).
template <typename T>
inline void writeOutputs(const T* f, std::size_t i, unsigned fields, const SurfaceOutput& out) {
    if ((fields & kDisplacement) != 0U) {
        out.dx[i] = static_cast<float>(f[kFieldDx]);
        out.dy[i] = static_cast<float>(f[kFieldDy]);
        out.dz[i] = static_cast<float>(f[kFieldDz]);
    }
    if ((fields & (kNormals | kJacobian)) == 0U) {
        return;
    }
    // Tangents tx = (1 + Xx, Yx, Xz) and tz = (Xz, Yz, 1 + Zz); the normal is tz x tx, whose y
    // component is the Jacobian J = (1 + Xx)(1 + Zz) - Xz Zx (Zx = Xz).
    const T xx = 1 + f[kFieldXx];
    const T zz = 1 + f[kFieldZz];
    const T xz = f[kFieldXz];
    const T jacobian = xx * zz - xz * xz;
    if ((fields & kJacobian) != 0U) {
        out.jacobian[i] = static_cast<float>(jacobian);
    }
    if ((fields & kNormals) != 0U) {
        const T yx = f[kFieldYx];
        const T yz = f[kFieldYz];
        const T n0 = yz * xz - zz * yx;
        const T n2 = xz * yx - yz * xx;
        const T length = std::sqrt(n0 * n0 + jacobian * jacobian + n2 * n2);
        const T inv = length > 0 ? 1 / length : 0;
        out.nx[i] = static_cast<float>(n0 * inv);
        out.ny[i] = length > 0 ? static_cast<float>(jacobian * inv) : 1.0F;
        out.nz[i] = static_cast<float>(n2 * inv);
    }
}

} // namespace seastate::core::detail
