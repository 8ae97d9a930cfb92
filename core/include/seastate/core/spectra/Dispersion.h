// Linear dispersion relation of surface gravity waves (no surface tension).
#pragma once

#include <limits>

namespace seastate::core {

/// Water depth meaning "deep water" (m).
inline constexpr double kDeepWater = std::numeric_limits<double>::infinity();

/// Wave number k (rad/m) of angular frequency w (rad/s) on water of the given depth (m):
/// the root of w^2 = g k tanh(k depth) (seed paper section 3.1.3), by Newton's method to 1e-12
/// relative; depth = kDeepWater gives k = w^2 / g. w = 0 gives 0.
/// Throws std::invalid_argument for w < 0, g <= 0, depth <= 0 or non-finite w, g.
double waveNumber(double w, double gravity, double depth = kDeepWater);

/// Wavelength L = 2 pi / k (m) of angular frequency w (rad/s) on water of the given depth (m),
/// k from waveNumber; deep water gives 2 pi g / w^2. 0 for no wave (w <= 0 or not finite: a
/// calm sea's peak). Throws std::invalid_argument as waveNumber for g or depth.
double wavelength(double w, double gravity, double depth = kDeepWater);

} // namespace seastate::core
