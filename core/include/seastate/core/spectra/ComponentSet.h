// The steady-state component set of a sea (seed paper section 3.1): frequencies, directions,
// amplitudes (eq. 6), wave numbers and phases.
#pragma once

#include <seastate/core/spectra/SeaParams.h>
#include <seastate/core/spectra/WaveComponent.h>

#include <vector>

namespace seastate::core {

/// Discrete direction bins of eq. 7 around a wind direction, with their normalised weights.
struct DirectionBins {
    double dtheta = 0.0;          ///< pi / m (rad)
    std::vector<double> relative; ///< theta_j - W = -pi/2 + dtheta (j - 0.5), j = 1..m (rad)
    std::vector<double> weights;  ///< D(theta_j) dtheta times the normalisation factor
    double normalisation = 1.0;   ///< factor applied so that sum(weights) = 1 (1 if not normalised)
};

/// Direction bins for m directions under a spreading model: weights D(theta_j) dtheta, rescaled to
/// sum 1 when the model asks for it (m = 1 would otherwise double the energy; see DESIGN 2.6).
DirectionBins directionBins(const Spreading& spreading, int directions);

/// Amplitude of eq. 6: a = sqrt(2 S(w) D(theta) dw dtheta), with D dtheta given as the direction
/// weight (already normalised). (m)
double componentAmplitude(const Spectrum& spectrum, double w, double dw, double directionWeight);

/// FrequencySampling::Periodic for one bin [wLow, wHigh) (rad/s) of `count` components: each gets
/// its own integer multiple of 2 pi / period (period in s) inside the bin, chosen without
/// replacement by one draw from `draws` per component. Throws std::invalid_argument naming the
/// period it needs when the bin holds fewer than `count` multiples. (rad/s)
std::vector<double> periodicFrequencies(double wLow, double wHigh, int count, double period,
                                        PhaseSource& draws);

/// Share of the spectrum's variance m0 below which a JONSWAP sea leaves the table's band.
inline constexpr double kMinBandEnergyShare = 0.95;

/// The band a sea simulates: the override if given; else the sea-state table's band for the wind,
/// except for a JONSWAP sea whose components on that band would carry less than
/// kMinBandEnergyShare of its m0 (a short fetch puts the peak above the band; a capped, fully
/// developed one can put a narrow peak between coarse bins): then the band follows the peak, from
/// 0.7 w_p to about 3 w_p with bins of min(table step, w_p / 20) (at most 200). Throws
/// std::invalid_argument for invalid parameters.
FrequencyBand simulatedBand(const SeaParams& params);

/// A steady sea: its parameters, the band used, and the n * m components (frequency-major:
/// component i * m + j has frequency bin i and direction bin j).
struct ComponentSet {
    SeaParams params;
    int seaStateClass =
        0; ///< class number of the table for the wind (also when the band is overridden)
    FrequencyBand band;
    std::vector<WaveComponent> components;
};

/// Builds the component set: w_i at bin centres, theta_j by eq. 7 around params.direction,
/// amplitudes by eq. 6, k by the dispersion relation, phases from PhaseSource(params.seed) in
/// component order. Throws std::invalid_argument when params are invalid.
ComponentSet buildComponents(const SeaParams& params);

} // namespace seastate::core
