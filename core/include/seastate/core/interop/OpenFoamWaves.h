// The linear sea of a component set as OpenFOAM v1912's `irregularMultiDirectional` wave model
// reads it (libwaveModels, `constant/waveProperties`), with SeaState's phase and direction
// converted to that model's own formula (docs/openfoam.md).
#pragma once

#include <seastate/core/spectra/WaveComponent.h>

#include <string>
#include <vector>

namespace seastate::core {

/// Where and how the sea enters the OpenFOAM case: plain values, checked by the functions below.
struct OpenFoamWaveOptions {
    std::string patch = "inlet";       ///< the inlet patch's name (a word: letters, digits, _ . -)
    std::string alpha = "alpha.water"; ///< the phase fraction field's name
    /// waterDepthRef h (m), > 0: the still water depth above the inlet patch's lowest point. It
    /// must be the sea's depth: every component's k must satisfy w^2 = g k tanh(k h).
    double waterDepth = 1.0;
    double gravity = 9.8; ///< |g| (m/s^2) of the case's constant/g, for the dispersion check
    /// rampTime (s), > 0: v1912 scales the sea by min(t / rampTime, 1). A small value (1e-6 s)
    /// gives SeaState's sea from the first time step; 0 would divide by zero in OpenFOAM.
    double rampTime = 1.0;
    int paddles = 1;               ///< nPaddle, 1 to 100000: spanwise columns of the inlet
    bool activeAbsorption = false; ///< activeAbsorption: corrects U from the measured level
    /// OpenFOAM's global (X, Y) (m) of SeaState's origin (x, z) = (0, 0).
    double originX = 0.0;
    double originY = 0.0;
    double startTime = 0.0; ///< SeaState's time (s) at OpenFOAM's t = 0
};

/// One component in irregularMultiDirectional's terms.
struct OpenFoamWave {
    double period = 0.0;       ///< T = 2 pi / w (s)
    double height = 0.0;       ///< H = 2 a (m)
    double phase = 0.0;        ///< psi in [0, 2 pi) (rad)
    double directionDeg = 0.0; ///< beta (deg) in (-180, 180], from +X toward +Y
};

/// SeaState's components in v1912's formula eta = sum H/2 cos(K (X cos beta + Y sin beta)
/// - 2 pi t / T + psi), X east, Y north, Z up, the inlet's inward normal along +X. SeaState's x is
/// X - originX and its z (south) is originY - Y, so beta = -theta and
/// psi = phi - w startTime - k (originX cos beta + originY sin beta). One row per run of equal
/// consecutive w (a frequency's directions), in the components' order. Throws
/// std::invalid_argument naming the option for an option outside its range, and naming the
/// component when one has a non-finite field, w <= 0, or a k that is not the root of
/// w^2 = g k tanh(k waterDepth) to 1e-6 relative (a sea built for another depth).
std::vector<std::vector<OpenFoamWave>> openFoamWaves(const std::vector<WaveComponent>& components,
                                                     const OpenFoamWaveOptions& options);

/// The complete `constant/waveProperties` file: a FoamFile header, then the patch's dictionary
/// with waveModel irregularMultiDirectional, nPaddle, rampTime, activeAbsorption, waterDepthRef
/// and the nested lists wavePeriods, waveHeights, wavePhases (rad) and waveDirs (deg), each value
/// with 17 significant digits. Throws as openFoamWaves, and for a patch or alpha name that is not
/// an OpenFOAM word.
std::string openFoamWaveProperties(const std::vector<WaveComponent>& components,
                                   const OpenFoamWaveOptions& options);

} // namespace seastate::core
