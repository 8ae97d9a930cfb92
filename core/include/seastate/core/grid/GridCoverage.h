// Whether a view grid covers the longest waves of a run: the side of the grid's outermost level
// against the longest peak wavelength of the scenario's winds up to a time (docs/export.md).
#pragma once

#include <seastate/core/session/Scenario.h>

namespace seastate::core {

/// The grid's side and the longest peak wavelength of a run.
struct GridCoverage {
    /// Side of the grid's outermost level (m); for a grid that follows the sea, its side at the
    /// wind of peakWavelength (seaSpacing for that wind's steady sea).
    double gridSide = 0.0;
    /// The longest peak wavelength (m) of the winds from t = 0 to the time asked for (0 for a
    /// calm sea throughout), and the time (s) of the wind that gives it.
    double peakWavelength = 0.0;
    double peakWavelengthTime = 0.0;
    /// Whether the grid covers less than two peak wavelengths at some time of the run.
    bool tooSmall() const { return gridSide < 2.0 * peakWavelength; }
};

/// The coverage of `grid` (in place of the scenario's own) for a run of `scenario` from t = 0 to
/// `until` (s); `followsSea` says whether an automatic spacing follows the sea
/// (SessionParams::gridFollowsSea). Values must be in range (after the scenario's validation).
GridCoverage gridCoverage(const Scenario& scenario, const GridSettings& grid, double until,
                          bool followsSea);

} // namespace seastate::core
