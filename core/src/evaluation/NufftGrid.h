// The grid evaluator's non-uniform FFT path: one level's fields on its whole lattice from one
// type-1 NUFFT per packed field pair, the blocks' vertices read from that lattice, and the cost
// model that chooses between this path and the direct sum (docs/evaluator.md, "The NUFFT path").
#pragma once

#include "evaluation/NonUniformFft.h"
#include "evaluation/SurfaceFields.h"

#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/grid/ViewGrid.h>

#include <complex>
#include <memory>
#include <vector>

namespace seastate::core::detail {

/// A level's lattice: modes x modes vertices (modes odd) of spacing (m) centred on
/// (centreX, centreZ) (m), holding every block of the level.
struct LevelLattice {
    int modes = 0;
    double spacing = 0.0;
    double centreX = 0.0, centreZ = 0.0;
    double minX = 0.0, minZ = 0.0; ///< the lattice's vertex (0, 0) (m)
};

/// The lattice of the blocks of `level` (none: modes 0).
LevelLattice latticeOf(const std::vector<GridBlock>& blocks, int level);

/// Kernel parameters of the grid path: the tolerance relative to the sum of a field's |weights|
/// (which bounds the field) and the oversampling (docs/evaluator.md).
struct NufftSettings {
    double relativeTolerance = 1e-7;
    double sigma = 2.0;
};

/// One level's transforms and their outputs. Keeps every transform shape it has used (lattice
/// size, field count, kernel; up to 8), so FFTW plans are made once per shape.
class NufftLevel {
public:
    /// Computes the fields of `set` on `lattice` for components [0, kKeep) (weight 1) and
    /// [kKeep, kAll) (weighted by the fade when written), of `prep` (already prepared for t).
    void evaluate(const PreparedComponents& prep, const LevelLattice& lattice, int kAll, int kKeep,
                  const FieldSet& set, const NufftSettings& settings);
    /// Writes the vertices of block g (on the lattice of the last evaluate) with weights
    /// A + fade B (fade may be null when there is no faded part).
    void writeBlock(const GridBlock& g, const float* fade, unsigned fields,
                    const SurfaceOutput& out) const;

    /// The transform shapes kept (each with its FFTW plan).
    std::size_t shapeCount() const { return m_shapes.size(); }

private:
    void run(const PreparedComponents& prep, int first, int last, NonUniformFft2d& fft);

    LevelLattice m_lattice;
    FieldSet m_set;
    bool m_hasFade = false;
    struct Shape {
        int role = 0; // 0: the components the coarser level keeps (A), 1: those it drops (B)
        std::unique_ptr<NonUniformFft2d> fft;
    };
    static constexpr std::size_t kMaxShapes = 8;
    NonUniformFft2d& transformFor(int modes, int planes, int width, double sigma, int role);

    std::vector<Shape> m_shapes;
    NonUniformFft2d* m_keep = nullptr; // the transforms of the last evaluate, in m_shapes
    NonUniformFft2d* m_fade = nullptr;
    std::vector<std::complex<double>> m_plus, m_minus;
    std::vector<double> m_psi, m_sinPsi, m_cosPsi; // per component of a run
};

/// Estimated time (s) of one level by each path, from the constants measured on the reference
/// machine (NufftGrid.cpp): K components, `vertices` of the level, a lattice of `modes` per side,
/// `fieldCount` real fields, `threads` threads for the direct sum, `fades` when the level has a
/// faded part (a second set of transforms).
double directCost(int components, std::size_t vertices, int fieldCount, int threads);
double nufftCost(int components, int modes, std::size_t vertices, int fieldCount, bool fades,
                 const NufftSettings& settings);
/// The settings of the lowest nufftCost over the oversamplings n / modes of nufftGridCandidates:
/// a narrow kernel on a larger FFT for many components, a wider one on a smaller FFT for few.
/// `previous` (null: none), the level's settings of the last frame, is kept while its cost is
/// within kKeepShape of the lowest.
NufftSettings cheaperSettings(int components, int modes, std::size_t vertices, int fieldCount,
                              bool fades, double relativeTolerance,
                              const NufftSettings* previous = nullptr);
/// How much dearer than the cheapest the last frame's settings may be and still be kept.
inline constexpr double kKeepShape = 1.2;

} // namespace seastate::core::detail
