// Integral properties of a sea: significant wave heights, periods, energy and steepness.
#pragma once

#include <seastate/core/ComponentSet.h>
#include <seastate/core/Spectrum.h>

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

/// Diagnostics of a steady component set against its spectrum.
SeaDiagnostics diagnose(const ComponentSet& set);

} // namespace seastate::core
