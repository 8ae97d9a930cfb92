// Checks of a scenario's values, the viewpoint path and the names of the scenario enums.
#include "Validate.h"

#include <seastate/core/Angles.h>
#include <seastate/core/MeasuredSpectrum.h>
#include <seastate/core/ResourceEstimate.h>
#include <seastate/core/Scenario.h>

#include <algorithm>
#include <cmath>

namespace seastate::core {
namespace {

/// Throws unless lo <= value <= hi and value is finite.
void requireRange(const std::string& key, double value, double lo, double hi,
                  const std::string& expected) {
    if (!std::isfinite(value) || value < lo || value > hi) {
        throw ScenarioValueError(key, expected, detail::formatValue(value));
    }
}

void requirePositiveFinite(const std::string& key, double value) {
    if (!std::isfinite(value) || !(value > 0.0)) {
        throw ScenarioValueError(key, "a finite number > 0", detail::formatValue(value));
    }
}

void requireFinite(const std::string& key, double value) {
    if (!std::isfinite(value)) {
        throw ScenarioValueError(key, "a finite number", detail::formatValue(value));
    }
}

std::string indexed(const std::string& key, std::size_t i) {
    return key + "[" + std::to_string(i) + "]";
}

} // namespace

void Scenario::validate() const {
    requireRange("gravity", gravity, 1e-6, 100.0, "a number in (0, 100] m/s^2");
    if (spectrum == SpectrumModel::Tma && !std::isfinite(depth)) {
        throw ScenarioValueError("depth", "a finite depth for the TMA spectrum", "deep water");
    }
    if (spectrum == SpectrumModel::Jonswap || spectrum == SpectrumModel::Tma) {
        requireRange("spectrum.fetch", fetch, 1.0, 1e8, "a number in [1, 1e8] m");
    }
    if (spectrum == SpectrumModel::Measured) {
        if (measured.file.empty()) {
            throw ScenarioValueError("spectrum.file", "the measured spectrum's file name", "none");
        }
        for (std::size_t i = 0; i < wind.size(); ++i) {
            const auto record = measured.find(wind[i].record);
            if (!record) {
                throw ScenarioValueError(indexed("wind", i) + ".record",
                                         "a record read from " + measured.file,
                                         "\"" + wind[i].record + "\" (not loaded)");
            }
            try {
                record->validate();
            } catch (const std::invalid_argument& error) {
                throw ScenarioValueError(indexed("wind", i) + ".record", "a valid record",
                                         error.what());
            }
        }
    }
    if (directions < 1 || directions > 1024) {
        throw ScenarioValueError("spreading.directions", "an integer in [1, 1024]",
                                 std::to_string(directions));
    }
    if (spreading.model == SpreadingModel::Cos2s) {
        requireRange("spreading.s", spreading.s, 1e-9, 1000.0, "a number in (0, 1000]");
    }
    if (!(depth > 0.0)) {
        throw ScenarioValueError("depth", "a depth > 0 m (or no depth for deep water)",
                                 detail::formatValue(depth));
    }
    if (wind.empty()) {
        throw ScenarioValueError("wind", "at least one wind point", "an empty schedule");
    }
    for (std::size_t i = 0; i < wind.size(); ++i) {
        const WindPoint& p = wind[i];
        const std::string key = indexed("wind", i);
        requireRange(key + ".time", p.time, 0.0, 1e9, "a time in [0, 1e9] s");
        if (i > 0 && !(p.time > wind[i - 1].time)) {
            throw ScenarioValueError(key + ".time",
                                     "a time greater than wind[" + std::to_string(i - 1) +
                                         "].time (" + detail::formatValue(wind[i - 1].time) + " s)",
                                     detail::formatValue(p.time));
        }
        requireRange(key + ".speed", p.speed, 0.0, 100.0, "a wind speed in [0, 100] m/s");
        requireRange(key + ".direction", p.directionDeg, -1e6, 1e6,
                     "a direction in [-1e6, 1e6] deg");
        if (i == 0 && p.change == WindChange::Ramp) {
            throw ScenarioValueError(key + ".change", "\"step\" (a ramp needs a previous point)",
                                     "\"ramp\"");
        }
    }
    if (!(transition.rate > 0.0) || !std::isfinite(transition.rate)) {
        throw ScenarioValueError("transition.rate", "a finite number > 0",
                                 detail::formatValue(transition.rate));
    }
    requireRange("transition.speedup", transition.speedup, 1e-12, 1e9, "a factor in (0, 1e9]");
    if (grid.cells < 8 || grid.cells > 4096 || grid.cells % 2 != 0) {
        throw ScenarioValueError("grid.cells", "an even integer in [8, 4096]",
                                 std::to_string(grid.cells));
    }
    if (grid.levels < 1 || grid.levels > 16) {
        throw ScenarioValueError("grid.levels", "an integer in [1, 16]",
                                 std::to_string(grid.levels));
    }
    requireRange("grid.spacing", grid.spacing, 0.0, 1e6, "a spacing in [0, 1e6] m (0 = automatic)");
    requireFinite("viewpoint.start[0]", viewpoint.startX);
    requireFinite("viewpoint.start[1]", viewpoint.startZ);
    for (std::size_t i = 0; i < viewpoint.path.size(); ++i) {
        const ViewpointKey& k = viewpoint.path[i];
        const std::string key = indexed("viewpoint.path", i);
        const double previous = i == 0 ? 0.0 : viewpoint.path[i - 1].time;
        if (!std::isfinite(k.time) || !(k.time > previous)) {
            throw ScenarioValueError(key + ".time",
                                     "a finite time greater than " +
                                         (i == 0 ? std::string("0 s (the start)")
                                                 : indexed("viewpoint.path", i - 1) + ".time (" +
                                                       detail::formatValue(previous) + " s)"),
                                     detail::formatValue(k.time));
        }
        requireFinite(key + ".x", k.x);
        requireFinite(key + ".z", k.z);
    }
    const std::vector<std::string> known = knownOutputArrays();
    for (std::size_t i = 0; i < output.arrays.size(); ++i) {
        if (std::find(known.begin(), known.end(), output.arrays[i]) == known.end()) {
            std::string names;
            for (const std::string& name : known) {
                names += (names.empty() ? "one of " : ", ") + name;
            }
            throw ScenarioValueError(indexed("output.arrays", i), names,
                                     "\"" + output.arrays[i] + "\"");
        }
    }
    requireRange("output.fps", output.fps, 1e-6, 1000.0, "a frame rate in (0, 1000] 1/s");
    requirePositiveFinite("output.duration", output.duration);
    // Last: the estimate needs every value in range.
    try {
        checkResourceLimits(estimateResources(*this));
    } catch (const ResourceLimitError& error) {
        throw ScenarioValueError("grid", "a grid and component count within the resource caps",
                                 std::string("a scenario that ") + error.what());
    }
}

SeaParams Scenario::seaParams(double windSpeed, double direction) const {
    SeaParams p;
    p.windSpeed = windSpeed;
    p.direction = direction;
    p.spectrum = spectrum;
    p.fetch = fetch;
    p.spreading = spreading;
    p.directions = directions;
    p.gravity = gravity;
    p.depth = depth;
    p.seed = seed;
    p.frequencies = frequencies;
    if (spectrum == SpectrumModel::Measured && !wind.empty()) {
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
    double t0 = 0.0;
    Position p0{startX, startZ};
    for (const ViewpointKey& key : path) {
        if (t < key.time) {
            const double f = t <= t0 ? 0.0 : (t - t0) / (key.time - t0);
            return {p0.x + f * (key.x - p0.x), p0.z + f * (key.z - p0.z)};
        }
        t0 = key.time;
        p0 = {key.x, key.z};
    }
    return p0;
}

std::string toString(TransitionMode mode) {
    switch (mode) {
    case TransitionMode::Paper:
        return "paper";
    case TransitionMode::Synchronized:
        return "synchronized";
    case TransitionMode::Relaxation:
        return "relaxation";
    }
    return "paper";
}

TransitionMode parseTransitionMode(const std::string& name) {
    if (name == "paper") {
        return TransitionMode::Paper;
    }
    if (name == "synchronized") {
        return TransitionMode::Synchronized;
    }
    if (name == "relaxation") {
        return TransitionMode::Relaxation;
    }
    throw std::invalid_argument("transition mode must be paper, synchronized or relaxation (got " +
                                name + ")");
}

std::string toString(WindChange change) {
    return change == WindChange::Ramp ? "ramp" : "step";
}

WindChange parseWindChange(const std::string& name) {
    if (name == "step") {
        return WindChange::Step;
    }
    if (name == "ramp") {
        return WindChange::Ramp;
    }
    throw std::invalid_argument("wind change must be step or ramp (got " + name + ")");
}

} // namespace seastate::core
