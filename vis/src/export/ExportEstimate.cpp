// The cost of an export before it starts: frames, size on disk and time from per-point figures
// measured on this writer's files, and the grid's coverage of the longest waves of the run
// (docs/export.md).
#include <seastate/vis/export/ExportEstimate.h>

#include <stdexcept>

namespace seastate::vis {

SurfaceDiskBytes surfaceDiskBytes(Compression compression) {
    // Surface files of the default grid (41 473 vertices) of a steady 10 m/s sea with no arrays,
    // Height, Height and Jacobian, Displacement, Normals and the default four: a line in the
    // values per vertex to 1 %. Floats barely compress (zlib 4.8 B per value, lz4 and none the
    // 16/3 of base64); the connectivity does (zlib 29.4 B of 58.7 B in base64).
    switch (compression) {
    case Compression::Zlib:
        return {29.4, 4.8};
    case Compression::Lz4:
        return {50.9, 5.36};
    case Compression::None:
        return {58.5, 5.33};
    }
    return {58.5, 5.33};
}

double componentBytesPerFrame(Compression compression) {
    // components_NNNNNN.vtp per component (measured) plus a components.csv row (92 B of text).
    constexpr double kCsvRow = 92.0;
    switch (compression) {
    case Compression::Zlib:
        return 41.5 + kCsvRow;
    case Compression::Lz4:
        return 67.2 + kCsvRow;
    case Compression::None:
        return 105.6 + kCsvRow;
    }
    return 105.6 + kCsvRow;
}

double writeSecondsPerPoint(Compression compression) {
    // (wall-clock time of 81 frames - of 1 frame) / 80 of `seastate run` on the default grid of
    // a steady 10 m/s sea, less the per-frame and evaluation parts (docs/export.md, "Estimates").
    switch (compression) {
    case Compression::Zlib:
        return 1.1e-6;
    case Compression::Lz4:
        return 2.5e-7;
    case Compression::None:
        return 2.8e-7;
    }
    return 1.1e-6;
}

ExportEstimate estimateExport(const core::Scenario& scenario, const core::GridSettings& grid,
                              const ExportPlan& plan) {
    if (plan.frames < 0 || !(plan.firstTime >= 0.0) || !(plan.lastTime >= plan.firstTime)) {
        throw std::invalid_argument("export estimate: frames must be >= 0 and 0 <= firstTime <= "
                                    "lastTime (s)");
    }
    core::Scenario effective = scenario;
    effective.grid = grid;
    effective.output.arrays = plan.arrays;
    ExportEstimate e;
    e.resources = core::estimateResources(effective);
    e.frames = plan.frames;
    const double points = e.resources.gridPoints;
    const SurfaceDiskBytes surface = surfaceDiskBytes(plan.compression);
    const double frequencies = e.resources.components / effective.sea.directions;
    e.bytesPerFrame =
        points * (surface.geometry + surface.perValue * core::arrayValuesPerPoint(plan.arrays)) +
        e.resources.components * componentBytesPerFrame(plan.compression) + kIndexBytesPerFrame +
        frequencies * kSpectrumBytesPerFrequency;
    e.diskBytes = e.bytesPerFrame * static_cast<double>(plan.frames);
    e.secondsPerFrame =
        kFrameSeconds + points * (e.resources.components * kEvaluateSecondsPerPointComponent +
                                  writeSecondsPerPoint(plan.compression));
    e.seconds = plan.frames == 0
                    ? 0.0
                    : kRunStartSeconds + e.secondsPerFrame * static_cast<double>(plan.frames);
    e.coverage = core::gridCoverage(scenario, grid, plan.lastTime, plan.gridFollowsSea);
    return e;
}

} // namespace seastate::vis
