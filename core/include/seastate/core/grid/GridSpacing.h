// How the automatic finest grid spacing follows the sea: fine enough for the shortest simulated
// wave, coarse enough that the grid covers several peak wavelengths, and re-chosen with hysteresis
// as the sea grows or calms (docs/grid.md, "Automatic spacing").
#pragma once

#include <seastate/core/spectra/WaveComponent.h>

#include <vector>

namespace seastate::core {

/// Peak wavelengths the grid's outer square covers when an automatic spacing is chosen.
constexpr double kCoveredPeakWavelengths = 4.0;
/// Factor by which the spacing a sea wants may differ from the grid's before it is re-chosen:
/// with kCoveredPeakWavelengths = 4 the grid still covers two peak wavelengths when the sea's peak
/// wavelength has doubled since, and keeps 4 vertices on its shortest wave when that has halved.
constexpr double kSpacingHysteresis = 2.0;

/// The automatic finest spacing d (m) of a grid of `cells` M and `levels` L for a sea whose
/// highest simulated frequency is wMax (rad/s) and whose peak wavelength is `peakWavelength` (m,
/// 0 for none):
///   d = clamp(max(lambda_min / 8, 4 lambda_p / (M 2^(L-1))), kAutoSpacingMin, kAutoSpacingMax)
/// with lambda_min = 2 pi g / wMax^2 (automaticSpacing). So the outer square M d 2^(L-1) covers
/// kCoveredPeakWavelengths peak wavelengths unless the clamp binds. gravity in m/s^2.
/// Throws std::invalid_argument when wMax or gravity is not finite and > 0, peakWavelength is
/// negative or not finite, or cells or levels < 1.
double seaSpacing(double wMax, double peakWavelength, double gravity, int cells, int levels);

/// Whether a grid of spacing `current` (m) must be re-chosen for a sea that wants `wanted` (m):
/// their ratio lies beyond kSpacingHysteresis either way. False when either is not > 0.
bool spacingNeedsRechoice(double current, double wanted);

/// The peak frequency (rad/s) of what a set of components carries, robust to the flat tops of a
/// growing sea: w_p = sum w_i S_i^4 / sum S_i^4 over the points of effectiveSpectrum (Young 1995,
/// "The determination of confidence limits associated with estimates of the spectral peak
/// frequency", Ocean Engineering 22). 0 when no component carries energy.
double livePeakFrequency(const std::vector<WaveComponent>& components);

} // namespace seastate::core
