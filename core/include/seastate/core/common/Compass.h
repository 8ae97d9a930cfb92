// SeaState's directions as compass bearings (docs/directions.md): theta is measured from +x
// toward +z with y up, and SeaState takes +x = east, +z = south, so seen from above theta turns
// clockwise like the compass and theta = 0 points east (bearing 90 deg).
#pragma once

#include <seastate/core/common/Angles.h>

#include <array>
#include <cmath>

namespace seastate::core {

/// The angle a (deg) in [0, 360).
inline double wrapDegrees(double a) {
    double r = std::fmod(a, 360.0);
    if (r < 0.0) {
        r += 360.0;
    }
    return r >= 360.0 ? 0.0 : r;
}

/// The compass bearing (deg true, in [0, 360)) a direction theta (rad, toward) points to:
/// theta + 90 deg.
inline double bearingToward(double theta) {
    return wrapDegrees(radToDeg(theta) + 90.0);
}

/// The compass bearing (deg true, in [0, 360)) waves or wind travelling toward theta (rad) come
/// from, as buoys and weather reports give it: theta - 90 deg.
inline double bearingFrom(double theta) {
    return wrapDegrees(radToDeg(theta) - 90.0);
}

/// The 16-point compass name of a bearing (deg): "N", "NNE", ... "NNW".
inline const char* compassPoint(double bearingDeg) {
    static constexpr std::array<const char*, 16> kPoints{"N",  "NNE", "NE", "ENE", "E",  "ESE",
                                                         "SE", "SSE", "S",  "SSW", "SW", "WSW",
                                                         "W",  "WNW", "NW", "NNW"};
    const auto i = static_cast<std::size_t>(std::floor(wrapDegrees(bearingDeg) / 22.5 + 0.5)) % 16;
    return kPoints[i];
}

} // namespace seastate::core
