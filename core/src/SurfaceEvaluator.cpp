// The fast evaluator: separable matrix products on the grid blocks (DESIGN.md section 5,
// docs/evaluator.md), the anti-aliasing weights per level, and the point path's entry.
#include "PointKernel.h"
#include "Sincos.h"
#include "SurfaceFields.h"
#include "Validate.h"

#include <seastate/core/Angles.h>
#include <seastate/core/SurfaceEvaluator.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace seastate::core {

using detail::FieldSet;
using detail::kFieldCount;
using detail::kSineField;

namespace {

// Nyquist on a lattice of spacing s (m): the wavelength 2 pi / k must be at least 2 s, k s <= pi.
// The 1e-12 is ViewGrid::levelsKept's: a wave of exactly two spacings stays kept.
bool keptAtSpacing(double k, double spacing) {
    return k * spacing <= kPi * (1.0 + 1e-12);
}

int threadIndex() {
#ifdef _OPENMP
    return omp_get_thread_num();
#else
    return 0;
#endif
}

// Target size of one item's right-hand matrices (floats): Eigen's product then keeps its packed
// blocks on the stack (below EIGEN_STACK_ALLOCATION_LIMIT), so a frame allocates nothing.
constexpr std::size_t kItemRhsFloats = 24 * 1024;

using MatrixMap = Eigen::Map<Eigen::MatrixXf>;
using ConstMatrixMap = Eigen::Map<const Eigen::MatrixXf>;

} // namespace

double componentLevelWeight(double k, int level, const std::vector<double>& levelSpacings,
                            float fade) {
    const auto levels = static_cast<int>(levelSpacings.size());
    if (level < 0 || level >= levels) {
        throw std::invalid_argument("level must be in [0, " + std::to_string(levels - 1) +
                                    "] (got " + std::to_string(level) + ")");
    }
    if (!keptAtSpacing(k, levelSpacings[level])) {
        return 0.0;
    }
    if (level + 1 == levels || keptAtSpacing(k, levelSpacings[level + 1])) {
        return 1.0;
    }
    return fade;
}

/// One block as the kernels see it: the mirrored axis u (rows of the products) is the longer
/// side; v (columns) is the other. Coordinates are relative to the block centre (uc, vc).
struct BlockPlan {
    std::size_t first = 0;
    bool uIsX = true;
    int nu = 0, nv = 0, half = 0;            // half = ceil(nu / 2) rows
    std::ptrdiff_t strideU = 1, strideV = 1; // vertex index steps along u and v
    double uc = 0.0, vc = 0.0, spacing = 0.0;
    int kAll = 0;  // components this level keeps (a prefix of the sorted order)
    int kKeep = 0; // of which the next coarser level keeps too (weight 1); the rest fade
    std::size_t tableOffset = 0; // into the cos/sin u-tables (half x kAll, column-major)
    std::size_t phaseOffset = 0; // into the per-block phases (kAll)
};

struct Item {
    int block = 0;
    int v0 = 0, v1 = 0; // column range [v0, v1)
};

// Per-thread buffers of one item.
struct Workspace {
    std::vector<double> zeta;
    std::vector<float> cosV, sinV;
    std::vector<float> aKeep, bKeep, aFade, bFade; // right-hand matrices, k x columns
    std::vector<float> pKeep, qKeep, pFade, qFade; // products, half x columns
    std::vector<float> low, high;                  // combined field values of one column
};

struct SurfaceEvaluator::Impl {
    int threads = 1;
    double choppiness = 1.0;
    detail::PreparedComponents prep;
    detail::PointScratch points;
    std::vector<BlockPlan> plans;
    std::vector<Item> items;
    std::vector<float> cosU, sinU;
    std::vector<double> blockPhase;
    std::vector<Workspace> workspaces;
    std::vector<double> gridSpacings; // evaluateGrid's level spacings
    std::vector<int> kept;

    void plan(const std::vector<GridBlock>& blocks, const std::vector<double>& levelSpacings,
              int fieldCount);
    void buildTables(const BlockPlan& b);
    void evaluateItem(const Item& item, const FieldSet& set, const float* fade, unsigned fields,
                      const SurfaceOutput& out, Workspace& ws);
};

