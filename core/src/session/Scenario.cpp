// Checks of a scenario's values, the viewpoint path and the names of the scenario enums.
#include "common/Validate.h"

#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/common/Quoted.h>
#include <seastate/core/common/ResourceEstimate.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/session/Scenario.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace seastate::core {
namespace {

/// Throws unless value is finite and in range; `what` and `unit` frame the range in the message
/// ("a number" "in (0, 100]" " m/s^2").
void requireRange(const std::string& key, double value, const limits::RealRange& range,
                  const std::string& what, const std::string& unit = "") {
    if (!std::isfinite(value) || !range.contains(value)) {
        throw ScenarioValueError(key, what + " in " + limits::toString(range) + unit,
                                 detail::formatValue(value));
    }
}

/// Throws unless value is in range: "an integer in [1, 1024]".
void requireRange(const std::string& key, int value, const limits::IntRange& range) {
    if (!range.contains(value)) {
        throw ScenarioValueError(key, "an integer in " + limits::toString(range),
                                 std::to_string(value));
    }
}

void requirePositiveFinite(const std::string& key, double value) {
    if (!std::isfinite(value) || !(value > 0.0)) {
        throw ScenarioValueError(key, "a finite number > 0", detail::formatValue(value));
    }
}

std::string indexed(const std::string& key, std::size_t i) {
    return key + "[" + std::to_string(i) + "]";
}

} // namespace

void validateWind(const std::vector<WindPoint>& wind) {
    if (wind.empty()) {
        throw ScenarioValueError("wind", "at least one wind point", "an empty schedule");
    }
    if (wind.size() > kMaxWindPoints) {
        throw ScenarioValueError("wind",
                                 "at most " + std::to_string(kMaxWindPoints) + " wind points",
                                 std::to_string(wind.size()));
    }
    // Key paths are built only for the value that fails: the check stays O(n), and cheap.
    const auto key = [](std::size_t i, const char* field) {
        return indexed("wind", i) + "." + field;
    };
    for (std::size_t i = 0; i < wind.size(); ++i) {
        const WindPoint& p = wind[i];
        if (!limits::kWindTime.contains(p.time)) {
            requireRange(key(i, "time"), p.time, limits::kWindTime, "a time", " s");
        }
        if (i > 0 && !(p.time > wind[i - 1].time)) {
            throw ScenarioValueError(key(i, "time"),
                                     "a time greater than wind[" + std::to_string(i - 1) +
                                         "].time (" + detail::formatValue(wind[i - 1].time) + " s)",
                                     detail::formatValue(p.time));
        }
        if (!limits::kWindSpeed.contains(p.speed)) {
            requireRange(key(i, "speed"), p.speed, limits::kWindSpeed, "a wind speed", " m/s");
        }
        if (!limits::kWindDirectionDeg.contains(p.directionDeg)) {
            requireRange(key(i, "direction"), p.directionDeg, limits::kWindDirectionDeg,
                         "a direction", " deg");
        }
        if (i == 0 && p.change == WindChange::Ramp) {
            throw ScenarioValueError(key(i, "change"), "\"step\" (a ramp needs a previous point)",
                                     "\"ramp\"");
        }
    }
}

namespace {

/// The viewpoint's range is the view grid's (Limits.h); the path is linear between its keys, so
/// keys in range keep the whole path in range.
void validateViewpoint(const ViewpointSettings& viewpoint) {
    const auto requireCoordinate = [](const std::string& key, double value) {
        requireRange(key, value, limits::kViewpoint, "a coordinate", " m");
    };
    requireCoordinate("viewpoint.start[0]", viewpoint.startX);
    requireCoordinate("viewpoint.start[1]", viewpoint.startZ);
    if (viewpoint.path.size() > kMaxViewpointKeys) {
        throw ScenarioValueError("viewpoint.path",
                                 "at most " + std::to_string(kMaxViewpointKeys) + " points",
                                 std::to_string(viewpoint.path.size()));
    }
    for (std::size_t i = 0; i < viewpoint.path.size(); ++i) {
        const ViewpointKey& k = viewpoint.path[i];
        const double previous = i == 0 ? 0.0 : viewpoint.path[i - 1].time;
        if (!std::isfinite(k.time) || !(k.time > previous)) {
            throw ScenarioValueError(indexed("viewpoint.path", i) + ".time",
                                     "a finite time greater than " +
                                         (i == 0 ? std::string("0 s (the start)")
                                                 : indexed("viewpoint.path", i - 1) + ".time (" +
                                                       detail::formatValue(previous) + " s)"),
                                     detail::formatValue(k.time));
        }
        if (!limits::kViewpoint.contains(k.x) || !limits::kViewpoint.contains(k.z)) {
            requireCoordinate(indexed("viewpoint.path", i) + ".x", k.x);
            requireCoordinate(indexed("viewpoint.path", i) + ".z", k.z);
        }
    }
}

void validateOutput(const OutputSettings& output) {
    const std::vector<std::string> known = knownOutputArrays();
    std::vector<bool> seen(known.size(), false);
    for (std::size_t i = 0; i < output.arrays.size(); ++i) {
        const auto it = std::find(known.begin(), known.end(), output.arrays[i]);
        if (it == known.end()) {
            std::string names;
            for (const std::string& name : known) {
                names += (names.empty() ? "one of " : ", ") + name;
            }
            throw ScenarioValueError(indexed("output.arrays", i), names,
                                     quoteToken(output.arrays[i]));
        }
        // Each array once: so the list is at most six long, and a frame writes each once.
        const auto n = static_cast<std::size_t>(it - known.begin());
        if (seen[n]) {
            throw ScenarioValueError(indexed("output.arrays", i), "each array named once",
                                     quoteToken(output.arrays[i]) + " again");
        }
        seen[n] = true;
    }
    requireRange("output.fps", output.fps, limits::kFps, "a frame rate", " 1/s");
    requirePositiveFinite("output.duration", output.duration);
}

void validateGrid(const GridSettings& grid) {
    if (!limits::kGridCells.contains(grid.cells) || grid.cells % 2 != 0) {
        throw ScenarioValueError("grid.cells",
                                 "an even integer in " + limits::toString(limits::kGridCells),
                                 std::to_string(grid.cells));
    }
    requireRange("grid.levels", grid.levels, limits::kGridLevels);
    if (grid.spacing != 0.0) {
        requireRange("grid.spacing", grid.spacing, limits::kGridSpacing,
                     "0 (automatic) or a spacing", " m");
    }
}

} // namespace

