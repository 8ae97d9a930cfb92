// The linear sea of a component set in the frame the engineering tools share (OpenFAST, WEC-Sim,
// olaFlow, waves2Foam): right-handed, Z up, X = SeaState's x, Y = -z (docs/interop.md).
#pragma once

#include <seastate/core/spectra/WaveComponent.h>

#include <vector>

namespace seastate::core {

/// One linear component in the tools' frame. With SeaState's own phase convention it gives
///   eta(X, Y, t) = a cos(k (X cos b + Y sin b) - w t + phi),   b = headingDeg (deg),
/// which is SeaState's linear elevation sum a cos(k (x cos theta + z sin theta) - w t + phi) at
/// x = X, z = -Y: the frame maps theta to the heading b = -theta.
struct ToolWave {
    double w = 0.0;          ///< angular frequency (rad/s)
    double k = 0.0;          ///< wave number (rad/m)
    double amplitude = 0.0;  ///< a (m)
    double headingDeg = 0.0; ///< direction of travel from +X toward +Y (deg), in (-180, 180]
    double phase = 0.0;      ///< phi (rad) in [0, 2 pi), SeaState's convention (above)
};

/// The tools' heading (deg, in (-180, 180]) of a SeaState direction theta (rad, from +x toward
/// +z): b = -theta, since Y = -z.
double toolHeadingDeg(double theta);

/// An angle (rad) wrapped to [0, 2 pi).
double wrapPhase(double phase);

/// The components as seen by a tool whose time 0 is SeaState's time `timeOrigin` (s): phases
/// phi - w timeOrigin, so that the tool's sea at its t is SeaState's at timeOrigin + t.
/// Components with a = 0 are left out (a tool has nothing to do with them).
std::vector<ToolWave> toolWaves(const std::vector<WaveComponent>& components, double timeOrigin);

/// The linear elevation of `waves` at (X, Y) (m) and time t (s) in the tools' frame (m).
double toolElevation(const std::vector<ToolWave>& waves, double x, double y, double t);

} // namespace seastate::core
