// `seastate run --dry-run` and the grid coverage warning of every run: what an export will write
// and cost, from core's one export estimator (vis::estimateExport).
#pragma once

#include <seastate/vis/export/ExportEstimate.h>

#include <string>

namespace seastate::app {

/// The estimate as plain text, one "key: value" line per quantity (frames, times, grid,
/// components, arrays, compression, size on disk, time), for stdout.
std::string dryRunText(const vis::ExportEstimate& estimate, const vis::ExportPlan& plan);

/// "seastate: warning: ..." (one line with its newline) when the grid covers less than two peak
/// wavelengths of the run's winds, else empty.
std::string gridCoverageWarning(const vis::ExportEstimate& estimate);

} // namespace seastate::app
