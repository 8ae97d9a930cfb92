// bench_evaluate: the fast evaluator on the default view grid (10 m/s, 16 directions, M = 128,
// L = 3) and at arbitrary points, against the reference evaluator timed in the same run and
// against the float FMA peak of this machine (also measured here).
//
// Counters: ms_min and ms_median (wall time per call: the machine is shared, the minimum is the
// least disturbed call), and from ms_min: comp_pts_s (component-point evaluations per second),
// x_reference (reference time for the same work / fast time; the reference runs on one thread,
// one vertex at a time over a subset: median per-vertex time, scaled), pct_avx2_peak and
// pct_avx512_peak (achieved float FLOP/s over the 256- and 512-bit FMA loops' on the same thread
// count; a grid field costs one FMA = 2 flops per component-point). gridPath's `wide` 1 lets the
// evaluator use AVX-512 where the CPU has it, 0 keeps AVX2.
//
// Dense seas beside FFTW (when the build finds it): FFTW's 512^2 complex-to-real transforms, 3
// (displacement) or 8 (all fields) per frame with the spectrum copied in before each (the least a
// per-frame FFT step does), and the evaluator on seas of K = 336 (default), 960 (the 41010
// record closest to 973), 2688 (128 directions) and 21504 (1024 directions) over 128- and 256-cell
// grids, one thread each. x_fftw is FFTW's ms_min for the same field count over the evaluator's
// (above 1: SeaState is faster).
#include <seastate/core/evaluation/ReferenceEvaluator.h>
#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/measured/SpectrumText.h>
#include <seastate/core/spectra/ComponentSet.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <immintrin.h>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#if defined(SEASTATE_HAVE_FFTW)
#include <fftw3.h>
#endif

using namespace seastate::core;
using Clock = std::chrono::steady_clock;

