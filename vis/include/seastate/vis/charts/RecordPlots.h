// PNG charts of a record's statistics (seastate stats --plot): the Welch spectrum, and the
// exceedance of wave and crest heights against the Rayleigh distribution.
#pragma once

#include <seastate/core/records/RecordStatistics.h>

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkChartXY;

namespace seastate::vis {

/// Size of each chart (pixels).
inline constexpr int kRecordPlotWidth = 900;
inline constexpr int kRecordPlotHeight = 600;

/// The spectrum the record's sea should show, drawn dashed beside the Welch estimate: S(f)
/// (m^2/Hz) at f (Hz), and its legend label.
struct RecordTarget {
    std::vector<double> frequency; ///< (Hz)
    std::vector<double> density;   ///< (m^2/Hz)
    std::string label;             ///< e.g. "target S(f), 14 m/s"; empty: "target S(f)"
};

/// Renders two charts offscreen with VTK's charts and writes them as PNG: `spectrumPath` the
/// Welch density S(f) (m^2/Hz) against f (Hz) with its chi-square band, the target when one is
/// given, and Tp marked (or said to be not resolved); `heightsPath` every wave's P(H > x Hs) and
/// P(C > x Hs/2) at its rank, on a log axis, against Rayleigh's exp(-2 x^2). Debian's VTK renders
/// through GLX, so this needs an X display (a real one or xvfb-run). Throws std::runtime_error when
/// a file cannot be written or the record has no spectrum.
void writeRecordPlots(const core::RecordStatistics& statistics, const std::string& spectrumPath,
                      const std::string& heightsPath, const RecordTarget* target = nullptr);

/// The first chart of writeRecordPlots, not yet drawn: the band (an area plot, columns f, low and
/// high), the Welch estimate, the target when `target` is given (dashed), and the peak.
vtkSmartPointer<vtkChartXY> makeRecordSpectrumChart(const core::RecordStatistics& statistics,
                                                    const RecordTarget* target = nullptr);

} // namespace seastate::vis
