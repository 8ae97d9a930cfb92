// Angle helpers: degree conversion and wrapping, used wherever directions are compared.
#pragma once

#include <cmath>

namespace seastate::core {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

/// Degrees to radians and back.
constexpr double degToRad(double deg) {
    return deg * (kPi / 180.0);
}
constexpr double radToDeg(double rad) {
    return rad * (180.0 / kPi);
}

/// The angle equal to a modulo 2 pi in [-pi, pi) (rad).
inline double wrapAngle(double a) {
    if (a >= -kPi && a < kPi) {
        return a; // already wrapped: keep every bit
    }
    double r = std::fmod(a + kPi, kTwoPi);
    if (r < 0.0) {
        r += kTwoPi;
    }
    return r - kPi;
}

} // namespace seastate::core
