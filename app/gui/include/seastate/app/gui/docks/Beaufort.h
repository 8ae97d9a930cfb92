// The Beaufort wind force for a wind speed, for the controls' labels.
#pragma once

#include <array>
#include <string>

namespace seastate::app {

struct BeaufortForce {
    int number = 0;
    const char* name = "";
};

/// Beaufort force for a wind speed (m/s): force f for speeds in [lower_f, lower_{f+1}), with the
/// lower bounds of forces 1 to 12 from the WMO's equivalent speeds in m/s (WMO-No. 306, Manual on
/// Codes, Volume I.1: calm < 0.3, light air 0.3-1.5, light breeze 1.6-3.3, ..., violent storm
/// 28.5-32.6, hurricane force >= 32.7). The table's speeds are given to 0.1 m/s; a speed between
/// two of its rows (1.55) takes the lower force. SeaState shows m/s, so the knots table (force 0
/// below 1 kn, 0.5 m/s) is not used. The scale is defined for the wind at 10 m; SeaState's speed is
/// at 19.5 m, so the number reads about half a force high near force 6. Shown as a guide, not used
/// in any computation.
inline BeaufortForce beaufortForce(double speed) {
    // lower[i]: the lowest speed (m/s) of force i + 1.
    static constexpr std::array<double, 12> lower{0.3,  1.6,  3.4,  5.5,  8.0,  10.8,
                                                  13.9, 17.2, 20.8, 24.5, 28.5, 32.7};
    static constexpr std::array<const char*, 13> names{
        "calm",         "light air",     "light breeze",   "gentle breeze", "moderate breeze",
        "fresh breeze", "strong breeze", "near gale",      "gale",          "strong gale",
        "storm",        "violent storm", "hurricane force"};
    int force = 0;
    while (force < 12 && speed >= lower[static_cast<std::size_t>(force)]) {
        ++force;
    }
    return {force, names[static_cast<std::size_t>(force)]};
}

} // namespace seastate::app
