// The ranges SeaState accepts, in one place: every check (scenario files, the command line, the
// GUI's controls, core's constructors) takes its bounds from here. docs/limits.md explains them.
#pragma once

namespace seastate::core::limits {

/// Water depth (m): below 1 cm the dispersion relation's shallow-water roots leave double range
/// for the band's frequencies; a finite depth above 100 km is no different from deep water.
inline constexpr double kMinDepth = 0.01;
inline constexpr double kMaxDepth = 1.0e5;

/// The viewpoint's |x| and |z| (m): keeps the grid's lattice indices far inside double's exact
/// integers (ViewGrid).
inline constexpr double kMaxViewpoint = 1.0e9;

/// An explicit finest grid spacing (m); 0 means automatic.
inline constexpr double kMinGridSpacing = 1.0e-3;
inline constexpr double kMaxGridSpacing = 1.0e4;

} // namespace seastate::core::limits
