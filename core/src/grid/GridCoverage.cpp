// The grid's coverage of the longest waves of a run: the longest peak wavelength of the winds up
// to a time against the side of the grid's outermost level (docs/export.md).
#include <seastate/core/common/Angles.h>
#include <seastate/core/grid/GridCoverage.h>
#include <seastate/core/grid/GridSpacing.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/session/SeaSession.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Dispersion.h>
#include <seastate/core/spectra/Spectrum.h>
#include <seastate/core/wind/WindSchedule.h>

#include <cmath>
#include <string>

namespace seastate::core {
namespace {

/// Peak wavelength (m) of a steady sea, 0 when it has no peak (calm).
double peakWavelength(const SeaParams& sea) {
    if (sea.spectrum != SpectrumModel::Measured && !(sea.windSpeed > 0.0)) {
        return 0.0;
    }
    const double wp = makeSpectrum(sea.spectrumParams())->peakFrequency();
    if (!(wp > 0.0) || !std::isfinite(wp)) {
        return 0.0;
    }
    return kTwoPi / waveNumber(wp, sea.gravity, sea.depth);
}

/// The longest peak wavelength of the winds from t = 0 to `until` (s): at every schedule point up
/// to then and at `until` itself (a ramp may be under way); sets `when` to its wind's time and
/// `longestSea` to its steady sea.
double longestPeakWavelength(const Scenario& scenario, double until, double& when,
                             SeaParams& longestSea) {
    const WindSchedule schedule(scenario.wind);
    double longest = 0.0;
    const auto consider = [&](double time, double speed, const std::string& record) {
        SeaParams sea = scenario.seaParams(speed, 0.0);
        if (sea.spectrum == SpectrumModel::Measured) {
            sea.measured = scenario.measured.find(record);
        }
        const double wavelength =
            sea.measured || sea.spectrum != SpectrumModel::Measured ? peakWavelength(sea) : 0.0;
        if (wavelength > longest) {
            longest = wavelength;
            when = time;
            longestSea = sea;
        }
    };
    std::string record;
    for (const WindPoint& point : scenario.wind) {
        if (point.time > until) {
            break;
        }
        record = point.record;
        consider(point.time, point.speed, record);
    }
    consider(until, schedule.at(until).speed, record);
    return longest;
}

/// Side of the outermost level (m): M d 2^(L-1), d the grid's spacing or the automatic one as
/// SeaSession chooses it: for a grid that follows the sea, the spacing of the steady sea `sea`
/// with peak wavelength `wavelength` (m); otherwise the one for the scenario's highest band
/// frequency.
double gridSide(const Scenario& scenario, const GridSettings& grid, bool followsSea,
                const SeaParams& sea, double wavelength) {
    double spacing = grid.spacing;
    if (!(spacing > 0.0)) {
        const double wMax = sea.spectrum == SpectrumModel::Measured
                                ? (sea.measured ? sea.measured->bins.back().wHigh : 0.0)
                                : simulatedBand(sea).wMax;
        spacing = followsSea && wMax > 0.0
                      ? seaSpacing(wMax, wavelength, scenario.sea.gravity, grid.cells, grid.levels)
                      : automaticSpacing(highestSimulatedFrequency(scenario), scenario.sea.gravity);
    }
    return grid.cells * spacing * std::ldexp(1.0, grid.levels - 1);
}

} // namespace

GridCoverage gridCoverage(const Scenario& scenario, const GridSettings& grid, double until,
                          bool followsSea) {
    GridCoverage c;
    SeaParams longestSea = scenario.seaParams(scenario.wind.front().speed, 0.0);
    c.peakWavelength = longestPeakWavelength(scenario, until, c.peakWavelengthTime, longestSea);
    c.gridSide = gridSide(scenario, grid, followsSea, longestSea, c.peakWavelength);
    return c;
}

} // namespace seastate::core
