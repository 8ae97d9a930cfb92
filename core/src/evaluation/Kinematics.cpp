// Linear wave kinematics below the surface: velocity, local acceleration and dynamic pressure at
// fixed points (Eulerian) and of particles (Lagrangian), from the surface's components.
#include "common/Validate.h"

#include <seastate/core/evaluation/Kinematics.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace seastate::core {
namespace {

/// The three depth factors of linear theory at height y (m) for wave number k (rad/m):
///   horizontal = cosh k(y+h) / sinh kh,  vertical = sinh k(y+h) / sinh kh,
///   pressure = cosh k(y+h) / cosh kh,
/// all e^{k y} in deep water. Written with e^{k y} and e^{-k(y+2h)} (<= 1 for y >= -h), so that
/// no cosh overflows for large k h and the deep-water limit is reached smoothly.
struct DepthFactors {
    double horizontal = 1.0;
    double vertical = 1.0;
    double pressure = 1.0;
};

DepthFactors depthFactors(double k, double y, double depth) {
    const double rising = std::exp(k * y);
    if (std::isinf(depth)) {
        return {rising, rising, rising};
    }
    const double falling = std::exp(-k * (y + 2.0 * depth));
    const double sinhScale = -std::expm1(-2.0 * k * depth); // 1 - e^{-2kh} = 2 e^{-kh} sinh kh
    const double coshScale = 1.0 + std::exp(-2.0 * k * depth);
    return {(rising + falling) / sinhScale, (rising - falling) / sinhScale,
            (rising + falling) / coshScale};
}

double phaseOf(const WaveComponent& c, double x, double z, double t) {
    return c.k * (x * std::cos(c.theta) + z * std::sin(c.theta)) - c.w * t + c.phase;
}

void requireFiniteNamed(const char* name, double value) {
    if (!std::isfinite(value)) {
        detail::fail(std::string("kinematics: ") + name, "a finite number", value);
    }
}

} // namespace

Kinematics::Kinematics(std::vector<WaveComponent> components, const KinematicsParams& params)
    : m_components(std::move(components)), m_params(params) {
    detail::requireIn("kinematics: gravity (m/s^2)", params.gravity, limits::kGravity);
    if (!(params.depth > 0.0)) {
        detail::fail("kinematics: depth (m)", "> 0 (or infinite for deep water)", params.depth);
    }
    detail::requireIn("kinematics: density (kg/m^3)", params.density, kDensityRange);
    detail::requireInRange("kinematics: choppiness", params.choppiness, 0.0, 10.0, "in [0, 10]");
    for (std::size_t i = 0; i < m_components.size(); ++i) {
        const WaveComponent& c = m_components[i];
        const std::string name = "kinematics: component " + std::to_string(i) + "'s ";
        detail::requireNonNegative(name + "amplitude (m)", c.amplitude);
        detail::requireNonNegative(name + "w (rad/s)", c.w);
        detail::requireNonNegative(name + "k (rad/m)", c.k);
        detail::requireFinite(name + "theta (rad)", c.theta);
        detail::requireFinite(name + "phase (rad)", c.phase);
        if (c.amplitude == 0.0) {
            continue;
        }
        // u = a w cosh/sinh and p_d = rho g a cosh/cosh describe one potential only when
        // w^2 = g k tanh(k h): components of another depth or gravity would be silently wrong.
        const double tanhKh = std::isinf(params.depth) ? 1.0 : std::tanh(c.k * params.depth);
        const double w2 = params.gravity * c.k * tanhKh;
        if (!(c.k > 0.0) || !(std::abs(c.w * c.w - w2) <= 1e-6 * c.w * c.w)) {
            throw std::invalid_argument(
                name + "k = " + detail::formatValue(c.k) + " rad/m does not satisfy w^2 = g k " +
                "tanh(k h) for w = " + detail::formatValue(c.w) +
                " rad/s, g = " + detail::formatValue(params.gravity) + " m/s^2 and depth " +
                detail::formatValue(params.depth) + " m (give the sea's gravity and depth)");
        }
    }
}

