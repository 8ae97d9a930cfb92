// Linear dispersion relation w^2 = g k tanh(k D), solved for k.
#include "common/Validate.h"

#include <seastate/core/common/Angles.h>
#include <seastate/core/spectra/Dispersion.h>

#include <cmath>
#include <stdexcept>

namespace seastate::core {

double waveNumber(double w, double gravity, double depth) {
    detail::requireNonNegative("angular frequency (rad/s)", w);
    detail::requirePositive("gravity (m/s^2)", gravity);
    if (!(depth > 0.0)) {
        detail::fail("depth (m)", "> 0 (or infinite for deep water)", depth);
    }
    const double deep = w * w / gravity;
    if (std::isinf(depth) || w == 0.0) {
        return deep;
    }
    // Start from Guo's (2002) explicit approximation (within 0.75 %) and refine with Newton on
    // f(k) = g k tanh(k D) - w^2; a handful of steps reach 1e-12 relative.
    const double x = w * std::sqrt(depth / gravity);
    double k = deep / std::pow(1.0 - std::exp(-std::pow(x, 2.5)), 0.4);
    for (int iteration = 0; iteration < 100; ++iteration) {
        const double kd = k * depth;
        const double t = std::tanh(kd);
        const double f = gravity * k * t - w * w;
        const double df = gravity * (t + kd * (1.0 - t * t));
        const double step = f / df;
        k -= step;
        if (std::abs(step) <= 1e-14 * k) {
            break;
        }
    }
    return k;
}

double wavelength(double w, double gravity, double depth) {
    if (!(w > 0.0) || !std::isfinite(w)) {
        return 0.0;
    }
    return 2.0 * kPi / waveNumber(w, gravity, depth);
}

} // namespace seastate::core
