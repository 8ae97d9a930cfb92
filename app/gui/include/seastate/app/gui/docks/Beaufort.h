// The Beaufort wind force for a wind speed, for the controls' labels.
#pragma once

#include <array>
#include <string>

namespace seastate::app {

struct BeaufortForce {
    int number = 0;
    const char* name = "";
};

/// Beaufort force for a wind speed (m/s), by the WMO upper bounds of each force (WMO-No. 8).
/// The scale is defined for the wind at 10 m; SeaState's speed is at 19.5 m, so the number reads
/// about half a force high near force 6. Shown as a guide, not used in any computation.
inline BeaufortForce beaufortForce(double speed) {
    static constexpr std::array<double, 12> upper{0.5,  1.5,  3.3,  5.5,  7.9,  10.7,
                                                  13.8, 17.1, 20.7, 24.4, 28.4, 32.6};
    static constexpr std::array<const char*, 13> names{
        "calm",         "light air",     "light breeze",   "gentle breeze", "moderate breeze",
        "fresh breeze", "strong breeze", "near gale",      "gale",          "strong gale",
        "storm",        "violent storm", "hurricane force"};
    int force = 0;
    while (force < 12 && speed >= upper[static_cast<std::size_t>(force)]) {
        ++force;
    }
    return {force, names[static_cast<std::size_t>(force)]};
}

} // namespace seastate::app