void SurfaceEvaluator::Impl::plan(const std::vector<GridBlock>& blocks,
                                  const std::vector<double>& levelSpacings, int fieldCount) {
    const std::size_t n = prep.size();
    const auto levels = static_cast<int>(levelSpacings.size());
    // Components kept per level: a prefix of the order of increasing k.
    kept.assign(static_cast<std::size_t>(levels), 0);
    for (int level = 0; level < levels; ++level) {
        int count = 0;
        while (count < static_cast<int>(n) &&
               keptAtSpacing(prep.k()[count], levelSpacings[level])) {
            ++count;
        }
        kept[level] = count;
    }
    plans.resize(blocks.size());
    items.clear();
    std::size_t tableSize = 0, phaseSize = 0;
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        const GridBlock& g = blocks[i];
        if (g.level < 0 || g.level >= levels) {
            throw std::invalid_argument("GridBlock::level must be in [0, " +
                                        std::to_string(levels - 1) + "] (got " +
                                        std::to_string(g.level) + ")");
        }
        if (g.nx < 0 || g.nz < 0) {
            throw std::invalid_argument("GridBlock::nx and nz must be >= 0");
        }
        if (g.spacing != levelSpacings[g.level]) {
            detail::fail("GridBlock::spacing", "the spacing of its level", g.spacing);
        }
        BlockPlan& b = plans[i];
        b.first = g.firstVertex;
        b.uIsX = g.nx >= g.nz;
        b.nu = b.uIsX ? g.nx : g.nz;
        b.nv = b.uIsX ? g.nz : g.nx;
        b.half = (b.nu + 1) / 2;
        b.strideU = b.uIsX ? 1 : g.nx;
        b.strideV = b.uIsX ? g.nx : 1;
        const double cx = g.originX + 0.5 * (g.nx - 1) * g.spacing;
        const double cz = g.originZ + 0.5 * (g.nz - 1) * g.spacing;
        b.uc = b.uIsX ? cx : cz;
        b.vc = b.uIsX ? cz : cx;
        b.spacing = g.spacing;
        b.kAll = kept[g.level];
        b.kKeep = g.level + 1 < levels ? kept[g.level + 1] : b.kAll;
        b.tableOffset = tableSize;
        b.phaseOffset = phaseSize;
        tableSize += static_cast<std::size_t>(b.half) * b.kAll;
        phaseSize += b.kAll;
        // Split the columns so an item's right-hand matrices stay near kItemRhsFloats.
        const std::size_t perColumn = std::max<std::size_t>(1, std::size_t(b.kAll) * fieldCount);
        const int columns = std::max(1, static_cast<int>(kItemRhsFloats / perColumn));
        for (int v0 = 0; v0 < b.nv; v0 += columns) {
            items.push_back({static_cast<int>(i), v0, std::min(b.nv, v0 + columns)});
        }
    }
    cosU.resize(tableSize);
    sinU.resize(tableSize);
    blockPhase.resize(phaseSize);
}

// Per block: psi_c = k . centre + phi - w t mod 2 pi (double), and the tables
// cos(ku u_r), sin(ku u_r) of the lower half of the rows, u_r = (r - (nu - 1)/2) s <= 0.
void SurfaceEvaluator::Impl::buildTables(const BlockPlan& b) {
    const double* ku = b.uIsX ? prep.kx().data() : prep.kz().data();
    const double* kv = b.uIsX ? prep.kz().data() : prep.kx().data();
    double* phase = blockPhase.data() + b.phaseOffset;
    double arg[64];
    for (int c = 0; c < b.kAll; ++c) {
        phase[c] = detail::reduceTwoPi(detail::productModTwoPi(ku[c], b.uc) +
                                       detail::productModTwoPi(kv[c], b.vc) + prep.phaseAtT()[c]);
        float* cu = cosU.data() + b.tableOffset + static_cast<std::size_t>(c) * b.half;
        float* su = sinU.data() + b.tableOffset + static_cast<std::size_t>(c) * b.half;
        for (int r0 = 0; r0 < b.half; r0 += 64) {
            const int count = std::min(64, b.half - r0);
            for (int r = 0; r < count; ++r) {
                arg[r] = ku[c] * ((r0 + r - 0.5 * (b.nu - 1)) * b.spacing);
            }
            detail::sincosToFloat(arg, static_cast<std::size_t>(count), su + r0, cu + r0);
        }
    }
}

