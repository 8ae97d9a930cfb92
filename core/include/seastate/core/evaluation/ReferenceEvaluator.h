// The plain double-precision evaluation of seed paper eq. 5 at one rest point: the ground truth
// every fast evaluator is tested against. Written for clarity, not speed.
#pragma once

#include <seastate/core/spectra/WaveComponent.h>

#include <array>
#include <vector>

namespace seastate::core {

/// The surface at one rest point (x0, z0) and time t.
struct SurfaceSample {
    double dx = 0.0, dy = 0.0, dz = 0.0; ///< displacement from the rest point (m); dy is the height
    /// Derivatives of the displacement with respect to the rest position (dimensionless):
    /// dXdx0 = d(dx)/dx0 and so on.
    double dXdx0 = 0.0, dXdz0 = 0.0, dYdx0 = 0.0, dYdz0 = 0.0, dZdx0 = 0.0, dZdz0 = 0.0;
    std::array<double, 3> normal{0.0, 1.0, 0.0}; ///< unit upward surface normal (x, y, z)
    /// Jacobian of the horizontal map (x0, z0) -> (x0 + dx, z0 + dz):
    /// J = (1 + dXdx0)(1 + dZdz0) - dXdz0 dZdx0. J <= 0 marks folding.
    double jacobian = 1.0;
};

/// Evaluates eq. 5 with the initial phase: p = k (x0 cos theta + z0 sin theta) - w t + phi,
///   dx = -lambda sum cos(theta) a q sin p,  dy = sum a cos p,  dz = -lambda sum sin(theta) a q sin
///   p,
/// with choppiness lambda (1 = pure Gerstner) and q = horizontalScale = coth(k h) (1 in deep water:
/// linear theory's surface orbit on finite depth h). x0, z0 (m), t (s).
SurfaceSample evaluateReference(const std::vector<WaveComponent>& components, double x0, double z0,
                                double t, double choppiness = 1.0);

} // namespace seastate::core
