// The fast evaluator: separable matrix products on the grid blocks (DESIGN.md section 5,
// docs/evaluator.md), the anti-aliasing weights per level, the choice per level between them and
// the NUFFT path (NufftGrid.h), and the point path's entry.
#include "common/Validate.h"
#include "evaluation/NufftGrid.h"
#include "evaluation/PointKernel.h"
#include "evaluation/ProductKernel.h"
#include "evaluation/Sincos.h"
#include "evaluation/SurfaceFields.h"
#include "evaluation/WorkerPool.h"

#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/evaluation/SurfaceEvaluator.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>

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

// Columns per item: enough for long product runs, few enough that two threads balance.
constexpr int kItemColumns = 32;

// Sum of x[0..n) in eight interleaved partial sums (one vector), so the additions do not form
// one long dependent chain.
float sumFloats(const float* x, int n) {
    int i = 0;
    float sum = 0.0F;
#ifdef SEASTATE_HAVE_AVX2
    __m256 acc = _mm256_setzero_ps();
    for (; i + 8 <= n; i += 8) {
        acc = _mm256_add_ps(acc, _mm256_loadu_ps(x + i));
    }
    float part[8];
    _mm256_storeu_ps(part, acc);
    sum = ((part[0] + part[1]) + (part[2] + part[3])) + ((part[4] + part[5]) + (part[6] + part[7]));
#endif
    for (; i < n; ++i) {
        sum += x[i];
    }
    return sum;
}

std::size_t roundUpRows(std::size_t n) {
    const auto m = static_cast<std::size_t>(detail::kProductRowMultiple);
    return (n + m - 1) / m * m;
}

// Writes the outputs of `count` vertices at(r) from field sums f[id][r] (only the requested
// fields' rows are read). A template on the index map so that the contiguous runs (at(r) =
// first +- r) compile to vector loops.
template <typename At>
void writeRunAt(const float* const* f, int count, At at, unsigned fields,
                const SurfaceOutput& out) {
    using detail::kFieldDx, detail::kFieldDy, detail::kFieldDz, detail::kFieldXx, detail::kFieldXz,
        detail::kFieldZz, detail::kFieldYx, detail::kFieldYz;
    if ((fields & kDisplacement) != 0U) {
        float* __restrict dx = out.dx;
        float* __restrict dy = out.dy;
        float* __restrict dz = out.dz;
        const float* fx = f[kFieldDx];
        const float* fy = f[kFieldDy];
        const float* fz = f[kFieldDz];
        for (int r = 0; r < count; ++r) {
            dx[at(r)] = fx[r];
            dy[at(r)] = fy[r];
            dz[at(r)] = fz[r];
        }
    }
    if ((fields & (kNormals | kJacobian)) == 0U) {
        return;
    }
    const float* fxx = f[kFieldXx];
    const float* fzz = f[kFieldZz];
    const float* fxz = f[kFieldXz];
    if ((fields & kJacobian) != 0U) {
        float* __restrict jacobian = out.jacobian;
        for (int r = 0; r < count; ++r) {
            const float xx = 1.0F + fxx[r];
            const float zz = 1.0F + fzz[r];
            jacobian[at(r)] = xx * zz - fxz[r] * fxz[r];
        }
    }
    if ((fields & kNormals) != 0U) {
        // As detail::writeOutputs: n = tz x tx, tx = (1 + Xx, Yx, Xz), tz = (Xz, Yz, 1 + Zz).
        const float* fyx = f[kFieldYx];
        const float* fyz = f[kFieldYz];
        float* __restrict nx = out.nx;
        float* __restrict ny = out.ny;
        float* __restrict nz = out.nz;
        for (int r = 0; r < count; ++r) {
            const float xx = 1.0F + fxx[r];
            const float zz = 1.0F + fzz[r];
            const float xz = fxz[r];
            const float n0 = fyz[r] * xz - zz * fyx[r];
            const float n1 = xx * zz - xz * xz;
            const float n2 = xz * fyx[r] - fyz[r] * xx;
            const float length2 = n0 * n0 + n1 * n1 + n2 * n2;
            const float inv = length2 > 0.0F ? 1.0F / std::sqrt(length2) : 0.0F;
            nx[at(r)] = n0 * inv;
            ny[at(r)] = length2 > 0.0F ? n1 * inv : 1.0F;
            nz[at(r)] = n2 * inv;
        }
    }
}

