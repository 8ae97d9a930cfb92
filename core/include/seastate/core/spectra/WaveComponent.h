// One Gerstner wave component and the deterministic phase source shared by everything that
// creates components.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace seastate::core {

/// One component of the sum of seed paper eq. 5, in absolute terms.
struct WaveComponent {
    double w = 0.0;         ///< angular frequency (rad/s)
    double theta = 0.0;     ///< propagation direction, from +x toward +z (rad)
    double k = 0.0;         ///< wave number (rad/m)
    double phase = 0.0;     ///< initial phase phi in [0, 2 pi) (rad)
    double amplitude = 0.0; ///< a (m)
    double dw = 0.0;        ///< width of its frequency bin (rad/s)
    double dtheta = 0.0;    ///< width of its direction bin (rad)
    /// The centre (or tabulated frequency) of its frequency bin (rad/s): equal to w with
    /// bin-centre sampling, the bin's frequency when w is drawn inside the bin. 0 = w.
    double wBin = 0.0;
    /// Horizontal over vertical semi-axis of the surface orbit (dimensionless): coth(k h) on water
    /// of depth h (linear theory, e.g. Dean and Dalrymple 1991, section 4.5), 1 in deep water.
    /// The evaluators scale the horizontal displacement and its derivatives by it.
    double horizontalScale = 1.0;
};

/// coth(k h), the horizontal over vertical orbit semi-axis at the surface for wave number k
/// (rad/m) and depth h (m); 1 for deep water (h infinite, or k h > 20 where it is 1 to 1e-17).
inline double orbitHorizontalScale(double k, double depth) {
    const double kh = k * depth;
    return !(kh < 20.0) || k <= 0.0 ? 1.0 : 1.0 / std::tanh(kh);
}

/// The frequency that identifies a component's bin (rad/s): wBin, or w when wBin is not set.
inline double binFrequency(const WaveComponent& c) {
    return c.wBin > 0.0 ? c.wBin : c.w;
}

/// Seed of the stream of in-bin frequency draws for a sea's seed: a separate stream, so that a
/// seed gives the same phases whichever frequency sampling is chosen.
inline std::uint64_t frequencySeed(std::uint64_t seed) {
    return seed ^ 0x9E3779B97F4A7C15ULL; // 2^64 / golden ratio
}

/// Uniform phases in [0, 2 pi) from std::mt19937_64, mapped from the raw 64-bit output by hand
/// (the top 53 bits times 2^-53), so a seed gives the same phases with any standard library.
class PhaseSource {
public:
    explicit PhaseSource(std::uint64_t seed) : m_engine(seed) {}
    /// Next phase (rad) in [0, 2 pi).
    double next();
    /// Next uniform number in [0, 1), the same mapping as next() (top 53 bits times 2^-53).
    double nextUnit();

private:
    std::mt19937_64 m_engine;
};

} // namespace seastate::core
