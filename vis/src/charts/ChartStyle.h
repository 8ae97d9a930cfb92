// The look every chart of SeaState shares.
#pragma once

class vtkAxis;

namespace seastate::vis::detail {

/// An axis of a chart: 11-point labels and title (not bold), no grid lines, and `title`.
void styleAxis(vtkAxis* axis, const char* title);

} // namespace seastate::vis::detail