void SurfaceEvaluator::Impl::evaluateItem(const Item& item, const FieldSet& set, const float* fade,
                                          unsigned fields, const SurfaceOutput& out,
                                          Workspace& ws) {
    const BlockPlan& b = plans[item.block];
    const int columns = item.v1 - item.v0;
    const int nf = set.count;
    const int kAll = b.kAll, kKeep = b.kKeep, kFade = b.kAll - b.kKeep;
    const std::size_t n = prep.size();
    const std::size_t cols = static_cast<std::size_t>(nf) * columns;
    const double* kv = b.uIsX ? prep.kz().data() : prep.kx().data();
    const double* phase = blockPhase.data() + b.phaseOffset;
    const double* weight = prep.weight().data();

    ws.zeta.resize(kAll);
    ws.cosV.resize(kAll);
    ws.sinV.resize(kAll);
    ws.aKeep.resize(kKeep * cols);
    ws.bKeep.resize(kKeep * cols);
    ws.aFade.resize(kFade * cols);
    ws.bFade.resize(kFade * cols);
    ws.pKeep.resize(b.half * cols);
    ws.qKeep.resize(b.half * cols);
    ws.pFade.resize(b.half * cols);
    ws.qFade.resize(b.half * cols);
    ws.low.resize(static_cast<std::size_t>(kFieldCount) * b.half);
    ws.high.resize(static_cast<std::size_t>(kFieldCount) * b.half);

    // Right-hand matrices: with zeta = kv v + psi, a cosine field has columns w cos(zeta) and
    // w sin(zeta), a sine field w sin(zeta) and -w cos(zeta); then for u = +-|u_r|
    // field(-|u_r|) = P - Q and field(+|u_r|) = P + Q with P = cos(ku u_r) A, Q = sin(ku u_r) B.
    for (int j = 0; j < columns; ++j) {
        const double v = (item.v0 + j - 0.5 * (b.nv - 1)) * b.spacing;
        for (int c = 0; c < kAll; ++c) {
            ws.zeta[c] = kv[c] * v + phase[c];
        }
        detail::sincosToFloat(ws.zeta.data(), kAll, ws.sinV.data(), ws.cosV.data());
        for (int s = 0; s < nf; ++s) {
            const int id = set.ids[s];
            const double* w = weight + id * n;
            const float* first = kSineField[id] ? ws.sinV.data() : ws.cosV.data();
            const float* second = kSineField[id] ? ws.cosV.data() : ws.sinV.data();
            const float sign = kSineField[id] ? -1.0F : 1.0F;
            const std::size_t col = static_cast<std::size_t>(s) * columns + j;
            float* ak = ws.aKeep.data() + col * kKeep;
            float* bk = ws.bKeep.data() + col * kKeep;
            for (int c = 0; c < kKeep; ++c) {
                const auto wc = static_cast<float>(w[c]);
                ak[c] = wc * first[c];
                bk[c] = sign * wc * second[c];
            }
            float* af = ws.aFade.data() + col * kFade;
            float* bf = ws.bFade.data() + col * kFade;
            for (int c = 0; c < kFade; ++c) {
                const auto wc = static_cast<float>(w[kKeep + c]);
                af[c] = wc * first[kKeep + c];
                bf[c] = sign * wc * second[kKeep + c];
            }
        }
    }

    const auto rows = static_cast<Eigen::Index>(b.half);
    const auto ecols = static_cast<Eigen::Index>(cols);
    const ConstMatrixMap cu(cosU.data() + b.tableOffset, rows, kAll);
    const ConstMatrixMap su(sinU.data() + b.tableOffset, rows, kAll);
    MatrixMap pk(ws.pKeep.data(), rows, ecols), qk(ws.qKeep.data(), rows, ecols);
    MatrixMap pf(ws.pFade.data(), rows, ecols), qf(ws.qFade.data(), rows, ecols);
    if (kKeep > 0) {
        pk.noalias() = cu.leftCols(kKeep) * ConstMatrixMap(ws.aKeep.data(), kKeep, ecols);
        qk.noalias() = su.leftCols(kKeep) * ConstMatrixMap(ws.bKeep.data(), kKeep, ecols);
    } else {
        pk.setZero();
        qk.setZero();
    }
    if (kFade > 0) {
        pf.noalias() = cu.middleCols(kKeep, kFade) * ConstMatrixMap(ws.aFade.data(), kFade, ecols);
        qf.noalias() = su.middleCols(kKeep, kFade) * ConstMatrixMap(ws.bFade.data(), kFade, ecols);
    }

    // Combine the halves (and the faded part) and write each vertex.
    const int half = b.half;
    for (int j = 0; j < columns; ++j) {
        const std::size_t base = b.first + static_cast<std::size_t>(item.v0 + j) * b.strideV;
        for (int s = 0; s < nf; ++s) {
            const std::size_t offset = (static_cast<std::size_t>(s) * columns + j) * half;
            const float* p = ws.pKeep.data() + offset;
            const float* q = ws.qKeep.data() + offset;
            float* low = ws.low.data() + static_cast<std::size_t>(set.ids[s]) * half;
            float* high = ws.high.data() + static_cast<std::size_t>(set.ids[s]) * half;
            for (int r = 0; r < half; ++r) {
                low[r] = p[r] - q[r];
                high[r] = p[r] + q[r];
            }
            if (kFade > 0) {
                const float* pfa = ws.pFade.data() + offset;
                const float* qfa = ws.qFade.data() + offset;
                for (int r = 0; r < half; ++r) {
                    const float fadeLow = fade[base + r * b.strideU];
                    const float fadeHigh = fade[base + (b.nu - 1 - r) * b.strideU];
                    low[r] += fadeLow * (pfa[r] - qfa[r]);
                    high[r] += fadeHigh * (pfa[r] + qfa[r]);
                }
            }
        }
        float f[kFieldCount] = {};
        for (int r = 0; r < half; ++r) {
            for (int s = 0; s < nf; ++s) {
                f[set.ids[s]] = ws.low[static_cast<std::size_t>(set.ids[s]) * half + r];
            }
            detail::writeOutputs(f, base + r * b.strideU, fields, out);
            const int mirror = b.nu - 1 - r;
            if (mirror != r) {
                for (int s = 0; s < nf; ++s) {
                    f[set.ids[s]] = ws.high[static_cast<std::size_t>(set.ids[s]) * half + r];
                }
                detail::writeOutputs(f, base + mirror * b.strideU, fields, out);
            }
        }
    }
}

