// bench_export: frames per second written by the export for the default view grid (128 cells,
// 3 levels) and a steady 10 m/s sea, per compression, with and without fsync; counters split the
// time between evaluation, the surface file, the component file, the tables and the .pvd index,
// and give the bytes per frame and the compression ratio (raw surface data over bytes written).
#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/SeaStateTable.h>
#include <seastate/vis/datasets/SurfacePolyData.h>
#include <seastate/vis/export/ExportWriter.h>

#include <benchmark/benchmark.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <unistd.h>

namespace {

using namespace seastate;
namespace fs = std::filesystem;

double seconds(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double arrayBytes(vtkDataArray* array) {
    return array == nullptr ? 0.0
                            : static_cast<double>(array->GetDataSize()) *
                                  static_cast<double>(array->GetDataTypeSize());
}

/// The uncompressed binary size of a surface frame's data (bytes).
double rawSurfaceBytes(const vis::SurfacePolyData& surface) {
    vtkPolyData* data = surface.polyData();
    double bytes = arrayBytes(data->GetPoints()->GetData()) +
                   arrayBytes(data->GetPolys()->GetConnectivityArray()) +
                   arrayBytes(data->GetPolys()->GetOffsetsArray());
    for (int i = 0; i < data->GetPointData()->GetNumberOfArrays(); ++i) {
        bytes += arrayBytes(data->GetPointData()->GetArray(i));
    }
    return bytes;
}

void exportFrames(benchmark::State& state) {
    const auto compression = static_cast<vis::Compression>(state.range(0));
    const bool durable = state.range(1) != 0;
    const int level = static_cast<int>(state.range(2));
    const int threads = static_cast<int>(state.range(3));

    core::SeaParams sea;
    sea.windSpeed = 10.0;
    const core::ComponentSet set = core::buildComponents(sea);
    const core::ViewGrid grid(core::ViewGridParams{}, set.band.wMax, sea.gravity);
    core::SurfaceEvaluator evaluator(core::EvaluatorParams{threads, 1.0});
    vis::SurfacePolyData surface;
    surface.setGrid(grid);

    std::vector<vis::ComponentRow> components;
    std::uint64_t id = 0;
    for (const core::WaveComponent& c : set.components) {
        components.push_back({static_cast<long long>(id++), c.w, c.theta, c.k * std::cos(c.theta),
                              c.k * std::sin(c.theta), c.amplitude, c.amplitude});
    }
    std::vector<vis::SpectrumRow> spectrum;
    spectrum.reserve(static_cast<std::size_t>(set.band.count));
    for (int i = 0; i < set.band.count; ++i) {
        spectrum.push_back({set.band.centre(i), 1.0, 1.0});
    }

    const fs::path dir =
        fs::temp_directory_path() / ("seastate-bench-export-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    double evaluation = 0.0;
    std::uint64_t bytes = 0;
    vis::ExportTimings timings;
    const auto runStart = std::chrono::steady_clock::now();
    {
        vis::ExportOptions options;
        options.directory = dir.string();
        options.compression = compression;
        options.durable = durable;
        options.compressionLevel = level;
        vis::ExportWriter writer(options);
        vis::FrameInfo info;
        info.windSpeed = sea.windSpeed;
        info.seaStateClass = set.seaStateClass;
        info.componentCount = static_cast<int>(set.components.size());
        long long frame = 0;
        for (auto _ : state) {
            info.time = 0.1 * static_cast<double>(frame++);
            const auto start = std::chrono::steady_clock::now();
            evaluator.evaluateGrid(set.components, grid, info.time, surface.evaluatorFields(),
                                   surface.output());
            surface.update(info);
            evaluation += seconds(start);
            writer.writeFrame(info, surface, components, spectrum);
        }
        writer.finish(); // waits for the syncer: durable output counts until it is on disk
        bytes = writer.bytesWritten();
        timings = writer.timings();
    }
    const double total = seconds(runStart);
    fs::remove_all(dir);

    const auto frames = static_cast<double>(state.iterations());
    state.SetItemsProcessed(state.iterations()); // items/s = frames written per second
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
    // The timed loop ends before finish(); these include it (and the folder setup).
    state.counters["fps_with_finish"] = frames / total;
    state.counters["MBps_with_finish"] = static_cast<double>(bytes) / 1e6 / total;
    state.counters["MB_per_frame"] = static_cast<double>(bytes) / 1e6 / frames;
    state.counters["ms_evaluate"] = 1e3 * evaluation / frames;
    state.counters["ms_surface"] = 1e3 * timings.surface / frames;
    state.counters["ms_components"] = 1e3 * timings.components / frames;
    state.counters["ms_tables"] = 1e3 * timings.tables / frames;
    state.counters["ms_index"] = 1e3 * timings.index / frames;
    state.counters["vertices"] = static_cast<double>(grid.vertexCount());
    // Raw binary bytes of a surface frame (points, triangles, point arrays) over the bytes
    // written per frame (all files: surface, components, tables, indexes; base64 included).
    state.counters["ratio"] = rawSurfaceBytes(surface) * frames / static_cast<double>(bytes);
}

// Arguments: compression (0 zlib, 1 lz4, 2 none), fsync (1) or not (0). A fixed frame count keeps
// the disk use bounded (about 4 MB a frame).
BENCHMARK(exportFrames)
    ->ArgNames({"compression", "fsync", "level", "threads"})
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {1, 5}, {1, 2}})
    ->Iterations(40)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace

BENCHMARK_MAIN();
