// One Gerstner wave component and the deterministic phase source shared by everything that
// creates components.
#pragma once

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
};

/// Uniform phases in [0, 2 pi) from std::mt19937_64, mapped from the raw 64-bit output by hand
/// (the top 53 bits times 2^-53), so a seed gives the same phases with any standard library.
class PhaseSource {
public:
    explicit PhaseSource(std::uint64_t seed) : m_engine(seed) {}
    /// Next phase (rad) in [0, 2 pi).
    double next();

private:
    std::mt19937_64 m_engine;
};

} // namespace seastate::core