SurfaceEvaluator::SurfaceEvaluator(const EvaluatorParams& params)
    : m_impl(std::make_unique<Impl>()) {
    detail::requireInRange("EvaluatorParams::threads", params.threads, 0.0, 256.0, "in [0, 256]");
    detail::requireInRange("EvaluatorParams::choppiness", params.choppiness, 0.0, 10.0,
                           "in [0, 10]");
    const unsigned hardware = std::thread::hardware_concurrency();
    m_impl->threads =
        params.threads > 0 ? params.threads : static_cast<int>(std::max(1U, hardware));
    m_impl->choppiness = params.choppiness;
    m_impl->workspaces.resize(m_impl->threads);
}

SurfaceEvaluator::~SurfaceEvaluator() = default;
SurfaceEvaluator::SurfaceEvaluator(SurfaceEvaluator&&) noexcept = default;
SurfaceEvaluator& SurfaceEvaluator::operator=(SurfaceEvaluator&&) noexcept = default;

int SurfaceEvaluator::threads() const {
    return m_impl->threads;
}

void SurfaceEvaluator::evaluateGrid(const std::vector<WaveComponent>& components,
                                    const ViewGrid& grid, double t, unsigned fields,
                                    const SurfaceOutput& out) {
    std::vector<double>& spacings = m_impl->gridSpacings;
    spacings.resize(grid.params().levels);
    for (int level = 0; level < grid.params().levels; ++level) {
        spacings[level] = grid.levelSpacing(level);
    }
    evaluateBlocks(components, grid.blocks(), grid.fade().empty() ? nullptr : grid.fade().data(),
                   spacings, t, fields, out);
}

void SurfaceEvaluator::evaluateBlocks(const std::vector<WaveComponent>& components,
                                      const std::vector<GridBlock>& blocks, const float* fade,
                                      const std::vector<double>& levelSpacings, double t,
                                      unsigned fields, const SurfaceOutput& out) {
    detail::checkOutput(fields, out);
    detail::requireFinite("t", t);
    if (levelSpacings.empty()) {
        throw std::invalid_argument("levelSpacings must hold at least one level");
    }
    if (fade == nullptr && levelSpacings.size() > 1) {
        throw std::invalid_argument("fade must not be null when there is more than one level");
    }
    const FieldSet set = detail::activeFields(fields);
    if (set.count == 0) {
        return;
    }
    Impl& impl = *m_impl;
    impl.prep.prepare(components, t, impl.choppiness);
    impl.plan(blocks, levelSpacings, set.count);
    const auto blockCount = static_cast<long>(impl.plans.size());
    const auto itemCount = static_cast<long>(impl.items.size());
#pragma omp parallel num_threads(impl.threads)
    {
        Workspace& ws = impl.workspaces[threadIndex()];
#pragma omp for schedule(dynamic, 1)
        for (long i = 0; i < blockCount; ++i) {
            impl.buildTables(impl.plans[i]);
        }
#pragma omp for schedule(dynamic, 1)
        for (long i = 0; i < itemCount; ++i) {
            impl.evaluateItem(impl.items[i], set, fade, fields, out, ws);
        }
    }
}

void SurfaceEvaluator::evaluatePoints(const std::vector<WaveComponent>& components,
                                      const double* x0, const double* z0, std::size_t count,
                                      double t, unsigned fields, const SurfaceOutput& out) {
    detail::checkOutput(fields, out);
    detail::requireFinite("t", t);
    if (count > 0 && (x0 == nullptr || z0 == nullptr)) {
        throw std::invalid_argument("x0 and z0 must not be null when count > 0");
    }
    Impl& impl = *m_impl;
    impl.prep.prepare(components, t, impl.choppiness);
    detail::evaluatePointsKernel(impl.prep, impl.points, x0, z0, count, fields, impl.threads, out);
}

} // namespace seastate::core
