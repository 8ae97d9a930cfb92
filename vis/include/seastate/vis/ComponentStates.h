// What a live wave component is doing (steady, growing, approaching its target, dying), and the
// colour and name every chart of the components gives each state.
#pragma once

#include <array>
#include <cstddef>

namespace seastate::vis {

/// What a live component is doing, from its amplitude and target.
enum class ComponentState {
    Steady,      ///< at its target
    Growing,     ///< below its target, rising
    Approaching, ///< above a non-zero target, falling toward it
    Dying,       ///< target 0, decaying until it is removed
};

/// The number of states, for tables indexed by state.
inline constexpr std::size_t kComponentStates = 4;

/// The state of a component of amplitude a and target aTarget (m); `tolerance` (m) is how close
/// counts as arrived.
ComponentState classifyComponent(double amplitude, double target, double tolerance);

/// classifyComponent with the charts' tolerance: 1 % of the target, or 1e-6 m for vanishing
/// targets (below what a chart can show).
ComponentState componentState(double amplitude, double target);

/// The colour (RGB, 0..255) and the name of each state, indexed by ComponentState.
inline constexpr std::array<std::array<unsigned char, 3>, kComponentStates> kStateColours{{
    {{50, 100, 200}}, // steady: blue
    {{20, 160, 60}},  // growing: green
    {{235, 150, 20}}, // approaching: orange
    {{210, 30, 40}},  // dying: red
}};
inline constexpr std::array<const char*, kComponentStates> kStateLabels{"steady", "growing",
                                                                        "approaching", "dying"};

} // namespace seastate::vis
