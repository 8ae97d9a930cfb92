// Once its first frame has run, the grid evaluator allocates nothing per frame (docs/evaluator.md,
// "No allocation per frame"): checked on the direct path and, disabled below until it holds, on
// the NUFFT path. Every heap allocation of the process is counted: malloc and its kin are replaced
// by counters that forward to glibc's own allocator, which catches operator new (libstdc++ calls
// malloc), Eigen's buffers (malloc) and FFTW's (memalign) alike. The replacement holds for the
// whole process, so this file is an executable of its own (never batched in a unity build).
#include "evaluation/NonUniformFft.h"

#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/WaveComponent.h>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <complex>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <malloc.h>
#include <memory>
#include <string>
#include <utility>
#include <vector>

using namespace seastate::core;

namespace {

std::atomic<std::size_t> allocationCount{0};

void countAllocation() {
    allocationCount.fetch_add(1, std::memory_order_relaxed);
}

} // namespace

// The replacements (glibc manual, "Replacing malloc"): each counts, then calls glibc's own
// allocator under its internal name, so every block is glibc's and free and malloc_usable_size
// stay glibc's.
// NOLINTBEGIN(bugprone-reserved-identifier, readability-identifier-naming): C library names.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void* __libc_valloc(std::size_t size);
void* __libc_pvalloc(std::size_t size);

void* malloc(std::size_t size) noexcept {
    countAllocation();
    return __libc_malloc(size);
}

void* calloc(std::size_t count, std::size_t size) noexcept {
    countAllocation();
    return __libc_calloc(count, size);
}

void* realloc(void* pointer, std::size_t size) noexcept {
    countAllocation();
    return __libc_realloc(pointer, size);
}

void* memalign(std::size_t alignment, std::size_t size) noexcept {
    countAllocation();
    return __libc_memalign(alignment, size);
}

void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
    countAllocation();
    return __libc_memalign(alignment, size);
}

int posix_memalign(void** result, std::size_t alignment, std::size_t size) noexcept {
    countAllocation();
    if (alignment == 0 || alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) {
        return EINVAL;
    }
    void* pointer = __libc_memalign(alignment, size);
    if (pointer == nullptr) {
        return ENOMEM;
    }
    *result = pointer;
    return 0;
}

void* valloc(std::size_t size) noexcept {
    countAllocation();
    return __libc_valloc(size);
}

void* pvalloc(std::size_t size) noexcept {
    countAllocation();
    return __libc_pvalloc(size);
}
}
// NOLINTEND(bugprone-reserved-identifier, readability-identifier-naming)

namespace {

// Where the control test's allocations go, so that the compiler cannot drop them unused.
void* volatile sink = nullptr;

/// The seven outputs of `count` vertices, side by side in `buffer`.
SurfaceOutput outputsIn(std::vector<float>& buffer, std::size_t count) {
    buffer.assign(7 * count, 0.0F);
    float* p = buffer.data();
    return {
        p, p + count, p + 2 * count, p + 3 * count, p + 4 * count, p + 5 * count, p + 6 * count};
}

const char* pathName(GridPath path) {
    return path == GridPath::nufft ? "nufft" : "direct";
}

// A finest spacing (m) with which every level of the 10 m/s sea has components that fade
// (SurfaceEvaluatorTest), so the fade weights are applied on every level.
constexpr double kFadingSpacing = 3.0;
// The viewpoint moves this far each frame (m), a few finest spacings: the grid is rebuilt at new
// origins now and then (outside the counted calls), as when a camera flies.
constexpr double kViewpointStep = 7.0;
constexpr int kFrames = 8; // one warm-up frame, then 7 counted ones

} // namespace

TEST(FrameAllocations, theCounterSeesEveryAllocator) {
    // Control: each way core and its libraries take memory adds to the count (else a path that
    // allocated could pass unseen).
    const auto counted = [](auto allocate) {
        const std::size_t before = allocationCount.load();
        allocate();
        return allocationCount.load() - before;
    };
    EXPECT_GE(counted([] {
                  const auto p = std::make_unique<double>(1.0);
                  sink = p.get();
              }),
              1U);
    EXPECT_GE(counted([] {
                  std::vector<float> v(1000);
                  sink = v.data();
              }),
              1U);
    EXPECT_GE(counted([] {
                  Eigen::MatrixXd m(40, 40);
                  sink = m.data();
              }),
              1U);
    EXPECT_GE(counted([] {
                  void* p = nullptr;
                  ASSERT_EQ(posix_memalign(&p, 64, 4096), 0);
                  sink = p;
                  std::free(p);
              }),
              1U);
    EXPECT_GE(counted([] {
                  void* p = memalign(64, 4096); // fftw_malloc's
                  sink = p;
                  std::free(p);
              }),
              1U);
    EXPECT_GE(counted([] {
                  void* p = std::aligned_alloc(64, 4096);
                  sink = p;
                  std::free(p);
              }),
              1U);
}

