// Cost of building the view grid, which happens whenever the viewpoint crosses a snap step.
#include <seastate/core/grid/ViewGrid.h>

#include <benchmark/benchmark.h>

using namespace seastate::core;

namespace {

// Arguments: M, L. The viewpoint moves by 2 d per iteration so every build is a new snap.
void buildGrid(benchmark::State& state) {
    ViewGridParams p;
    p.cellsPerLevel = static_cast<int>(state.range(0));
    p.levels = static_cast<int>(state.range(1));
    p.viewX = 1e6;
    p.viewZ = -1e6;
    std::size_t vertices = 0;
    for (auto _ : state) {
        const ViewGrid grid(p, 2.5, 9.8);
        vertices = grid.vertexCount();
        benchmark::DoNotOptimize(grid.triangles().data());
        p.viewX += 2 * grid.spacing();
    }
    state.counters["vertices"] = static_cast<double>(vertices);
    state.counters["vertices/s"] = benchmark::Counter(
        static_cast<double>(vertices), benchmark::Counter::kIsIterationInvariantRate);
}

// The same, rebuilding one grid in place (what a viewer following the camera does).
void rebuildGrid(benchmark::State& state) {
    ViewGridParams p;
    p.cellsPerLevel = static_cast<int>(state.range(0));
    p.levels = static_cast<int>(state.range(1));
    p.viewX = 1e6;
    p.viewZ = -1e6;
    ViewGrid grid(p, 2.5, 9.8);
    for (auto _ : state) {
        p.viewX += 2 * grid.spacing();
        grid.rebuild(p, 2.5, 9.8);
        benchmark::DoNotOptimize(grid.triangles().data());
    }
    state.counters["vertices"] = static_cast<double>(grid.vertexCount());
    state.counters["vertices/s"] = benchmark::Counter(
        static_cast<double>(grid.vertexCount()), benchmark::Counter::kIsIterationInvariantRate);
}

} // namespace

BENCHMARK(rebuildGrid)
    ->Args({128, 3})
    ->Args({128, 5})
    ->Args({256, 3})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(buildGrid)->Args({128, 3})->Args({128, 5})->Args({256, 3})->Unit(benchmark::kMicrosecond);
