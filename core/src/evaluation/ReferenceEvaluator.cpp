// Reference evaluation of seed paper eq. 5 and its analytic derivatives, in double.
#include <seastate/core/evaluation/ReferenceEvaluator.h>

#include <cmath>

namespace seastate::core {

SurfaceSample evaluateReference(const std::vector<WaveComponent>& components, double x0, double z0,
                                double t, double choppiness) {
    SurfaceSample s;
    for (const WaveComponent& c : components) {
        const double cosTheta = std::cos(c.theta);
        const double sinTheta = std::sin(c.theta);
        const double kx = c.k * cosTheta; // dp/dx0
        const double kz = c.k * sinTheta; // dp/dz0
        const double p = kx * x0 + kz * z0 - c.w * t + c.phase;
        const double sinP = std::sin(p);
        const double cosP = std::cos(p);
        const double horizontal = choppiness * c.amplitude * c.horizontalScale; // a coth(k h)

        s.dx -= horizontal * cosTheta * sinP;
        s.dy += c.amplitude * cosP;
        s.dz -= horizontal * sinTheta * sinP;

        s.dXdx0 -= horizontal * cosTheta * kx * cosP;
        s.dXdz0 -= horizontal * cosTheta * kz * cosP;
        s.dYdx0 -= c.amplitude * kx * sinP;
        s.dYdz0 -= c.amplitude * kz * sinP;
        s.dZdx0 -= horizontal * sinTheta * kx * cosP;
        s.dZdz0 -= horizontal * sinTheta * kz * cosP;
    }
    // Tangents of the displaced surface along x0 and z0; their cross product tz x tx points up.
    const double tx[3] = {1.0 + s.dXdx0, s.dYdx0, s.dZdx0};
    const double tz[3] = {s.dXdz0, s.dYdz0, 1.0 + s.dZdz0};
    const double n[3] = {tz[1] * tx[2] - tz[2] * tx[1], tz[2] * tx[0] - tz[0] * tx[2],
                         tz[0] * tx[1] - tz[1] * tx[0]};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (length > 0.0) {
        s.normal = {n[0] / length, n[1] / length, n[2] / length};
    }
    s.jacobian = (1.0 + s.dXdx0) * (1.0 + s.dZdz0) - s.dXdz0 * s.dZdx0;
    return s;
}

} // namespace seastate::core