namespace {

/// A dense sea (10 m/s over 128 directions) on a 128 x 3 grid whose levels fade, on `path`,
/// displacement alone and all fields, one and two threads: frames 2 to kFrames, at later times
/// and a moving viewpoint, allocate nothing.
void expectNoAllocationAfterTheFirstFrame(GridPath path) {
    SeaParams sea;
    sea.windSpeed = 10.0;
    sea.directions = 128;
    const ComponentSet set = buildComponents(sea);
    ASSERT_GT(set.components.size(), 1000U);
    const ViewGridParams firstView{128, 3, kFadingSpacing, 0.0, 0.0};
    for (const unsigned fields : {unsigned{kDisplacement}, unsigned{kAllFields}}) {
        for (const int threads : {1, 2}) {
            const std::string what = std::string(pathName(path)) + ", fields " +
                                     std::to_string(fields) + ", " + std::to_string(threads) +
                                     " thread(s)";
            SCOPED_TRACE(what);
            ViewGrid grid(firstView, set.band.wMax, set.params.gravity);
            std::vector<float> buffer;
            const SurfaceOutput out = outputsIn(buffer, grid.vertexCount());
            SurfaceEvaluator evaluator(EvaluatorParams{threads, 1.0, false, true, path});
            const std::size_t beforeFirst = allocationCount.load();
            evaluator.evaluateGrid(set.components, grid, 0.0, fields, out);
            const std::size_t first = allocationCount.load() - beforeFirst;
            std::size_t later = 0;
            for (int frame = 1; frame < kFrames; ++frame) {
                ViewGridParams view = firstView;
                view.viewX = kViewpointStep * frame;
                view.viewZ = -0.5 * kViewpointStep * frame;
                if (!grid.isCurrentFor(view.viewX, view.viewZ)) {
                    grid.rebuild(view, set.band.wMax, set.params.gravity);
                }
                const std::size_t before = allocationCount.load();
                evaluator.evaluateGrid(set.components, grid, 0.05 * frame, fields, out);
                later += allocationCount.load() - before;
            }
            for (int level = 0; level < grid.levelCount(); ++level) {
                EXPECT_EQ(evaluator.lastGridPath(level), path) << "level " << level;
            }
            EXPECT_GT(first, 0U); // the first frame makes the buffers (and, for the NUFFT, plans)
            EXPECT_EQ(later, 0U);
            std::printf("%s, K %zu: %zu allocations in the first frame, %zu in the next %d\n",
                        what.c_str(), set.components.size(), first, later, kFrames - 1);
        }
    }
}

} // namespace

TEST(FrameAllocations, directPathFramesAllocateNothingAfterTheFirst) {
    expectNoAllocationAfterTheFirstFrame(GridPath::direct);
}

// The NUFFT's FFTW plans are made without buffered algorithms, whose execute allocates a copy
// buffer per plane each time (815 allocations a frame here with the buffered in-place plans).
TEST(FrameAllocations, nufftPathFramesAllocateNothingAfterTheFirst) {
    expectNoAllocationAfterTheFirstFrame(GridPath::nufft);
}

TEST(FrameAllocations, everyNufftShapeTransformsWithoutAllocating) {
    // Every FFT size the chooser may pick for the default 128-cell lattice, and a 256-cell one's
    // ends, at every plane count: FFTW's plan for it must not allocate on execute, whatever
    // algorithm FFTW_MEASURE settles on.
    using seastate::core::detail::NonUniformFft2d;
    using seastate::core::detail::nufftGridCandidates;
    using seastate::core::detail::nufftWidth;
    std::vector<std::pair<int, int>> shapes; // modes, grid
    for (const int grid : nufftGridCandidates(129)) {
        shapes.emplace_back(129, grid);
    }
    const std::vector<int> large = nufftGridCandidates(257);
    shapes.emplace_back(257, large.front());
    shapes.emplace_back(257, large.back());
    for (const auto& [modes, grid] : shapes) {
        for (const int planes : {1, 2, 3, 4}) {
            const double sigma = static_cast<double>(grid) / modes;
            NonUniformFft2d fft(modes, planes, nufftWidth(1e-7, sigma), sigma);
            fft.transform(); // a first execute may set things up
            const std::size_t before = allocationCount.load();
            fft.clear();
            const std::complex<double> q[4] = {{1.0, 0.5}, {0.25, -1.0}, {0.5, 0.5}, {-1.0, 0.0}};
            fft.spreadPair(0.3, -1.2, q, q, planes);
            fft.transform();
            EXPECT_EQ(allocationCount.load() - before, 0U)
                << modes << " modes, grid " << grid << ", " << planes << " planes";
        }
    }
}
