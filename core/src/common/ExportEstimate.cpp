// The cost of an export before it starts: frames, size on disk and time from measured per-point
// figures, and the grid's coverage of the longest waves of the run (docs/export.md).
#include <seastate/core/common/Angles.h>
#include <seastate/core/common/ResourceEstimate.h>
#include <seastate/core/grid/GridSpacing.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/session/SeaSession.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Dispersion.h>
#include <seastate/core/spectra/Spectrum.h>
#include <seastate/core/wind/WindSchedule.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

SurfaceDiskBytes surfaceDiskBytes(Compression compression) {
    // Surface files of the default grid (41 473 vertices) of a steady 10 m/s sea with no arrays,
    // Height, Height and Jacobian, Displacement, Normals and the default four: a line in the
    // values per vertex to 1 %. Floats barely compress (zlib 4.8 B per value, lz4 and none the
    // 16/3 of base64); the connectivity does (zlib 29.4 B of 58.7 B in base64).
    switch (compression) {
    case Compression::Zlib:
        return {29.4, 4.8};
    case Compression::Lz4:
        return {50.9, 5.36};
    case Compression::None:
        return {58.5, 5.33};
    }
    return {58.5, 5.33};
}

double componentBytesPerFrame(Compression compression) {
    // components_NNNNNN.vtp per component (measured) plus a components.csv row (92 B of text).
    constexpr double kCsvRow = 92.0;
    switch (compression) {
    case Compression::Zlib:
        return 41.5 + kCsvRow;
    case Compression::Lz4:
        return 67.2 + kCsvRow;
    case Compression::None:
        return 105.6 + kCsvRow;
    }
    return 105.6 + kCsvRow;
}

double writeSecondsPerPoint(Compression compression) {
    // (wall-clock time of 81 frames - of 1 frame) / 80 of `seastate run` on the default grid of
    // a steady 10 m/s sea, less the per-frame and evaluation parts (docs/export.md, "Estimates").
    switch (compression) {
    case Compression::Zlib:
        return 1.1e-6;
    case Compression::Lz4:
        return 2.5e-7;
    case Compression::None:
        return 2.8e-7;
    }
    return 1.1e-6;
}

ExportEstimate estimateExport(const Scenario& scenario, const GridSettings& grid,
                              const ExportPlan& plan) {
    if (plan.frames < 0 || !(plan.firstTime >= 0.0) || !(plan.lastTime >= plan.firstTime)) {
        throw std::invalid_argument("export estimate: frames must be >= 0 and 0 <= firstTime <= "
                                    "lastTime (s)");
    }
    Scenario effective = scenario;
    effective.grid = grid;
    effective.output.arrays = plan.arrays;
    ExportEstimate e;
    e.resources = estimateResources(effective);
    e.frames = plan.frames;
    const double points = e.resources.gridPoints;
    const SurfaceDiskBytes surface = surfaceDiskBytes(plan.compression);
    const double frequencies = e.resources.components / effective.sea.directions;
    e.bytesPerFrame =
        points * (surface.geometry + surface.perValue * arrayValuesPerPoint(plan.arrays)) +
        e.resources.components * componentBytesPerFrame(plan.compression) + kIndexBytesPerFrame +
        frequencies * kSpectrumBytesPerFrequency;
    e.diskBytes = e.bytesPerFrame * static_cast<double>(plan.frames);
    e.secondsPerFrame =
        kFrameSeconds + points * (e.resources.components * kEvaluateSecondsPerPointComponent +
                                  writeSecondsPerPoint(plan.compression));
    e.seconds = plan.frames == 0
                    ? 0.0
                    : kRunStartSeconds + e.secondsPerFrame * static_cast<double>(plan.frames);
    SeaParams longestSea = scenario.seaParams(scenario.wind.front().speed, 0.0);
    e.peakWavelength =
        longestPeakWavelength(scenario, plan.lastTime, e.peakWavelengthTime, longestSea);
    e.gridSide = gridSide(effective, grid, plan.gridFollowsSea, longestSea, e.peakWavelength);
    return e;
}

} // namespace seastate::core
