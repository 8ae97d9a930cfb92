// The length of the 3D view's scale bar.
#pragma once

namespace seastate::vis {

/// The longest round length (1, 2 or 5 times a power of 10, m) not above `maxLength` (m > 0);
/// 0 for a maxLength that is not finite and > 0.
double roundScaleLength(double maxLength);

} // namespace seastate::vis
