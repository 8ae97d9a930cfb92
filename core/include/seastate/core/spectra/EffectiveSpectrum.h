// The frequency spectrum a set of components actually carries, for comparing a live (transient)
// component set with the spectrum of its wind.
#pragma once

#include <seastate/core/spectra/WaveComponent.h>

#include <vector>

namespace seastate::core {

/// The effective spectrum at one frequency.
struct EffectiveSpectrumPoint {
    double w = 0.0;       ///< frequency (rad/s)
    double density = 0.0; ///< S_eff(w) = sum over the components at w of a^2 / (2 dw) (m^2 s/rad)
    int components = 0;   ///< how many components share this frequency
    /// The bin width (rad/s) of the point's components (the widest, should components of two
    /// frequency grids share a frequency): the point's cell is [w - dw/2, w + dw/2], over which
    /// its density is what the components carry, so the cells drawn as steps show the set's
    /// spectrum without gaps during a change (kept components on the old grid, new on the new).
    double dw = 0.0;
};

/// S_eff(w_i) = sum_j a_ij^2 / (2 dw_ij) over the components at frequency w_i (each with its own
/// bin width), the inverse of eq. 6 summed over directions: for a steady set with normalised
/// direction weights it equals S(w_i). Components whose bin frequencies (binFrequency: the bin
/// centre also when w is drawn inside the bin) agree to 1e-9 relative share a point; points come in
/// increasing w. Components with dw <= 0 are ignored.
std::vector<EffectiveSpectrumPoint> effectiveSpectrum(const std::vector<WaveComponent>& components);

} // namespace seastate::core
