// The charts' data of a session's record, in vis's types: core's spectrum curves, the live
// components' amplitudes and the Hs history as the chart overlays take them.
#pragma once

#include <seastate/core/session/SessionRecord.h>
#include <seastate/core/wind/WindModel.h>
#include <seastate/vis/charts/ChartOverlays.h>

#include <deque>

namespace seastate::app {

/// The spectrum chart's data: each effective-spectrum point drawn over its cell.
vis::SpectrumChartData spectrumChartOf(const core::SpectrumCurves& curves);
/// The amplitude chart's data: every live component of `model`.
vis::AmplitudeChartData amplitudeChartOf(const core::WindModel& model);
/// The Hs strip chart's data: the last `seconds` (s) of the history.
vis::HsHistoryData historyChartOf(const std::deque<core::HsSample>& history, double seconds);

} // namespace seastate::app