void Scenario::validate() const {
    requireRange("gravity", sea.gravity, limits::kGravity, "a number", " m/s^2");
    if (sea.spectrum == SpectrumModel::Tma && sea.depth == kDeepWater) {
        throw ScenarioValueError("depth", "a finite depth for the TMA spectrum", "deep water");
    }
    if (sea.spectrum == SpectrumModel::Jonswap || sea.spectrum == SpectrumModel::Tma) {
        requireRange("spectrum.fetch", sea.fetch, limits::kFetch, "a number", " m");
    }
    if (sea.spectrum == SpectrumModel::Measured) {
        if (measured.file.empty()) {
            throw ScenarioValueError("spectrum.file", "the measured spectrum's file name", "none");
        }
        for (std::size_t i = 0; i < wind.size(); ++i) {
            const auto record = measured.find(wind[i].record);
            if (!record) {
                throw ScenarioValueError(indexed("wind", i) + ".record",
                                         "a record read from " + measured.file,
                                         quoteToken(wind[i].record) + " (not loaded)");
            }
            try {
                record->validate();
            } catch (const std::invalid_argument& error) {
                throw ScenarioValueError(indexed("wind", i) + ".record", "a valid record",
                                         error.what());
            }
        }
    }
    // Checked whatever the sampling, as --frequency-period is: a bad period is a mistake even
    // where it is not used.
    requireRange("spectrum.frequency_period", sea.repeatPeriod, limits::kRepeatPeriod, "a period",
                 " s");
    requireRange("spreading.directions", sea.directions, limits::kDirections);
    if (sea.spreading.model == SpreadingModel::Cos2s) {
        requireRange("spreading.s", sea.spreading.s, limits::kSpreadingS, "a number");
    }
    if (sea.depth != kDeepWater) {
        requireRange("depth", sea.depth, limits::kDepth, "a depth",
                     " m (or no depth for deep water)");
    }
    validateWind(wind);
    if (!(transition.rate > 0.0) || !std::isfinite(transition.rate)) {
        throw ScenarioValueError("transition.rate", "a finite number > 0",
                                 detail::formatValue(transition.rate));
    }
    requireRange("transition.speedup", transition.speedup, limits::kTransitionSpeedup, "a factor");
    validateGrid(grid);
    validateViewpoint(viewpoint);
    validateOutput(output);
    validateEdits(edits);
    // Last: the estimate needs every value in range.
    try {
        checkResourceLimits(estimateResources(*this));
    } catch (const ResourceLimitError& error) {
        throw ScenarioValueError("grid", "a grid and component count within the resource caps",
                                 std::string("a scenario that ") + error.what());
    }
}

SeaParams Scenario::seaParams(double windSpeed, double direction) const {
    SeaParams p = sea;
    p.windSpeed = windSpeed;
    p.direction = direction;
    p.measured = nullptr;
    if (sea.spectrum == SpectrumModel::Measured && !wind.empty()) {
        p.measured = measured.find(wind.front().record);
    }
    return p;
}

std::shared_ptr<const MeasuredSpectrum> MeasuredSource::find(const std::string& time) const {
    if (time.empty()) {
        return records.empty() ? nullptr : records.front();
    }
    for (const auto& record : records) {
        if (record && record->time == time) {
            return record;
        }
    }
    return nullptr;
}

ViewpointSettings::Position ViewpointSettings::at(double t) const {
    // Linear between keys, with the start as the key at time 0; hold the last key afterwards.
    // The first key later than t, by bisection (times increase along the path).
    const auto next =
        std::upper_bound(path.begin(), path.end(), t,
                         [](double x, const ViewpointKey& key) { return x < key.time; });
    if (next == path.end()) {
        return path.empty() ? Position{startX, startZ} : Position{path.back().x, path.back().z};
    }
    const bool first = next == path.begin();
    const double t0 = first ? 0.0 : std::prev(next)->time;
    const Position p0 =
        first ? Position{startX, startZ} : Position{std::prev(next)->x, std::prev(next)->z};
    const double f = t <= t0 ? 0.0 : (t - t0) / (next->time - t0);
    return {p0.x + f * (next->x - p0.x), p0.z + f * (next->z - p0.z)};
}

} // namespace seastate::core