KinematicsSample Kinematics::atPoint(double x, double y, double z, double t) const {
    requireFiniteNamed("x (m)", x);
    requireFiniteNamed("y (m)", y);
    requireFiniteNamed("z (m)", z);
    requireFiniteNamed("t (s)", t);
    const double h = m_params.depth;
    if (y < -h) {
        throw std::invalid_argument(
            "kinematics: y = " + detail::formatValue(y) +
            " m is below the bed (y must be >= -depth = " + detail::formatValue(-h) + " m)");
    }
    KinematicsSample s;
    s.position = {x, y, z};
    for (const WaveComponent& c : m_components) {
        s.elevation += c.amplitude * std::cos(phaseOf(c, x, z, t));
    }
    if (y > s.elevation) {
        s.wet = false; // in the air above the local surface
        return s;
    }
    // Wheeler maps the wetted column [-h, eta] onto linear theory's [-h, 0].
    double level = y;
    if (m_params.wheeler) {
        level = std::isinf(h) ? y - s.elevation : h * (y - s.elevation) / (h + s.elevation);
    }
    const double rhoG = m_params.density * m_params.gravity;
    for (const WaveComponent& c : m_components) {
        if (c.amplitude == 0.0) {
            continue;
        }
        const double p = phaseOf(c, x, z, t);
        const double cosP = std::cos(p);
        const double sinP = std::sin(p);
        const DepthFactors f = depthFactors(c.k, level, h);
        const double aw = c.amplitude * c.w;
        const double aw2 = aw * c.w;
        const double horizontal = aw * f.horizontal * cosP;      // d/dt of -a Ch sin p
        const double horizontalRate = aw2 * f.horizontal * sinP; // its time derivative
        s.velocity[0] += std::cos(c.theta) * horizontal;
        s.velocity[1] += aw * f.vertical * sinP;
        s.velocity[2] += std::sin(c.theta) * horizontal;
        s.acceleration[0] += std::cos(c.theta) * horizontalRate;
        s.acceleration[1] -= aw2 * f.vertical * cosP;
        s.acceleration[2] += std::sin(c.theta) * horizontalRate;
        s.dynamicPressure += rhoG * c.amplitude * f.pressure * cosP;
    }
    return s;
}

KinematicsSample Kinematics::ofParticle(double x0, double y0, double z0, double t) const {
    requireFiniteNamed("x0 (m)", x0);
    requireFiniteNamed("y0 (m)", y0);
    requireFiniteNamed("z0 (m)", z0);
    requireFiniteNamed("t (s)", t);
    const double h = m_params.depth;
    if (y0 > 0.0 || y0 < -h) {
        throw std::invalid_argument(
            "kinematics: y0 = " + detail::formatValue(y0) +
            " m is not a rest depth in the water (y0 must be in [-depth, 0] = [" +
            detail::formatValue(-h) + ", 0] m)");
    }
    const double lambda = m_params.choppiness;
    const double rhoG = m_params.density * m_params.gravity;
    KinematicsSample s;
    s.position = {x0, y0, z0};
    for (const WaveComponent& c : m_components) {
        if (c.amplitude == 0.0) {
            continue;
        }
        const double p = phaseOf(c, x0, z0, t);
        const double cosP = std::cos(p);
        const double sinP = std::sin(p);
        const DepthFactors f = depthFactors(c.k, y0, h);
        const double a = c.amplitude;
        const double aw = a * c.w;
        const double aw2 = aw * c.w;
        // Displacement (eq. 5 with the depth factors): -lambda e a Ch sin p, a Sh cos p.
        const double along = -lambda * a * f.horizontal * sinP;
        s.position[0] += std::cos(c.theta) * along;
        s.position[1] += a * f.vertical * cosP;
        s.position[2] += std::sin(c.theta) * along;
        // Its time derivatives (dp/dt = -w).
        const double alongRate = lambda * aw * f.horizontal * cosP;
        const double alongRate2 = lambda * aw2 * f.horizontal * sinP;
        s.velocity[0] += std::cos(c.theta) * alongRate;
        s.velocity[1] += aw * f.vertical * sinP;
        s.velocity[2] += std::sin(c.theta) * alongRate;
        s.acceleration[0] += std::cos(c.theta) * alongRate2;
        s.acceleration[1] -= aw2 * f.vertical * cosP;
        s.acceleration[2] += std::sin(c.theta) * alongRate2;
        // Linear theory: p + rho g y at the particle equals p_d at its rest position to first
        // order (the hydrostatic change over the displacement cancels).
        s.dynamicPressure += rhoG * a * f.pressure * cosP;
    }
    s.elevation = s.position[1] - y0;
    return s;
}

} // namespace seastate::core