// Writes the outputs of `count` vertices first + r step (step may be negative).
void writeRun(const float* const* f, int count, std::size_t first, std::ptrdiff_t step,
              unsigned fields, const SurfaceOutput& out) {
    if (step == 1) {
        writeRunAt(
            f, count, [first](int r) { return first + r; }, fields, out);
    } else if (step == -1) {
        writeRunAt(
            f, count, [first](int r) { return first - r; }, fields, out);
    } else {
        writeRunAt(
            f, count, [first, step](int r) { return first + r * step; }, fields, out);
    }
}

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

/// The cos/sin tables of one block shape along its mirrored axis u: cos(ku u_r), sin(ku u_r)
/// for the lower rows u_r = (r - (nu - 1)/2) s < 0, r < nu/2, padded with zero rows to a
/// multiple of kProductRowMultiple, column-major (rows x kAll). They do not depend on time or on
/// the block's position, so they are kept until the components' k or theta change.
struct UTable {
    bool uIsX = true;
    int nu = 0;
    double spacing = 0.0;
    int kAll = 0;
    std::size_t rows = 0;
    std::size_t offset = 0;
    bool built = false;
};

/// One block as the kernels see it: the mirrored axis u (rows of the products) is the longer
/// side; v (columns) is the other. Coordinates are relative to the block centre (uc, vc).
struct BlockPlan {
    std::size_t first = 0;
    bool uIsX = true;
    int nu = 0, nv = 0;
    int low = 0;                             // rows below the centre, nu / 2
    bool centre = false;                     // nu odd: the row u = 0 is its own mirror
    std::ptrdiff_t strideU = 1, strideV = 1; // vertex index steps along u and v
    double uc = 0.0, vc = 0.0, spacing = 0.0;
    int kAll = 0;  // components this level keeps (a prefix of the sorted order)
    int kKeep = 0; // of which the next coarser level keeps too (weight 1); the rest fade
    int table = 0; // index into tables
};

struct Item {
    int block = 0;
    int v0 = 0, v1 = 0; // column range [v0, v1)
};

// Buffer sizes one item needs (floats or doubles).
struct ItemSize {
    std::size_t components = 0, keep = 0, fade = 0, products = 0, columns = 0, low = 0;
    void maximise(const ItemSize& o) {
        components = std::max(components, o.components);
        keep = std::max(keep, o.keep);
        fade = std::max(fade, o.fade);
        products = std::max(products, o.products);
        columns = std::max(columns, o.columns);
        low = std::max(low, o.low);
    }
};

// Per-thread buffers of one item.
struct Workspace {
    // Grows the buffers to `size`; called for the largest item before a frame's items run, so
    // no thread allocates while the frame runs.
    void fit(const ItemSize& size) {
        for (auto* v : {&phase, &cosZ, &sinZ, &cosStep, &sinStep, &scratch}) {
            v->resize(std::max(v->size(), size.components));
        }
        for (auto* v : {&cosV, &sinV}) {
            v->resize(std::max(v->size(), size.components));
        }
        for (auto* v : {&aKeep, &bKeep}) {
            v->resize(std::max(v->size(), size.keep));
        }
        for (auto* v : {&aFade, &bFade}) {
            v->resize(std::max(v->size(), size.fade));
        }
        for (auto* v : {&pKeep, &qKeep, &pFade, &qFade}) {
            v->resize(std::max(v->size(), size.products));
        }
        for (auto* v : {&centreKeep, &centreFade}) {
            v->resize(std::max(v->size(), size.columns));
        }
        for (auto* v : {&low, &high}) {
            v->resize(std::max(v->size(), kFieldCount * size.low));
        }
        for (auto* v : {&fadeLow, &fadeHigh}) {
            v->resize(std::max(v->size(), size.low));
        }
    }

    std::vector<double> phase, cosZ, sinZ, cosStep, sinStep, scratch;
    std::vector<float> cosV, sinV;
    std::vector<float> aKeep, bKeep, aFade, bFade; // right-hand matrices, k x columns
    std::vector<float> pKeep, qKeep, pFade, qFade; // products, rows x columns
    std::vector<float> centreKeep, centreFade;     // the centre row: column sums of A
    std::vector<float> low, high, fadeLow, fadeHigh;
};

