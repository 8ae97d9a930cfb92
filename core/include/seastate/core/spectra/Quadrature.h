// Adaptive numerical integration for the moments that have no closed form.
#pragma once

#include <functional>

namespace seastate::core {

/// Integral of f over [a, b] by adaptive Gauss-Kronrod (7/15 points), splitting intervals until
/// each one's error estimate is below relTol times the running integral (or absTol).
/// Throws std::invalid_argument for non-finite bounds or a non-finite integrand value.
double integrate(const std::function<double(double)>& f, double a, double b, double relTol = 1e-12,
                 double absTol = 0.0);

} // namespace seastate::core
