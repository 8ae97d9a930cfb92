// The arithmetic of the charts and the scalar bar, without VTK: round tick values (steps of 1, 2
// or 5 times a power of ten) and the effective spectrum of components of unequal cells as one
// step function.
#pragma once

#include <vector>

namespace seastate::vis {

/// A round step (1, 2 or 5 times a power of ten) at least `span / maxIntervals`; 1 for a span
/// that is not positive and finite.
double niceStep(double span, int maxIntervals);

/// Round tick values covering [lo, hi]: multiples of niceStep(hi - lo, maxIntervals) from the
/// largest at or below lo to the smallest at or above hi (so 0 is one of them whenever the range
/// spans it). With `inside`, only the multiples within [lo, hi] (a scalar bar cannot show values
/// outside its range). A range that is not finite with lo < hi gives {lo} (or nothing).
std::vector<double> niceTicks(double lo, double hi, int maxIntervals, bool inside = false);

/// Decades 10^k covering [lo, hi] for a log axis (lo > 0): from the largest at or below lo to
/// the smallest at or above hi.
std::vector<double> decadeTicks(double lo, double hi);

/// One component's frequency cell [low, high) and the density it contributes there (a^2 / (2 dw)
/// over its cell, m^2 s/rad).
struct SpectrumCell {
    double low = 0.0;
    double high = 0.0;
    double density = 0.0;
};

/// The effective spectrum as a step function: the cells' densities summed wherever cells
/// overlap, 0 between cells. Returned as the corners of the outline in increasing x (two points
/// per change of value: x repeated at each step), starting and ending at 0. Cells with high <= low
/// are ignored.
struct StepOutline {
    std::vector<double> x;
    std::vector<double> y;
};
StepOutline spectrumSteps(const std::vector<SpectrumCell>& cells);

} // namespace seastate::vis
