// The frequency spectrum a set of components actually carries, for comparing a live (transient)
// component set with the spectrum of its wind.
#pragma once

#include <seastate/core/WaveComponent.h>

#include <vector>

namespace seastate::core {

/// The effective spectrum at one frequency.
struct EffectiveSpectrumPoint {
    double w = 0.0;       ///< frequency (rad/s)
    double density = 0.0; ///< S_eff(w) = sum over the components at w of a^2 / (2 dw) (m^2 s/rad)
    int components = 0;   ///< how many components share this frequency
};

/// S_eff(w_i) = sum_j a_ij^2 / (2 dw_ij) over the components at frequency w_i (each with its own
/// bin width), the inverse of eq. 6 summed over directions: for a steady set with normalised
/// direction weights it equals S(w_i). Components whose bin frequencies (binFrequency: the bin
/// centre also when w is drawn inside the bin) agree to 1e-9 relative share a point; points come in
/// increasing w. Components with dw <= 0 are ignored.
std::vector<EffectiveSpectrumPoint> effectiveSpectrum(const std::vector<WaveComponent>& components);

} // namespace seastate::core
