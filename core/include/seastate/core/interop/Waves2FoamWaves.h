// waves2Foam's `irregular` wave theory: the inlet coefficients of waveProperties
// (docs/interop.md).
#pragma once

#include <seastate/core/interop/ToolWaves.h>

#include <string>
#include <vector>

namespace seastate::core {

/// The `inletCoeffs` dictionary for waves2Foam's waveProperties (waveType irregular): N, depth
/// (m), Tsoft 0, and the vectors amplitude (m), frequency (Hz), phaselag (rad) and waveNumber
/// (rad/m, (kx ky 0), Z up). waves2Foam sums
///   eta = sum amplitude cos(2 pi frequency t - k . x + phaselag),
/// so phaselag = -phi. Throws std::invalid_argument for no component or a depth not > 0.
std::string waves2FoamInletCoeffs(const std::vector<ToolWave>& waves, double depth);

} // namespace seastate::core
