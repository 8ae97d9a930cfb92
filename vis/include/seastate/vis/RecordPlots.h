// PNG charts of a record's statistics (seastate stats --plot): the Welch spectrum, and the
// exceedance of wave and crest heights against the Rayleigh distribution.
#pragma once

#include <seastate/core/RecordStatistics.h>

#include <string>

namespace seastate::vis {

/// Size of each chart (pixels).
inline constexpr int kRecordPlotWidth = 900;
inline constexpr int kRecordPlotHeight = 600;

/// Renders two charts offscreen with VTK's charts and writes them as PNG: `spectrumPath` the
/// Welch density S(f) (m^2/Hz) against f (Hz) with its chi-square band and Tp marked (or said
/// to be not resolved); `heightsPath` every wave's P(H > x Hs) and P(C > x Hs/2) at its rank,
/// on a log axis, against Rayleigh's exp(-2 x^2). Debian's VTK renders through GLX, so
/// this needs an X display (a real one or xvfb-run). Throws std::runtime_error when a file cannot
/// be written or the record has no spectrum.
void writeRecordPlots(const core::RecordStatistics& statistics, const std::string& spectrumPath,
                      const std::string& heightsPath);

} // namespace seastate::vis