namespace {

// One field's rows of a column: lo = P - Q below the centre, hi = P + Q above it, plus the faded
// part (pf, qf; null when there is none) weighted by the vertices' fade.
inline void combineHalves(const float* p, const float* q, const float* pf, const float* qf,
                          const float* fadeLow, const float* fadeHigh, int low, float* lo,
                          float* hi) {
    if (pf != nullptr) {
        for (int r = 0; r < low; ++r) {
            lo[r] = p[r] - q[r] + fadeLow[r] * (pf[r] - qf[r]);
            hi[r] = p[r] + q[r] + fadeHigh[r] * (pf[r] + qf[r]);
        }
    } else {
        for (int r = 0; r < low; ++r) {
            lo[r] = p[r] - q[r];
            hi[r] = p[r] + q[r];
        }
    }
}

// Combines column j of an item starting at block column v0 (columns wide) from the products in
// ws (rows each) and writes its vertices.
inline void writeColumn(const BlockPlan& b, const FieldSet& set, int v0, int columns, int j,
                        std::size_t rows, const float* fade, unsigned fields,
                        const SurfaceOutput& out, Workspace& ws) {
    const int nf = set.count;
    const int kFade = b.kAll - b.kKeep;
    const int low = b.low;
    const std::ptrdiff_t strideU = b.strideU;
    const std::size_t base = b.first + static_cast<std::size_t>(v0 + j) * b.strideV;
    const std::size_t top = base + static_cast<std::size_t>(b.nu - 1) * strideU;
    if (kFade > 0) {
        for (int r = 0; r < low; ++r) {
            ws.fadeLow[r] = fade[base + r * strideU];
            ws.fadeHigh[r] = fade[top - r * strideU];
        }
    }
    const float* lowRows[kFieldCount] = {};
    const float* highRows[kFieldCount] = {};
    float centre[kFieldCount] = {};
    for (int s = 0; s < nf; ++s) {
        const int id = set.ids[s];
        const std::size_t col = static_cast<std::size_t>(s) * columns + j;
        float* lo = ws.low.data() + static_cast<std::size_t>(id) * low;
        float* hi = ws.high.data() + static_cast<std::size_t>(id) * low;
        combineHalves(ws.pKeep.data() + col * rows, ws.qKeep.data() + col * rows,
                      kFade > 0 ? ws.pFade.data() + col * rows : nullptr,
                      kFade > 0 ? ws.qFade.data() + col * rows : nullptr, ws.fadeLow.data(),
                      ws.fadeHigh.data(), low, lo, hi);
        lowRows[id] = lo;
        highRows[id] = hi;
        centre[id] = ws.centreKeep[col];
        if (kFade > 0 && b.centre) {
            centre[id] += fade[base + low * strideU] * ws.centreFade[col];
        }
    }
    writeRun(lowRows, low, base, strideU, fields, out);
    writeRun(highRows, low, top, -strideU, fields, out);
    if (b.centre) {
        detail::writeOutputs(centre, base + low * strideU, fields, out);
    }
}

} // namespace

struct SurfaceEvaluator::Impl {
    int threads = 1;
    double choppiness = 1.0;
    bool eigenProducts = false;
    bool wideVectors = true;
    std::unique_ptr<detail::WorkerPool> pool;
    detail::PreparedComponents prep;
    detail::PointScratch points;
    std::vector<BlockPlan> plans;
    std::vector<Item> items;
    std::vector<UTable> tables;
    std::size_t tableGeneration = 0;
    std::vector<float> cosU, sinU;
    std::vector<Workspace> workspaces;
    std::vector<double> gridSpacings; // evaluateGrid's level spacings
    std::vector<int> kept;
    GridPath gridPath = GridPath::automatic;
    double nufftTolerance = detail::NufftSettings{}.relativeTolerance;
    std::vector<detail::NufftSettings> levelSettings; // per level, the cheaper oversampling
    std::vector<char> settingsChosen;                 // per level, whether it has one yet
    std::vector<GridPath> levelPaths;                 // the path of each level in the current call
    std::vector<detail::LevelLattice> lattices;
    std::vector<detail::NufftLevel> nufftLevels;
    std::vector<int> nufftOrder; // levels on the NUFFT path
    std::vector<std::size_t> levelVertices;

