// The arbitrary-point path of the fast evaluator: origin-relative phases and a vectorised sincos.
#pragma once

#include "evaluation/SurfaceFields.h"
#include "evaluation/WorkerPool.h"

#include <cstddef>
#include <vector>

namespace seastate::core::detail {

/// Work buffers of the point path, kept between calls.
struct PointScratch {
    std::vector<double> phase; ///< per component: k . origin + phi - w t mod 2 pi (rad)
    std::vector<double> x, z;  ///< rest points relative to the origin, padded to whole vectors (m)
};

/// Evaluates the requested fields of `prep` at the `count` rest points (x0[i], z0[i]) (m) on the
/// pool's threads and writes them into out. The origin is the centre of the points'
/// bounding box: per component k . origin is reduced mod 2 pi in double, so the per-point phase
/// k . (x - origin) stays as small as the spread of the points.
void evaluatePointsKernel(const PreparedComponents& prep, PointScratch& scratch, const double* x0,
                          const double* z0, std::size_t count, unsigned fields, WorkerPool& pool,
                          const SurfaceOutput& out);

} // namespace seastate::core::detail
