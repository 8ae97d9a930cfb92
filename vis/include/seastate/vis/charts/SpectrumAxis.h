// The x axis the spectrum chart is drawn against: angular frequency w, frequency f or period T,
// and what the density becomes on each. On f the density is S(f) = 2 pi S(w), so the area under
// the curve stays m0. On the period axis the density stays S(f), drawn at T = 1/f, as buoy
// centres plot their spectra (NDBC); the area under that curve is not m0.
#pragma once

#include <seastate/core/common/Names.h>
#include <seastate/vis/charts/ChartMath.h>

#include <string>
#include <vector>

namespace seastate::vis {

enum class SpectrumAxis {
    AngularFrequency, ///< w (rad/s), S(w) (m^2 s/rad)
    Frequency,        ///< f = w / (2 pi) (Hz), S(f) = 2 pi S(w) (m^2/Hz)
    Period,           ///< T = 2 pi / w (s), S(f) (m^2/Hz) at f = 1/T
};

} // namespace seastate::vis

template <>
struct seastate::core::NameTable<seastate::vis::SpectrumAxis> {
    using SpectrumAxis = seastate::vis::SpectrumAxis;
    static constexpr const char* kWhat = "spectrum axis";
    static constexpr std::array<NamedValue<SpectrumAxis>, 3> kTable{{
        {SpectrumAxis::AngularFrequency, "w", "Angular frequency w (rad/s)"},
        {SpectrumAxis::Frequency, "f", "Frequency f (Hz)"},
        {SpectrumAxis::Period, "period", "Period T (s)"},
    }};
};

namespace seastate::vis {

/// The position on `axis` of angular frequency w (rad/s): w, w / (2 pi), or 2 pi / w
/// (infinite for w = 0).
double spectrumAxisValue(SpectrumAxis axis, double w);
/// The density drawn on `axis` for S(w) (m^2 s/rad): S(w), or 2 pi S(w) (m^2/Hz) on f and T.
double spectrumAxisDensity(SpectrumAxis axis, double sw);
/// Axis titles: "w (rad/s)", "f (Hz)", "T (s)"; "S (m^2 s/rad)" or "S (m^2/Hz)".
std::string spectrumAxisTitle(SpectrumAxis axis);
std::string spectrumDensityTitle(SpectrumAxis axis);

/// The spectrum chart's curves on an axis, in increasing x.
struct SpectrumOnAxis {
    std::vector<double> x;        ///< the samples' positions (on the period axis, those of w > 0)
    std::vector<double> target;   ///< target density at x
    std::vector<double> previous; ///< density before the change at x; empty when settled
    std::vector<double> live;     ///< the components' cells summed at x (cellDensityAt)
    StepOutline steps;            ///< the outline of the cells, on the axis
    double bandLow = 0.0;         ///< the simulated band's edges on the axis, bandLow <= bandHigh
    double bandHigh = 0.0;
    double peak = 0.0; ///< the peak on the axis; 0 for a calm sea
    /// Where the data of the axis ends: the last sample on w and f; on the period axis 1.25 times
    /// the period of the band's lowest frequency (or of the lowest sample), so that the long
    /// periods of the curves' tails do not squeeze the spectrum into the left edge.
    double xTop = 1.0;
};
SpectrumOnAxis spectrumOnAxis(const SpectrumChartData& data, SpectrumAxis axis);

} // namespace seastate::vis