    void plan(const std::vector<GridBlock>& blocks, const std::vector<double>& levelSpacings,
              int fieldCount);
    void choosePaths(const std::vector<GridBlock>& blocks, int levels, int fieldCount);
    void countKept(const std::vector<double>& levelSpacings);
    void planBlock(const GridBlock& g, const std::vector<double>& levelSpacings,
                   BlockPlan& b) const;
    int findOrAddTable(const BlockPlan& b);
    void addItems(int block, const BlockPlan& b, int multiple);
    void sortItems();
    void buildTable(const UTable& table);
    ItemSize itemSize(const Item& item, int fieldCount) const;
    void evaluateItem(const Item& item, const FieldSet& set, const float* fade, unsigned fields,
                      const SurfaceOutput& out, Workspace& ws);
    void startColumns(const Item& item, const BlockPlan& b, Workspace& ws) const;
    void fillRightHand(const BlockPlan& b, const FieldSet& set, int columns, Workspace& ws) const;
    void multiplyTables(const BlockPlan& b, const UTable& table, std::size_t cols,
                        Workspace& ws) const;
    void multiply(const float* a, std::size_t lda, const float* b, std::size_t ldb, float* c,
                  std::size_t ldc, int rows, int cols, int depth) const {
        if (eigenProducts) {
            detail::multiplyEigen(a, lda, b, ldb, c, ldc, rows, cols, depth);
        } else {
            detail::multiply(a, lda, b, ldb, c, ldc, rows, cols, depth, wideVectors);
        }
    }
};

void SurfaceEvaluator::Impl::plan(const std::vector<GridBlock>& blocks,
                                  const std::vector<double>& levelSpacings, int fieldCount) {
    // Item widths whose column count (fields x width) fills the kernel's 6-column blocks.
    const int multiple = 6 / std::gcd(fieldCount, 6);
    countKept(levelSpacings);
    if (prep.generation() != tableGeneration) {
        tables.clear();
        tableGeneration = prep.generation();
    }
    plans.resize(blocks.size());
    items.clear();
    choosePaths(blocks, static_cast<int>(levelSpacings.size()), fieldCount);
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        BlockPlan& b = plans[i];
        planBlock(blocks[i], levelSpacings, b);
        if (levelPaths[blocks[i].level] == GridPath::nufft) {
            continue; // on its level's lattice, no tables
        }
        b.table = findOrAddTable(b);
        addItems(static_cast<int>(i), b, multiple);
    }
    const std::size_t size =
        tables.empty() ? 0 : tables.back().offset + tables.back().rows * tables.back().kAll;
    sortItems();
    cosU.resize(size);
    sinU.resize(size);
}

// Per level, the direct sum or the NUFFT (forced by EvaluatorParams::gridPath, else the cheaper
// by the cost model of NufftGrid.h), and the level's lattice for the NUFFT.
void SurfaceEvaluator::Impl::choosePaths(const std::vector<GridBlock>& blocks, int levels,
                                         int fieldCount) {
    levelPaths.assign(static_cast<std::size_t>(levels), GridPath::direct);
    lattices.resize(static_cast<std::size_t>(levels));
    levelSettings.resize(static_cast<std::size_t>(levels));
    settingsChosen.resize(static_cast<std::size_t>(levels), 0);
    nufftOrder.clear();
    std::vector<std::size_t>& vertices = levelVertices;
    vertices.assign(static_cast<std::size_t>(levels), 0);
    for (const GridBlock& g : blocks) {
        if (g.level >= 0 && g.level < levels && g.nx > 0 && g.nz > 0) {
            vertices[g.level] += static_cast<std::size_t>(g.nx) * g.nz;
        }
    }
    for (int level = 0; level < levels; ++level) {
        if (vertices[level] == 0 || kept[level] == 0 || gridPath == GridPath::direct) {
            continue;
        }
        lattices[level] = detail::latticeOf(blocks, level);
        if (lattices[level].modes > limits::kMaxNufftLattice) {
            continue; // scattered blocks: the lattice would be far larger than the level
        }
        const int kKeep = level + 1 < levels ? kept[level + 1] : kept[level];
        const bool fades = kKeep < kept[level];
        const bool chosen = settingsChosen[level] != 0;
        levelSettings[level] = detail::cheaperSettings(
            kept[level], lattices[level].modes, vertices[level], fieldCount, fades, nufftTolerance,
            chosen ? &levelSettings[level] : nullptr);
        settingsChosen[level] = 1;
        bool useNufft = gridPath == GridPath::nufft;
        if (gridPath == GridPath::automatic) {
            // The direct sum runs on every thread; the NUFFT levels one per thread.
            const int parallel = std::max(1, std::min(threads, levels));
            const double direct =
                detail::directCost(kept[level], vertices[level], fieldCount, threads);
            const double fast =
                detail::nufftCost(kept[level], lattices[level].modes, vertices[level], fieldCount,
                                  fades, levelSettings[level]) /
                parallel;
            useNufft = fast < direct;
        }
        if (useNufft) {
            levelPaths[level] = GridPath::nufft;
            nufftOrder.push_back(level);
        }
    }
    if (nufftLevels.size() < static_cast<std::size_t>(levels)) {
        nufftLevels.resize(static_cast<std::size_t>(levels));
    }
}

