// Checks of a session's timed edits, as a scenario file's `edits` key holds them.
#include "common/Validate.h"

#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/session/Scenario.h>

#include <cmath>
#include <string>

namespace seastate::core {
namespace {

std::string at(const char* kind, std::size_t i, const char* field) {
    return std::string("edits.") + kind + "[" + std::to_string(i) + "]." + field;
}

void requireIn(const std::string& key, double value, const limits::RealRange& range,
               const std::string& what) {
    if (!std::isfinite(value) || !range.contains(value)) {
        throw ScenarioValueError(key, what + " in " + limits::toString(range),
                                 detail::formatValue(value));
    }
}

/// Each kind's times: in range and not before the previous edit's.
template <typename Edit>
void requireTimes(const char* kind, const std::vector<Edit>& edits) {
    for (std::size_t i = 0; i < edits.size(); ++i) {
        const std::string key = at(kind, i, "time");
        requireIn(key, edits[i].time, limits::kWindTime, "a time (s)");
        if (i > 0 && edits[i].time < edits[i - 1].time) {
            throw ScenarioValueError(key,
                                     "a time not before edits." + std::string(kind) + "[" +
                                         std::to_string(i - 1) + "].time (" +
                                         detail::formatValue(edits[i - 1].time) + " s)",
                                     detail::formatValue(edits[i].time));
        }
    }
}

} // namespace

double editDirection(double direction) {
    return degToRad(radToDeg(wrapAngle(direction)));
}

void validateEdits(const SessionEdits& edits) {
    const std::size_t count = edits.wind.size() + edits.viewpoint.size();
    if (count > static_cast<std::size_t>(limits::kMaxSessionEdits)) {
        throw ScenarioValueError("edits",
                                 "at most " + std::to_string(limits::kMaxSessionEdits) + " edits",
                                 std::to_string(count));
    }
    requireTimes("wind", edits.wind);
    for (std::size_t i = 0; i < edits.wind.size(); ++i) {
        requireIn(at("wind", i, "speed"), edits.wind[i].speed, limits::kWindSpeed,
                  "a wind speed (m/s)");
        if (!std::isfinite(edits.wind[i].direction)) {
            throw ScenarioValueError(at("wind", i, "direction"), "a finite direction",
                                     detail::formatValue(edits.wind[i].direction));
        }
    }
    requireTimes("viewpoint", edits.viewpoint);
    for (std::size_t i = 0; i < edits.viewpoint.size(); ++i) {
        requireIn(at("viewpoint", i, "x"), edits.viewpoint[i].x, limits::kViewpoint,
                  "a coordinate (m)");
        requireIn(at("viewpoint", i, "z"), edits.viewpoint[i].z, limits::kViewpoint,
                  "a coordinate (m)");
    }
}

} // namespace seastate::core
