// The Python Sea object: a component set with its diagnostics and a fast evaluator.
#pragma once

#include "SeaOptions.h"

#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>

#include <memory>
#include <mutex>

namespace seastate::python {

/// A sea: its component set (steady, or a session's live components), its diagnostics, and one
/// fast evaluator kept between calls (it owns threads and buffers; one call at a time).
struct Sea {
    core::ComponentSet set;
    core::SeaDiagnostics diagnostics;
    std::mutex mutex;
    std::unique_ptr<core::SurfaceEvaluator> evaluator;
    double evaluatorChoppiness = -1.0;
};

/// The steady sea of `options`, as `seastate summary` builds it. Throws as
/// SeaOptions::toSeaParams and core::buildComponents.
std::unique_ptr<Sea> makeSea(const SeaOptions& options);

} // namespace seastate::python