// Components kept per level: a prefix of the order of increasing k.
void SurfaceEvaluator::Impl::countKept(const std::vector<double>& levelSpacings) {
    const std::size_t n = prep.size();
    const auto levels = static_cast<int>(levelSpacings.size());
    kept.assign(static_cast<std::size_t>(levels), 0);
    for (int level = 0; level < levels; ++level) {
        int count = 0;
        while (count < static_cast<int>(n) &&
               keptAtSpacing(prep.k()[count], levelSpacings[level])) {
            ++count;
        }
        kept[level] = count;
    }
}

// Checks a block and sets all of its plan but the table. Throws std::invalid_argument.
void SurfaceEvaluator::Impl::planBlock(const GridBlock& g, const std::vector<double>& levelSpacings,
                                       BlockPlan& b) const {
    const auto levels = static_cast<int>(levelSpacings.size());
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
    b.first = g.firstVertex;
    b.uIsX = g.nx >= g.nz;
    b.nu = b.uIsX ? g.nx : g.nz;
    b.nv = b.uIsX ? g.nz : g.nx;
    b.low = b.nu / 2;
    b.centre = b.nu % 2 == 1;
    b.strideU = b.uIsX ? 1 : g.nx;
    b.strideV = b.uIsX ? g.nx : 1;
    const double cx = g.originX + 0.5 * (g.nx - 1) * g.spacing;
    const double cz = g.originZ + 0.5 * (g.nz - 1) * g.spacing;
    b.uc = b.uIsX ? cx : cz;
    b.vc = b.uIsX ? cz : cx;
    b.spacing = g.spacing;
    b.kAll = kept[g.level];
    b.kKeep = g.level + 1 < levels ? kept[g.level + 1] : b.kAll;
}

// The index of the table of b's shape, added (not yet built) if there is none. Blocks of the same
// shape share one table (a ring's opposite sides, frame after frame).
int SurfaceEvaluator::Impl::findOrAddTable(const BlockPlan& b) {
    const auto same = [&](const UTable& t) {
        return t.uIsX == b.uIsX && t.nu == b.nu && t.spacing == b.spacing && t.kAll == b.kAll;
    };
    const auto found = std::find_if(tables.begin(), tables.end(), same);
    if (found != tables.end()) {
        return static_cast<int>(found - tables.begin());
    }
    UTable t;
    t.uIsX = b.uIsX;
    t.nu = b.nu;
    t.spacing = b.spacing;
    t.kAll = b.kAll;
    t.rows = roundUpRows(static_cast<std::size_t>(b.low));
    t.offset = tables.empty() ? 0 : tables.back().offset + tables.back().rows * tables.back().kAll;
    tables.push_back(t);
    return static_cast<int>(tables.size()) - 1;
}

// Splits the block's columns into equal items of at most kItemColumns, each a multiple of
// `multiple` wide (but the block's last).
void SurfaceEvaluator::Impl::addItems(int block, const BlockPlan& b, int multiple) {
    const int parts = std::max(1, (b.nv + kItemColumns - 1) / kItemColumns);
    const int width =
        std::min(b.nv, ((b.nv + parts - 1) / parts + multiple - 1) / multiple * multiple);
    for (int v0 = 0; v0 < b.nv; v0 += width) {
        items.push_back({block, v0, std::min(b.nv, v0 + width)});
    }
}

