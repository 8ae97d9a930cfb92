// What a live wave component is doing (steady, growing, approaching its target, dying), and the
// colour, marker shape and name every chart of the components gives each state.
#pragma once

#include <vtkRenderingCoreEnums.h>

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

/// The colour (RGB, 0..255) of each state, indexed by ComponentState: Okabe and Ito's
/// colour-blind-safe palette (2008), the four of it that stay furthest apart under simulated
/// deuteranopia and protanopia (Machado et al. 2009), and each state has its own marker shape too
/// (kStateMarkers), so that no state is told from another by colour alone.
inline constexpr std::array<std::array<unsigned char, 3>, kComponentStates> kStateColours{{
    {{0, 114, 178}},  // steady: blue
    {{0, 158, 115}},  // growing: bluish green
    {{86, 180, 233}}, // approaching: sky blue
    {{213, 94, 0}},   // dying: vermillion
}};
/// The marker of each state (vtkPlotPoints' marker styles; VTK has no triangle): steady round,
/// growing square, approaching a diamond, dying a cross.
inline constexpr std::array<int, kComponentStates> kStateMarkers{
    VTK_MARKER_CIRCLE, VTK_MARKER_SQUARE, VTK_MARKER_DIAMOND, VTK_MARKER_CROSS};
inline constexpr std::array<const char*, kComponentStates> kStateLabels{"steady", "growing",
                                                                        "approaching", "dying"};

} // namespace seastate::vis
