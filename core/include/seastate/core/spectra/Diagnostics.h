// Integral properties of a sea: significant wave heights, periods, energy and steepness.
#pragma once

#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Spectrum.h>

#include <vector>

namespace seastate::core {

/// Variance of a component set, sum a^2 / 2 (m^2): the paper's wave energy per unit rho g.
double componentVariance(const std::vector<WaveComponent>& components);
/// Hs = 4 sqrt(variance) (m).
double significantHeight(double variance);
/// Steepness sum of a k over the components (dimensionless).
double steepnessSum(const std::vector<WaveComponent>& components);
/// Energy-weighted mean direction atan2(sum a^2 sin theta, sum a^2 cos theta) (rad, in
/// [-pi, pi)); NaN when the components carry no energy.
double meanDirection(const std::vector<WaveComponent>& components);

/// Sea-water density used for energy densities (kg/m^3).
inline constexpr double kSeaWaterDensity = 1025.0;

struct SeaDiagnostics {
    double hsFull = 0.0;        ///< 4 sqrt(m0) of the whole spectrum (m)
    double hsBand = 0.0;        ///< 4 sqrt(integral of S over the simulated band) (m)
    double hsComponents = 0.0;  ///< 4 sqrt(sum a^2 / 2) (m)
    double peakFrequency = 0.0; ///< w_p (rad/s); +inf for a calm sea
    double tp = 0.0;            ///< peak period 2 pi / w_p (s); 0 for a calm sea
    double tm01 = 0.0;          ///< mean period 2 pi m0 / m1 (s); 0 for a calm sea
    double tm02 = 0.0;          ///< zero-crossing period 2 pi sqrt(m0 / m2) (s); 0 for a calm sea
    double variance = 0.0;      ///< sum a^2 / 2 of the components (m^2)
    double energy = 0.0;        ///< rho g sum a^2 / 2 (J/m^2), rho = kSeaWaterDensity
    double steepness = 0.0;     ///< sum a k (dimensionless)
    int componentCount = 0;
};

/// Hs / h above which a sea is breaking-limited: the largest of ~1000 Rayleigh waves is about
/// 1.86 Hs (Longuet-Higgins 1952), and waves break at H = 0.78 h (McCowan 1894; the gamma of
/// Battjes and Janssen 1978), so Hs > 0.78 / 1.86 h = 0.42 h means the highest waves break
/// (measured saturated surf zones: Hrms / h = 0.42, Thornton and Guza 1983, i.e. Hs / h = 0.59).
inline constexpr double kBreakingHsOverDepth = 0.78 / 1.86;
/// k_p h below which the peak wave is a shallow-water wave (h < L / 20), where linear (Gerstner)
/// theory no longer describes it well (Dean and Dalrymple 1991, section 3.3).
inline constexpr double kShallowPeakKh = 3.14159265358979323846 / 10.0;

/// Whether a sea is depth-limited, and by which criterion.
struct DepthLimitation {
    bool limited = false;     ///< breaking or shallow (false in deep water)
    bool breaking = false;    ///< Hs / h > kBreakingHsOverDepth
    bool shallow = false;     ///< k_p h < kShallowPeakKh
    double hsOverDepth = 0.0; ///< Hs / h (dimensionless); 0 in deep water
    double peakKh = 0.0;      ///< k_p h (dimensionless); +inf in deep water or a calm sea
};

/// The depth limitation of a sea with significant height hs (m) and peak frequency wPeak (rad/s)
/// on water of the given depth (m, kDeepWater for deep water), with gravity g (m/s^2).
DepthLimitation depthLimitation(double hs, double wPeak, double depth, double gravity);

/// Diagnostics of a steady component set against its spectrum.
SeaDiagnostics diagnose(const ComponentSet& set);
/// Diagnostics of any components (a live wind model's) against a spectrum and its simulated band
/// (rad/s), with gravity g (m/s^2) for the energy.
SeaDiagnostics diagnose(const Spectrum& spectrum, const FrequencyBand& band,
                        const std::vector<WaveComponent>& components, double gravity);

} // namespace seastate::core
