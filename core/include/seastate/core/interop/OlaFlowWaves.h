// olaFlow's irregular wave generation: the `waveDict` of waveType irregular (docs/interop.md).
#pragma once

#include <seastate/core/interop/ToolWaves.h>

#include <string>
#include <vector>

namespace seastate::core {

/// The gravity olaFlow computes its wave lengths with (m/s^2): StokesIFun's fixed G.
inline constexpr double kOlaFlowGravity = 9.81;

/// olaFlow's wave length (m) for period `period` (s) on depth `depth` (m), its own way:
/// L = L0 tanh(2 pi h / L) iterated 100 times from L0 = g T^2 / (2 pi), g = 9.81.
double olaFlowWaveLength(double depth, double period);

/// `constant/waveDict` for olaFlow: waveType irregular with flat lists wavePeriods (s),
/// waveHeights (m, H = 2 a), wavePhases (rad) and waveDirs (deg). olaFlow sums
///   eta = sum H/2 cos(kx X + ky Y - w t + phase),  (kx, ky) = k (cos dir, sin dir),
/// SeaState's convention, so phase = phi and dir = the heading. Throws std::invalid_argument
/// for fewer than two components (olaFlow refuses one).
std::string olaFlowWaveDict(const std::vector<ToolWave>& waves);

} // namespace seastate::core