namespace {

// ---- float FMA peak ----------------------------------------------------------------------

// 12 independent chains of vector FMAs: enough to cover the FMA latency on two pipes. One loop
// per vector width, the AVX-512 one compiled for it by a target attribute and run only where the
// CPU has AVX-512 (as the evaluator's kernels are).
template <typename V, typename Set1, typename Fma>
float fmaChains(long iterations, float seed, Set1 set1, Fma fma, float (*first)(V)) {
    V acc[12];
    for (int i = 0; i < 12; ++i) {
        acc[i] = set1(seed + static_cast<float>(i));
    }
    const V a = set1(0.999999F), b = set1(1e-7F);
    for (long n = 0; n < iterations; ++n) {
        for (V& x : acc) {
            x = fma(x, a, b);
        }
    }
    V sum = acc[0];
    for (int i = 1; i < 12; ++i) {
        sum = fma(sum, a, acc[i]);
    }
    return first(sum);
}

float fmaLoop256(long iterations, float seed) {
    return fmaChains<__m256>(
        iterations, seed, [](float v) { return _mm256_set1_ps(v); },
        [](__m256 a, __m256 b, __m256 c) { return _mm256_fmadd_ps(a, b, c); },
        [](__m256 v) { return _mm256_cvtss_f32(v); });
}

// Written out rather than through fmaChains: a lambda does not inherit the target attribute.
__attribute__((target("avx512f"))) float fmaLoop512(long iterations, float seed) {
    __m512 acc[12];
    for (int i = 0; i < 12; ++i) {
        acc[i] = _mm512_set1_ps(seed + static_cast<float>(i));
    }
    const __m512 a = _mm512_set1_ps(0.999999F), b = _mm512_set1_ps(1e-7F);
    for (long n = 0; n < iterations; ++n) {
        for (__m512& x : acc) {
            x = _mm512_fmadd_ps(x, a, b);
        }
    }
    __m512 sum = acc[0];
    for (int i = 1; i < 12; ++i) {
        sum = _mm512_fmadd_ps(sum, a, acc[i]);
    }
    return _mm512_cvtss_f32(sum);
}

bool cpuHasAvx512() {
    return __builtin_cpu_supports("avx512f") != 0;
}

std::map<std::pair<int, int>, double>& peakFlops() { // GFLOP/s per (width, threads), by fmaPeak
    static std::map<std::pair<int, int>, double> peak;
    return peak;
}

void fmaPeak(benchmark::State& state) {
    const int width = static_cast<int>(state.range(0)); // bits: 256 or 512
    const int threads = static_cast<int>(state.range(1));
    if (width == 512 && !cpuHasAvx512()) {
        state.SkipWithError("no AVX-512 on this CPU");
        return;
    }
    constexpr long kLoops = 2'000'000;
    const double flopsPerLoop = 12.0 * (width / 32.0) * 2; // 12 chains of width/32 floats
    double best = 0.0;
    for (auto _ : state) {
        const auto start = Clock::now();
        std::vector<std::thread> pool;
        pool.reserve(static_cast<std::size_t>(threads));
        std::vector<float> sink(threads);
        for (int i = 0; i < threads; ++i) {
            pool.emplace_back([&, i] {
                sink[i] = width == 512 ? fmaLoop512(kLoops, static_cast<float>(i))
                                       : fmaLoop256(kLoops, static_cast<float>(i));
            });
        }
        for (std::thread& t : pool) {
            t.join();
        }
        benchmark::DoNotOptimize(sink.data());
        const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
        best = std::max(best, flopsPerLoop * kLoops * threads / seconds * 1e-9);
    }
    double& stored = peakFlops()[{width, threads}];
    stored = std::max(stored, best);
    state.counters["GFLOPs"] = best;
}
BENCHMARK(fmaPeak)
    ->ArgNames({"bits", "threads"})
    ->ArgsProduct({{256, 512}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// ---- scene -------------------------------------------------------------------------------

struct Scene {
    ComponentSet set;
    ViewGrid grid;
    std::vector<std::vector<WaveComponent>> kept; // per level: the components it keeps
    double componentPoints = 0.0;                 // per frame
    double referenceFrameSeconds = 0.0;           // the reference for the same frame, one thread
    std::vector<double> px, pz;                   // points for the point path
    double referencePointSeconds = 0.0;           // per point, all components

    Scene() : set(buildComponents(seaParams())), grid({}, set.band.wMax, set.params.gravity) {
        const int levels = grid.params().levels;
        kept.resize(levels);
        for (const WaveComponent& c : set.components) {
            for (int level = 0; level < grid.levelsKept(c.k); ++level) {
                kept[level].push_back(c);
            }
        }
        for (std::uint8_t level : grid.vertexLevel()) {
            componentPoints += static_cast<double>(kept[level].size());
        }
        // The reference, one vertex at a time (about 17 us each, short enough that few calls are
        // preempted on the shared machine): the median per-vertex time times the vertex count.
        std::vector<double> times;
        for (int pass = 0; pass < 3; ++pass) {
            for (std::size_t v = 0; v < grid.vertexCount(); v += 97) {
                const auto start = Clock::now();
                benchmark::DoNotOptimize(evaluateReference(kept[grid.vertexLevel()[v]],
                                                           grid.restX()[v], grid.restZ()[v], 7.0));
                times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
            }
        }
        referenceFrameSeconds = median(times) * static_cast<double>(grid.vertexCount());
        for (std::size_t v = 0; v < grid.vertexCount(); v += 10) {
            px.push_back(grid.restX()[v] + 1e6);
            pz.push_back(grid.restZ()[v] - 1e6);
        }
        times.clear();
        for (int pass = 0; pass < 3; ++pass) {
            for (std::size_t i = 0; i < px.size(); i += 10) {
                const auto start = Clock::now();
                benchmark::DoNotOptimize(evaluateReference(set.components, px[i], pz[i], 7.0));
                times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
            }
        }
        referencePointSeconds = median(times);
    }

    static double median(std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    }

    static SeaParams seaParams() {
        SeaParams p;
        p.windSpeed = 10.0;
        p.directions = 16;
        return p;
    }
};

const Scene& scene() {
    static const Scene s;
    return s;
}

struct Buffers {
    std::vector<float> dx, dy, dz, nx, ny, nz, j;
    explicit Buffers(std::size_t n) : dx(n), dy(n), dz(n), nx(n), ny(n), nz(n), j(n) {}
    SurfaceOutput output() {
        return {dx.data(), dy.data(), dz.data(), nx.data(), ny.data(), nz.data(), j.data()};
    }
};

// Grid fields a request computes (docs/evaluator.md): 3 for displacement, 8 for everything.
int fieldCount(unsigned fields) {
    return fields == kAllFields ? 8 : 3;
}

// Per-call wall times; the machine is shared, so the minimum (least disturbed) call is the
// figure of merit and the median is reported beside it.
struct Timings {
    std::vector<double> seconds;
    double min() const { return *std::min_element(seconds.begin(), seconds.end()); }
    double median() {
        std::sort(seconds.begin(), seconds.end());
        return seconds[seconds.size() / 2];
    }
};

void report(benchmark::State& state, int threads, Timings& timings, double componentPoints,
            double referenceSeconds, double flopsPerFrame) {
    const double best = timings.min();
    state.counters["ms_min"] = best * 1e3;
    state.counters["ms_median"] = timings.median() * 1e3;
    state.counters["comp_pts_s"] = componentPoints / best;
    state.counters["x_reference"] = referenceSeconds / best;
    for (const int width : {256, 512}) {
        const auto peak = peakFlops().find({width, threads});
        if (peak != peakFlops().end() && flopsPerFrame > 0.0) {
            state.counters[width == 256 ? "pct_avx2_peak" : "pct_avx512_peak"] =
                100.0 * flopsPerFrame / best * 1e-9 / peak->second;
        }
    }
}

// ---- grid path ---------------------------------------------------------------------------

void gridPath(benchmark::State& state) {
    const Scene& s = scene();
    const auto fields = static_cast<unsigned>(state.range(0));
    const int threads = static_cast<int>(state.range(1));
    EvaluatorParams params{threads, 1.0, state.range(2) != 0};
    params.wideVectors = state.range(3) != 0;
    SurfaceEvaluator evaluator(params);
    Buffers out(s.grid.vertexCount());
    double t = 0.0;
    Timings timings;
    evaluator.evaluateGrid(s.set.components, s.grid, t, fields, out.output()); // sizes buffers
    for (auto _ : state) {
        const auto start = Clock::now();
        evaluator.evaluateGrid(s.set.components, s.grid, t, fields, out.output());
        timings.seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
        t += 1.0 / 60.0;
        benchmark::DoNotOptimize(out.dy.data());
    }
    report(state, threads, timings, s.componentPoints, s.referenceFrameSeconds,
           s.componentPoints * 2.0 * fieldCount(fields));
}
BENCHMARK(gridPath)
    ->ArgNames({"fields", "threads", "eigen", "wide"})
    ->ArgsProduct({{kDisplacement, kAllFields}, {1, 2}, {0}, {0, 1}})
    ->Args({kDisplacement, 1, 1, 0})
    ->Args({kDisplacement, 2, 1, 0})
    ->Args({kAllFields, 1, 1, 0})
    ->Args({kAllFields, 2, 1, 0})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// ---- point path --------------------------------------------------------------------------

void pointPath(benchmark::State& state) {
    const Scene& s = scene();
    const auto fields = static_cast<unsigned>(state.range(0));
    const int threads = static_cast<int>(state.range(1));
    SurfaceEvaluator evaluator(EvaluatorParams{threads, 1.0});
    Buffers out(s.px.size());
    double t = 1e6;
    Timings timings;
    for (auto _ : state) {
        const auto start = Clock::now();
        evaluator.evaluatePoints(s.set.components, s.px.data(), s.pz.data(), s.px.size(), t, fields,
                                 out.output());
        timings.seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
        t += 1.0 / 60.0;
        benchmark::DoNotOptimize(out.dy.data());
    }
    const auto n = static_cast<double>(s.px.size());
    report(state, threads, timings, n * static_cast<double>(s.set.components.size()),
           s.referencePointSeconds * n, 0.0);
}
BENCHMARK(pointPath)
    ->ArgNames({"fields", "threads"})
    ->Args({kDisplacement, 1})
    ->Args({kDisplacement, 2})
    ->Args({kAllFields, 1})
    ->Args({kAllFields, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// ---- dense seas and the FFT peer ---------------------------------------------------------

std::map<int, double>& fftwSeconds() { // FFTW's best frame per field count (3 or 8)
    static std::map<int, double> seconds;
    return seconds;
}

#if defined(SEASTATE_HAVE_FFTW)
// One thread, 512 x 512 real output per field from 512 x 257 complex coefficients.
void fftwPeer(benchmark::State& state) {
    constexpr int kN = 512;
    constexpr std::size_t kSpectrum = static_cast<std::size_t>(kN) * (kN / 2 + 1);
    const int transforms = static_cast<int>(state.range(0));
    const auto allocComplex = [](std::size_t n) {
        return std::unique_ptr<fftwf_complex, decltype(&fftwf_free)>(fftwf_alloc_complex(n),
                                                                     &fftwf_free);
    };
    auto pristine = allocComplex(kSpectrum);
    auto work = allocComplex(kSpectrum);
    std::unique_ptr<float, decltype(&fftwf_free)> out(
        fftwf_alloc_real(static_cast<std::size_t>(kN) * kN * transforms), &fftwf_free);
    fftwf_plan plan = fftwf_plan_dft_c2r_2d(kN, kN, work.get(), out.get(), FFTW_MEASURE);
    for (std::size_t i = 0; i < kSpectrum; ++i) { // after planning: MEASURE overwrites the arrays
        pristine.get()[i][0] = static_cast<float>(std::sin(0.37 * static_cast<double>(i)));
        pristine.get()[i][1] = static_cast<float>(std::cos(0.11 * static_cast<double>(i)));
    }
    Timings timings;
    for (auto _ : state) {
        const auto start = Clock::now();
        for (int f = 0; f < transforms; ++f) {
            std::memcpy(work.get(), pristine.get(), sizeof(fftwf_complex) * kSpectrum);
            fftwf_execute_dft_c2r(plan, work.get(),
                                  out.get() + static_cast<std::size_t>(f) * kN * kN);
        }
        timings.seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
        benchmark::DoNotOptimize(out.get());
    }
    fftwf_destroy_plan(plan);
    double& stored = fftwSeconds()[transforms];
    stored = stored > 0.0 ? std::min(stored, timings.min()) : timings.min();
    state.counters["ms_min"] = timings.min() * 1e3;
    state.counters["ms_median"] = timings.median() * 1e3;
}
BENCHMARK(fftwPeer)
    ->ArgName("transforms")
    ->Arg(3)
    ->Arg(8)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
#endif

std::string readNdbc(const std::string& name) {
    std::ifstream in(std::string(SEASTATE_DATA_DIR) + "/ndbc/" + name, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The record of the real-time 41010 files whose sea (16 directions, maximum entropy) has the
// number of components closest to 973, a typical dense measured sea (the densest has 1216).
SeaParams measuredSea973() {
    const NdbcTable density = parseNdbcTable(readNdbc("41010.data_spec"), "41010.data_spec");
    const NdbcTable alpha1 = parseNdbcTable(readNdbc("41010.swdir"), "41010.swdir");
    const NdbcTable alpha2 = parseNdbcTable(readNdbc("41010.swdir2"), "41010.swdir2");
    const NdbcTable r1 = parseNdbcTable(readNdbc("41010.swr1"), "41010.swr1");
    const NdbcTable r2 = parseNdbcTable(readNdbc("41010.swr2"), "41010.swr2");
    constexpr long kTarget = 973;
    SeaParams best;
    long bestDistance = -1;
    for (const std::string& time : density.times) {
        SeaParams p;
        p.spectrum = SpectrumModel::Measured;
        p.measured = std::make_shared<const MeasuredSpectrum>(
            ndbcRecord({&density, &alpha1, &alpha2, &r1, &r2}, time));
        const auto k = static_cast<long>(buildComponents(p).components.size());
        if (bestDistance < 0 || std::abs(k - kTarget) < bestDistance) {
            bestDistance = std::abs(k - kTarget);
            best = p;
        }
    }
    return best;
}

enum class DenseSea { Default, Measured41010, Directions128, Directions1024 };

SeaParams denseSeaParams(DenseSea sea) {
    SeaParams p;
    p.windSpeed = 10.0;
    switch (sea) {
    case DenseSea::Default:
        p.directions = 16;
        break;
    case DenseSea::Measured41010:
        return measuredSea973();
    case DenseSea::Directions128:
        p.directions = 128;
        break;
    case DenseSea::Directions1024:
        p.directions = 1024;
        break;
    }
    return p;
}

struct DenseScene {
    ComponentSet set;
    ViewGrid grid;
    DenseScene(const SeaParams& sea, int cells)
        : set(buildComponents(sea)),
          grid(ViewGridParams{cells}, set.band.wMax, set.params.gravity) {}
};

const DenseScene& denseScene(DenseSea sea, int cells) {
    static std::map<std::pair<int, int>, std::unique_ptr<DenseScene>> scenes;
    auto& slot = scenes[{static_cast<int>(sea), cells}];
    if (!slot) {
        slot = std::make_unique<DenseScene>(denseSeaParams(sea), cells);
    }
    return *slot;
}

void denseSea(benchmark::State& state) {
    const auto sea = static_cast<DenseSea>(state.range(0));
    const int cells = static_cast<int>(state.range(1));
    const auto fields = static_cast<unsigned>(state.range(2));
    const auto path = static_cast<GridPath>(state.range(3));
    const DenseScene& s = denseScene(sea, cells);
    // What the chooser picks for this case: the number of levels it puts on the NUFFT path.
    int chosen = 0;
    {
        SurfaceEvaluator automatic(EvaluatorParams{1, 1.0});
        Buffers scratch(s.grid.vertexCount());
        automatic.evaluateGrid(s.set.components, s.grid, 0.0, fields, scratch.output());
        for (int level = 0; level < s.grid.levelCount(); ++level) {
            chosen += automatic.lastGridPath(level) == GridPath::nufft ? 1 : 0;
        }
    }
    SurfaceEvaluator evaluator(EvaluatorParams{1, 1.0, false, true, path});
    Buffers out(s.grid.vertexCount());
    double t = 0.0;
    Timings timings;
    evaluator.evaluateGrid(s.set.components, s.grid, t, fields, out.output());
    for (auto _ : state) {
        const auto start = Clock::now();
        evaluator.evaluateGrid(s.set.components, s.grid, t, fields, out.output());
        timings.seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
        t += 1.0 / 60.0;
        benchmark::DoNotOptimize(out.dy.data());
    }
    const double best = timings.min();
    state.counters["K"] = static_cast<double>(s.set.components.size());
    state.counters["vertices"] = static_cast<double>(s.grid.vertexCount());
    state.counters["ms_min"] = best * 1e3;
    state.counters["ms_median"] = timings.median() * 1e3;
    state.counters["auto_nufft_levels"] = chosen;
    // Against FFTW's 3 transforms (a height field and its two slopes, what an FFT ocean makes
    // per frame) whatever SeaState computes, and against the same field count.
    const auto three = fftwSeconds().find(3);
    if (three != fftwSeconds().end()) {
        state.counters["x_fftw3"] = three->second / best;
    }
    const auto peer = fftwSeconds().find(fieldCount(fields));
    if (peer != fftwSeconds().end()) {
        state.counters["x_fftw"] = peer->second / best;
    }
}
// path: 0 automatic, 1 direct, 2 nufft (GridPath).
BENCHMARK(denseSea)
    ->ArgNames({"sea", "cells", "fields", "path"})
    ->ArgsProduct({{0, 1, 2, 3}, {128, 256}, {kDisplacement, kAllFields}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// ---- the reference itself ----------------------------------------------------------------

void referenceFrame(benchmark::State& state) {
    const Scene& s = scene();
    for (auto _ : state) {
        benchmark::DoNotOptimize(s.referenceFrameSeconds);
    }
    state.counters["ms_min"] = s.referenceFrameSeconds * 1e3;
    state.counters["comp_pts_s"] = s.componentPoints / s.referenceFrameSeconds;
    state.counters["vertices"] = static_cast<double>(s.grid.vertexCount());
    state.counters["components"] = static_cast<double>(s.set.components.size());
}
BENCHMARK(referenceFrame)->Iterations(1);

} // namespace

BENCHMARK_MAIN();
