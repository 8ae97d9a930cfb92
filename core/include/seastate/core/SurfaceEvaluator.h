// The fast evaluator of seed paper eq. 5 on the whole view grid (separable matrix products, see
// DESIGN.md section 5) and at arbitrary points.
#pragma once

#include <seastate/core/ViewGrid.h>
#include <seastate/core/WaveComponent.h>

#include <cstddef>
#include <vector>

namespace seastate::core {

/// What to compute; displacement alone costs least.
enum SurfaceField : unsigned {
    kDisplacement = 1U << 0U, ///< dx, dy, dz
    kNormals = 1U << 1U,      ///< unit normals (nx, ny, nz)
    kJacobian = 1U << 2U,     ///< J of the horizontal map
    kAllFields = kDisplacement | kNormals | kJacobian,
};

/// Caller-provided output arrays, one value per grid vertex (or per point). A pointer may be null
/// when its field is not requested. No allocation happens per call.
struct SurfaceOutput {
    float* dx = nullptr; ///< (m)
    float* dy = nullptr; ///< height (m)
    float* dz = nullptr; ///< (m)
    float* nx = nullptr; ///< unit normal components
    float* ny = nullptr;
    float* nz = nullptr;
    float* jacobian = nullptr; ///< J (dimensionless)
};

struct EvaluatorParams {
    int threads = 0;         ///< worker threads; 0 = std::thread::hardware_concurrency()
    double choppiness = 1.0; ///< lambda on the horizontal terms, in [0, 10]
};

/// Evaluates a component set on a view grid. Keeps its work buffers between calls.
class SurfaceEvaluator {
public:
    /// Throws std::invalid_argument for bad parameters.
    explicit SurfaceEvaluator(const EvaluatorParams& params = {});
    ~SurfaceEvaluator();
    SurfaceEvaluator(const SurfaceEvaluator&) = delete;
    SurfaceEvaluator& operator=(const SurfaceEvaluator&) = delete;

    /// Fills `out` for every vertex of `grid` at time t (s). Components whose wavelength is below
    /// two spacings of a level do not contribute there; those a level keeps but the next coarser
    /// one drops are weighted by grid.fade(), so the surface is continuous across seams.
    void evaluateGrid(const std::vector<WaveComponent>& components, const ViewGrid& grid, double t,
                      unsigned fields, const SurfaceOutput& out);

    /// Fills `out` for `count` arbitrary rest points (x0[i], z0[i]) (m) at time t (s), with every
    /// component (no level filtering). Phases are taken relative to `origin` (m) so float stays
    /// exact.
    void evaluatePoints(const std::vector<WaveComponent>& components, const double* x0,
                        const double* z0, std::size_t count, double t, unsigned fields,
                        const SurfaceOutput& out);

private:
    struct Impl;
    Impl* m_impl; // owned; pimpl keeps Eigen work buffers out of the header
};

} // namespace seastate::core
