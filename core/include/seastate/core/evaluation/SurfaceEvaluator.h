// The fast evaluator of seed paper eq. 5 on the whole view grid (per level, separable matrix
// products or, for dense seas, a non-uniform FFT of the level's lattice; DESIGN.md section 5 and
// docs/evaluator.md) and at arbitrary points.
#pragma once

#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/spectra/WaveComponent.h>

#include <cstddef>
#include <memory>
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

/// How the grid's levels are evaluated: by the direct (separable) sum, whose cost grows with
/// components x vertices, or by a non-uniform FFT per level, whose cost grows with components
/// only through spreading (docs/evaluator.md, "The NUFFT path"). automatic picks per level from a
/// cost model; the others force one path (tests, benchmarks). Points always use the direct sum,
/// and so do levels whose blocks span more than limits::kMaxNufftLattice vertices per side.
enum class GridPath { automatic, direct, nufft };

struct EvaluatorParams {
    int threads = 0; ///< worker threads, in [0, 256]; 0 = std::thread::hardware_concurrency()
    double choppiness = 1.0; ///< lambda on the horizontal terms, in [0, 10]
    /// Use Eigen's matrix product instead of the built-in AVX2 kernel on the grid (slower here;
    /// kept for comparison, see docs/evaluator.md). Builds without AVX2 always use Eigen.
    bool eigenProducts = false;
    /// Run the grid's matrix products on AVX-512 where the CPU has it (checked at run time; the
    /// AVX2 kernel otherwise). false keeps AVX2 on any CPU, for comparison and tests: both give
    /// bit-identical results (docs/evaluator.md).
    bool wideVectors = true;
    /// The grid's path per level (GridPath): automatic, direct or nufft.
    GridPath gridPath = GridPath::automatic;
};

/// The anti-aliasing rule shared by the evaluator and its tests: the weight of a component of
/// wave number k (rad/m) at a vertex of `level` whose fade weight is `fade`, for a grid whose level
/// spacings (m) are `levelSpacings` (finest first). A component contributes at level i only if
/// its wavelength 2 pi / k is at least 2 s_i (Nyquist: k s_i <= pi, to 1e-12 relative as in
/// ViewGrid::levelsKept); one the next coarser level drops is weighted by `fade`; on the
/// outermost level every kept component has weight 1. Throws std::invalid_argument for a level
/// outside levelSpacings.
double componentLevelWeight(double k, int level, const std::vector<double>& levelSpacings,
                            float fade);

/// Evaluates a component set on a view grid or at arbitrary points. Keeps its work buffers and
/// threads between calls, so repeated calls with the same sizes allocate nothing, on either grid
/// path (FrameAllocationTest counts). One call at a time per evaluator (use one evaluator per
/// calling thread).
///
/// Precision: phases are split into a per-component part (time, w t mod 2 pi, k . origin), kept
/// in double, and small origin-relative per-point parts; per-point sums are float. The result
/// matches evaluateReference to a few 1e-6 m for any t and any viewpoint (docs/evaluator.md).
class SurfaceEvaluator {
public:
    /// Throws std::invalid_argument naming the parameter when one is out of range.
    explicit SurfaceEvaluator(const EvaluatorParams& params = {});
    ~SurfaceEvaluator();
    SurfaceEvaluator(const SurfaceEvaluator&) = delete;
    SurfaceEvaluator& operator=(const SurfaceEvaluator&) = delete;
    SurfaceEvaluator(SurfaceEvaluator&&) noexcept;
    SurfaceEvaluator& operator=(SurfaceEvaluator&&) noexcept;

    /// The number of worker threads used.
    int threads() const;

    /// The path (direct or nufft) the last grid call used at `level`; GridPath::automatic for a
    /// level it did not evaluate.
    GridPath lastGridPath(int level) const;

    /// Fills `out` for every vertex of `grid` at time t (s). Components whose wavelength is below
    /// two spacings of a level do not contribute there; those a level keeps but the next coarser
    /// one drops are weighted by grid.fade(), so the surface is continuous across seams
    /// (componentLevelWeight). Throws std::invalid_argument when a requested output is null.
    void evaluateGrid(const std::vector<WaveComponent>& components, const ViewGrid& grid, double t,
                      unsigned fields, const SurfaceOutput& out);

    /// The core of evaluateGrid for any set of blocks: `fade` holds one weight per vertex index
    /// (may be null when there is one level), `levelSpacings` the spacing (m) of each level, finest
    /// first; block.spacing must equal levelSpacings[block.level]. Throws std::invalid_argument
    /// for inconsistent blocks or a null requested output.
    void evaluateBlocks(const std::vector<WaveComponent>& components,
                        const std::vector<GridBlock>& blocks, const float* fade,
                        const std::vector<double>& levelSpacings, double t, unsigned fields,
                        const SurfaceOutput& out);

    /// Fills `out` for `count` arbitrary rest points (x0[i], z0[i]) (m) at time t (s), with every
    /// component (no level filtering). Phases are taken relative to the centre of the points'
    /// bounding box, with k . centre and w t reduced in double, so the result stays exact for
    /// large coordinates and large t. Throws std::invalid_argument when a requested output is null.
    void evaluatePoints(const std::vector<WaveComponent>& components, const double* x0,
                        const double* z0, std::size_t count, double t, unsigned fields,
                        const SurfaceOutput& out);

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl; // pimpl keeps the work buffers and kernels out of the header
};

} // namespace seastate::core
