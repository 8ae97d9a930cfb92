// The arithmetic of the charts and the scalar bar, without VTK: round tick values (steps of 1, 2
// or 5 times a power of ten) and the effective spectrum of components of unequal cells as one
// step function.
#pragma once

#include <string>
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

/// The summed density of the cells holding w (low <= w < high), m^2 s/rad.
double cellDensityAt(const std::vector<SpectrumCell>& cells, double w);

struct SpectrumChartData;
/// "Hs 1.34 m of 1.50, Tp 7.1 s" (or "..., calm"): the spectrum chart's second title line.
std::string hsSummary(const SpectrumChartData& data);

/// What the spectrum chart shows. Curves share `w`; the live effective spectrum is drawn as the
/// step function of the components' cells (spectrumSteps), each cell with its own width.
struct SpectrumChartData {
    std::vector<double> w;           ///< sample frequencies of the curves (rad/s)
    std::vector<double> target;      ///< target S(w) of the current wind (m^2 s/rad)
    std::vector<double> previous;    ///< S(w) of the wind before the change; empty when settled
    std::vector<SpectrumCell> cells; ///< every live component's cell and a^2 / (2 dw)
    double bandMin = 0.0;            ///< simulated band of the current wind (rad/s)
    double bandMax = 0.0;            ///< (rad/s)
    double peak = 0.0;               ///< w_p of the current wind (rad/s); 0 for a calm sea
    double hs = 0.0;                 ///< Hs of the live components (m)
    double hsTarget = 0.0;           ///< Hs of the target state (m)
    double tp = 0.0;                 ///< peak period of the current wind (s); 0 for a calm sea
};

} // namespace seastate::vis