// Largest items first, so the last items the threads pick up are small ones and they finish
// together (longest-processing-time-first).
// (std::sort, not stable_sort: the latter may allocate a buffer; ties go by position.)
void SurfaceEvaluator::Impl::sortItems() {
    const auto work = [&](const Item& i) {
        const BlockPlan& p = plans[i.block];
        return static_cast<long>(p.low + 1) * p.kAll * (i.v1 - i.v0);
    };
    std::sort(items.begin(), items.end(), [&](const Item& a, const Item& b) {
        const long wa = work(a), wb = work(b);
        return wa != wb ? wa > wb : (a.block != b.block ? a.block < b.block : a.v0 < b.v0);
    });
}

ItemSize SurfaceEvaluator::Impl::itemSize(const Item& item, int fieldCount) const {
    const BlockPlan& b = plans[item.block];
    const std::size_t cols = static_cast<std::size_t>(fieldCount) * (item.v1 - item.v0);
    ItemSize size;
    size.components = b.kAll;
    size.keep = b.kKeep * cols;
    size.fade = (b.kAll - b.kKeep) * cols;
    size.products = tables[b.table].rows * cols;
    size.columns = cols;
    size.low = b.low;
    return size;
}

void SurfaceEvaluator::Impl::buildTable(const UTable& t) {
    const double* ku = t.uIsX ? prep.kx().data() : prep.kz().data();
    const int low = t.nu / 2;
    double arg[64];
    for (int c = 0; c < t.kAll; ++c) {
        float* cu = cosU.data() + t.offset + static_cast<std::size_t>(c) * t.rows;
        float* su = sinU.data() + t.offset + static_cast<std::size_t>(c) * t.rows;
        for (int r0 = 0; r0 < low; r0 += 64) {
            const int count = std::min(64, low - r0);
            for (int r = 0; r < count; ++r) {
                arg[r] = ku[c] * ((r0 + r - 0.5 * (t.nu - 1)) * t.spacing);
            }
            detail::sincosToFloat(arg, static_cast<std::size_t>(count), su + r0, cu + r0);
        }
        std::fill(cu + low, cu + t.rows, 0.0F);
        std::fill(su + low, su + t.rows, 0.0F);
    }
}

void SurfaceEvaluator::Impl::evaluateItem(const Item& item, const FieldSet& set, const float* fade,
                                          unsigned fields, const SurfaceOutput& out,
                                          Workspace& ws) {
    const BlockPlan& b = plans[item.block];
    const UTable& table = tables[b.table];
    const int columns = item.v1 - item.v0;
    const std::size_t cols = static_cast<std::size_t>(set.count) * columns;

    ws.fit(itemSize(item, set.count));
    startColumns(item, b, ws);
    fillRightHand(b, set, columns, ws);
    multiplyTables(b, table, cols, ws);
    // Combine the halves (and the faded part) and write each column's vertices.
    for (int j = 0; j < columns; ++j) {
        writeColumn(b, set, item.v0, columns, j, table.rows, fade, fields, out, ws);
    }
}

// Per component: psi = k . centre + phi - w t mod 2 pi in double (DESIGN.md section 5), the
// angle zeta = kv v + psi of the first column and its step kv s per column. Columns advance
// by rotation in double: after at most kItemColumns steps the error is ~1e-14 rad.
void SurfaceEvaluator::Impl::startColumns(const Item& item, const BlockPlan& b,
                                          Workspace& ws) const {
    const int kAll = b.kAll;
    const double* ku = b.uIsX ? prep.kx().data() : prep.kz().data();
    const double* kv = b.uIsX ? prep.kz().data() : prep.kx().data();
    const double v0 = (item.v0 - 0.5 * (b.nv - 1)) * b.spacing;
    for (int c = 0; c < kAll; ++c) {
        ws.phase[c] =
            detail::reduceTwoPi(detail::productModTwoPi(ku[c], b.uc) +
                                detail::productModTwoPi(kv[c], b.vc) + prep.phaseAtT()[c]);
        ws.scratch[c] = kv[c] * v0 + ws.phase[c];
    }
    detail::sincosArray(ws.scratch.data(), kAll, ws.sinZ.data(), ws.cosZ.data());
    for (int c = 0; c < kAll; ++c) {
        ws.scratch[c] = kv[c] * b.spacing;
    }
    detail::sincosArray(ws.scratch.data(), kAll, ws.sinStep.data(), ws.cosStep.data());
}

