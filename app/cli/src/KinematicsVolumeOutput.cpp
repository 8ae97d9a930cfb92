// `seastate kinematics --volume DIR`: options, checks, the frames and a one-line summary.
#include <seastate/app/cli/FolderRefusals.h>
#include <seastate/app/cli/KinematicsVolumeOutput.h>
#include <seastate/app/cli/TextOutput.h>
#include <seastate/app/cli/UsageError.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/common/Names.h>
#include <seastate/core/common/NumberText.h>
#include <seastate/core/common/Quoted.h>
#include <seastate/core/evaluation/KinematicsVolume.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/vis/export/ExportWriter.h>
#include <seastate/vis/export/VolumeSeries.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace seastate::app {
namespace {

/// `count` comma-separated plain decimals of `text`, or UsageError with `usage`.
std::vector<double> numbers(const std::string& text, std::size_t count, const std::string& usage) {
    std::vector<double> out;
    std::size_t start = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t comma = text.find(',', start);
        if ((i + 1 < count) != (comma != std::string::npos)) {
            throw UsageError(usage);
        }
        const std::string part =
            text.substr(start, i + 1 < count ? comma - start : std::string::npos);
        double value = 0.0;
        if (!core::readDecimal(part, value)) {
            throw UsageError(usage);
        }
        out.push_back(value);
        start = comma + 1;
    }
    return out;
}

/// The default column depth (m): the sea's depth, or in deep water half the longest component
/// wavelength (the orbits there are e^-pi = 4 % of the surface's).
double defaultDepth(const core::SeaParams& sea, const std::vector<core::WaveComponent>& waves) {
    if (std::isfinite(sea.depth)) {
        return sea.depth;
    }
    double kMin = INFINITY;
    for (const core::WaveComponent& c : waves) {
        if (c.k > 0.0) {
            kMin = std::min(kMin, c.k);
        }
    }
    return std::isfinite(kMin) ? std::max(std::acos(-1.0) / kMin, 1.0) : 10.0;
}

core::VolumeGrid readGrid(const VolumeCliOptions& o, const core::SeaParams& sea,
                          const std::vector<core::WaveComponent>& waves) {
    core::VolumeGrid g;
    if (!o.area.empty()) {
        const auto v = numbers(o.area, 4,
                               "--area expects X0,Z0,LX,LZ in metres: the corner and the lengths "
                               "along x and z, such as -50,-50,100,100 (got " +
                                   core::quoteToken(o.area) + ")");
        g.x0 = v[0];
        g.z0 = v[1];
        g.lengthX = v[2];
        g.lengthZ = v[3];
    }
    if (!o.cells.empty()) {
        const std::string usage = "--cells expects NX,NY,NZ: whole numbers of cells along x, up "
                                  "the column and along z, each in " +
                                  core::limits::toString(core::limits::kVolumeCells) +
                                  ", such as 20,10,20 (got " + core::quoteToken(o.cells) + ")";
        const auto v = numbers(o.cells, 3, usage);
        for (const double n : v) {
            if (n != std::floor(n) ||
                !core::limits::kVolumeCells.contains(static_cast<long long>(n))) {
                throw UsageError(usage);
            }
        }
        g.cellsX = static_cast<int>(v[0]);
        g.cellsY = static_cast<int>(v[1]);
        g.cellsZ = static_cast<int>(v[2]);
    }
    g.depth = defaultDepth(sea, waves);
    if (!o.depth.empty() &&
        (!core::readDecimal(o.depth, g.depth) || !(g.depth > 0.0) || g.depth > sea.depth)) {
        throw UsageError("--volume-depth must be a number > 0 m and at most the sea's depth (got " +
                         core::quoteToken(o.depth) + ")");
    }
    try {
        g.validate(sea.depth);
    } catch (const std::invalid_argument& error) {
        throw UsageError(std::string("--volume: ") + error.what());
    }
    return g;
}

} // namespace

void writeKinematicsVolume(const VolumeCliOptions& o, const core::SeaParams& sea,
                           const core::KinematicsParams& params, double t0, double duration,
                           double dt) {
    const std::vector<core::WaveComponent> waves = core::buildComponents(sea).components;
    const core::VolumeGrid grid = readGrid(o, sea, waves);
    const double steps = std::floor(duration / dt * (1.0 + 1e-12));
    const double frames = steps + 1.0;
    if (frames > static_cast<double>(core::limits::kMaxRunFrames) ||
        frames * static_cast<double>(grid.points()) > core::limits::kMaxVolumeSeriesPoints) {
        throw UsageError("--duration / --dt gives " + formatNumber(frames) + " frames of " +
                         std::to_string(grid.points()) + " points; at most " +
                         formatNumber(core::limits::kMaxVolumeSeriesPoints) +
                         " points are allowed in a series");
    }
    vis::VolumeSeriesOptions options;
    options.directory = o.out;
    options.compression = core::parseName<core::Compression>(o.compression);
    options.force = o.force;
    refusalsAsUsage([&options] { vis::checkVolumeFolder(options); });
    const core::Kinematics kinematics(waves, params);
    vis::VolumeSeriesWriter writer(options);
    const auto count = static_cast<long long>(frames);
    for (long long i = 0; i < count; ++i) {
        const double t = t0 + static_cast<double>(i) * dt;
        writer.writeFrame(t, core::sampleVolume(kinematics, grid, t));
    }
    std::printf("seastate kinematics: %lld %s of %lld points (%s m deep) written to %s\n", count,
                count == 1 ? "frame" : "frames", grid.points(), formatNumber(grid.depth).c_str(),
                core::quotePath(o.out).c_str());
}

} // namespace seastate::app
