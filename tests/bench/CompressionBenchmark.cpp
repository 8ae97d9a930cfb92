// bench_compression: one exported frame's binary blocks (the default grid's points, triangles and
// point arrays of a 10 m/s sea) compressed in VTK's 32 KiB blocks by each block
// compressor of the export and by VTK's own zlib compressor (the reference), at levels 1, 3 and 5.
// Counters: MB/s of input and the compression ratio (input / output bytes).
#include "export/vtkCheckedCompressors.h"

#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/vis/datasets/SurfacePolyData.h>

#include <benchmark/benchmark.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>
#include <vector>

namespace {

using namespace seastate;

/// The bytes of one default frame's point data, as the writer compresses them.
const std::vector<unsigned char>& frameBytes() {
    static const std::vector<unsigned char> bytes = [] {
        core::SeaParams sea;
        sea.windSpeed = 10.0;
        const core::ComponentSet set = core::buildComponents(sea);
        const core::ViewGrid grid(core::ViewGridParams{}, set.band.wMax, sea.gravity);
        core::SurfaceEvaluator evaluator(core::EvaluatorParams{1, 1.0});
        vis::SurfacePolyData surface;
        surface.setGrid(grid);
        evaluator.evaluateGrid(set.components, grid, 12.5, surface.evaluatorFields(),
                               surface.output());
        surface.update(vis::FrameInfo{});
        std::vector<unsigned char> out;
        auto append = [&out](vtkDataArray* array) {
            const auto size = static_cast<std::size_t>(array->GetDataSize()) *
                              static_cast<std::size_t>(array->GetDataTypeSize());
            const auto* data = static_cast<const unsigned char*>(array->GetVoidPointer(0));
            out.insert(out.end(), data, data + size);
        };
        append(surface.polyData()->GetPoints()->GetData());
        append(surface.polyData()->GetPolys()->GetConnectivityArray());
        append(surface.polyData()->GetPolys()->GetOffsetsArray());
        vtkPointData* points = surface.polyData()->GetPointData();
        for (int i = 0; i < points->GetNumberOfArrays(); ++i) {
            append(points->GetArray(i));
        }
        return out;
    }();
    return bytes;
}

template <typename Compressor>
void compressFrame(benchmark::State& state) {
    const std::vector<unsigned char>& input = frameBytes();
    vtkNew<Compressor> compressor;
    compressor->SetCompressionLevel(static_cast<int>(state.range(0)));
    constexpr std::size_t kBlock = 32768; // vtkXMLWriter's default block size
    std::size_t output = 0;
    for (auto _ : state) {
        output = 0;
        for (std::size_t offset = 0; offset < input.size(); offset += kBlock) {
            const std::size_t size = std::min(kBlock, input.size() - offset);
            vtkUnsignedCharArray* block = compressor->Compress(input.data() + offset, size);
            output += static_cast<std::size_t>(block->GetNumberOfTuples());
            block->Delete();
        }
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(input.size()));
    state.counters["ratio"] = static_cast<double>(input.size()) / static_cast<double>(output);
    state.counters["MB_in"] = static_cast<double>(input.size()) / 1e6;
}

BENCHMARK_TEMPLATE(compressFrame, vtkZLibDataCompressor)
    ->Name("vtk_zlib")
    ->ArgName("level")
    ->Arg(1)
    ->Arg(3)
    ->Arg(5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(compressFrame, vtkDeflateZLibDataCompressor)
    ->Name("libdeflate_zlib")
    ->ArgName("level")
    ->Arg(1)
    ->Arg(3)
    ->Arg(5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(compressFrame, vtkCheckedLZ4DataCompressor)
    ->Name("lz4")
    ->ArgName("level")
    ->Arg(1)
    ->Arg(3)
    ->Arg(5)
    ->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