// Right-hand matrices: with zeta = kv v + psi, a cosine field has rows w cos(zeta) (A) and
// w sin(zeta) (B), a sine field w sin(zeta) and -w cos(zeta); then for u = -+|u_r|
// field = P -+ Q with P = cos(ku u_r) A, Q = sin(ku u_r) B (u_r < 0 in the tables).
void SurfaceEvaluator::Impl::fillRightHand(const BlockPlan& b, const FieldSet& set, int columns,
                                           Workspace& ws) const {
    const int nf = set.count;
    const int kAll = b.kAll, kKeep = b.kKeep, kFade = b.kAll - b.kKeep;
    const std::size_t n = prep.size();
    const float* weight = prep.weightFloat().data();
    for (int j = 0; j < columns; ++j) {
        for (int c = 0; c < kAll; ++c) {
            ws.cosV[c] = static_cast<float>(ws.cosZ[c]);
            ws.sinV[c] = static_cast<float>(ws.sinZ[c]);
            const double cz = ws.cosZ[c] * ws.cosStep[c] - ws.sinZ[c] * ws.sinStep[c];
            ws.sinZ[c] = ws.sinZ[c] * ws.cosStep[c] + ws.cosZ[c] * ws.sinStep[c];
            ws.cosZ[c] = cz;
        }
        for (int s = 0; s < nf; ++s) {
            const int id = set.ids[s];
            const float* w = weight + id * n;
            const float* first = kSineField[id] ? ws.sinV.data() : ws.cosV.data();
            const float* second = kSineField[id] ? ws.cosV.data() : ws.sinV.data();
            const float sign = kSineField[id] ? -1.0F : 1.0F;
            const std::size_t col = static_cast<std::size_t>(s) * columns + j;
            float* ak = ws.aKeep.data() + col * kKeep;
            float* bk = ws.bKeep.data() + col * kKeep;
            for (int c = 0; c < kKeep; ++c) {
                ak[c] = w[c] * first[c];
                bk[c] = sign * w[c] * second[c];
            }
            ws.centreKeep[col] = b.centre ? sumFloats(ak, kKeep) : 0.0F;
            float* af = ws.aFade.data() + col * kFade;
            float* bf = ws.bFade.data() + col * kFade;
            for (int c = 0; c < kFade; ++c) {
                af[c] = w[kKeep + c] * first[kKeep + c];
                bf[c] = sign * w[kKeep + c] * second[kKeep + c];
            }
            ws.centreFade[col] = b.centre ? sumFloats(af, kFade) : 0.0F;
        }
    }
}

// The products P = cos(ku u_r) A and Q = sin(ku u_r) B of the kept and the faded components.
void SurfaceEvaluator::Impl::multiplyTables(const BlockPlan& b, const UTable& table,
                                            std::size_t cols, Workspace& ws) const {
    const int kKeep = b.kKeep, kFade = b.kAll - b.kKeep;
    const std::size_t rows = table.rows;
    const float* cu = cosU.data() + table.offset;
    const float* su = sinU.data() + table.offset;
    const auto irows = static_cast<int>(rows);
    const auto icols = static_cast<int>(cols);
    multiply(cu, rows, ws.aKeep.data(), kKeep, ws.pKeep.data(), rows, irows, icols, kKeep);
    multiply(su, rows, ws.bKeep.data(), kKeep, ws.qKeep.data(), rows, irows, icols, kKeep);
    if (kFade > 0) {
        multiply(cu + rows * kKeep, rows, ws.aFade.data(), kFade, ws.pFade.data(), rows, irows,
                 icols, kFade);
        multiply(su + rows * kKeep, rows, ws.bFade.data(), kFade, ws.qFade.data(), rows, irows,
                 icols, kFade);
    }
}

SurfaceEvaluator::SurfaceEvaluator(const EvaluatorParams& params)
    : m_impl(std::make_unique<Impl>()) {
    detail::requireIn("EvaluatorParams::threads", static_cast<long long>(params.threads),
                      limits::kEvaluatorThreads);
    detail::requireInRange("EvaluatorParams::choppiness", params.choppiness, 0.0, 10.0,
                           "in [0, 10]");
    const unsigned hardware = std::thread::hardware_concurrency();
    m_impl->threads =
        params.threads > 0 ? params.threads : static_cast<int>(std::max(1U, hardware));
    m_impl->choppiness = params.choppiness;
    m_impl->eigenProducts = params.eigenProducts;
    m_impl->wideVectors = params.wideVectors;
    const auto path = static_cast<int>(params.gridPath);
    if (path < 0 || path > static_cast<int>(GridPath::nufft)) {
        throw std::invalid_argument(
            "EvaluatorParams::gridPath must be GridPath::automatic, direct or nufft (got " +
            std::to_string(path) + ")");
    }
    m_impl->gridPath = params.gridPath;
    m_impl->workspaces.resize(m_impl->threads);
    m_impl->pool = std::make_unique<detail::WorkerPool>(m_impl->threads);
}

SurfaceEvaluator::~SurfaceEvaluator() = default;
SurfaceEvaluator::SurfaceEvaluator(SurfaceEvaluator&&) noexcept = default;
SurfaceEvaluator& SurfaceEvaluator::operator=(SurfaceEvaluator&&) noexcept = default;

int SurfaceEvaluator::threads() const {
    return m_impl->threads;
}

GridPath SurfaceEvaluator::lastGridPath(int level) const {
    const std::vector<GridPath>& paths = m_impl->levelPaths;
    return level >= 0 && level < static_cast<int>(paths.size()) ? paths[level]
                                                                : GridPath::automatic;
}

void SurfaceEvaluator::evaluateGrid(const std::vector<WaveComponent>& components,
                                    const ViewGrid& grid, double t, unsigned fields,
                                    const SurfaceOutput& out) {
    std::vector<double>& spacings = m_impl->gridSpacings;
    spacings.resize(grid.levelCount());
    for (int level = 0; level < grid.levelCount(); ++level) {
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
    // Tables only change with the components' k and theta (a wind change), not per frame.
    if (std::any_of(impl.tables.begin(), impl.tables.end(),
                    [](const UTable& table) { return !table.built; })) {
        auto build = [&impl](std::size_t i, int) {
            if (!impl.tables[i].built) {
                impl.buildTable(impl.tables[i]);
            }
        };
        impl.pool->run(impl.tables.size(), build);
        for (UTable& table : impl.tables) {
            table.built = true;
        }
    }
    ItemSize largest;
    for (const Item& item : impl.items) {
        largest.maximise(impl.itemSize(item, set.count));
    }
    for (Workspace& ws : impl.workspaces) {
        ws.fit(largest);
    }
    auto evaluate = [&](std::size_t i, int slot) {
        impl.evaluateItem(impl.items[i], set, fade, fields, out, impl.workspaces[slot]);
    };
    impl.pool->run(impl.items.size(), evaluate);
    if (impl.nufftOrder.empty()) {
        return;
    }
    // One item per NUFFT level (each has its own transforms), then the blocks from the lattices.
    const int levels = static_cast<int>(levelSpacings.size());
    auto transform = [&](std::size_t i, int) {
        const int level = impl.nufftOrder[i];
        const int kKeep = level + 1 < levels ? impl.kept[level + 1] : impl.kept[level];
        impl.nufftLevels[level].evaluate(impl.prep, impl.lattices[level], impl.kept[level], kKeep,
                                         set, impl.levelSettings[level]);
    };
    impl.pool->run(impl.nufftOrder.size(), transform);
    auto write = [&](std::size_t i, int) {
        const GridBlock& g = blocks[i];
        if (g.nx > 0 && g.nz > 0 && impl.levelPaths[g.level] == GridPath::nufft) {
            impl.nufftLevels[g.level].writeBlock(g, fade, fields, out);
        }
    };
    impl.pool->run(blocks.size(), write);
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
    detail::evaluatePointsKernel(impl.prep, impl.points, x0, z0, count, fields, *impl.pool, out);
}

} // namespace seastate::core
