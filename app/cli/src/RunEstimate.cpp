// Text of `seastate run --dry-run` and of the grid coverage warning (docs/export.md).
#include <seastate/app/cli/RunEstimate.h>
#include <seastate/app/cli/TextOutput.h>
#include <seastate/core/common/Names.h>

#include <cmath>
#include <cstdio>

namespace seastate::app {
namespace {

/// "2.37 GB", "812 kB": bytes in decimal units with 3 significant digits.
std::string humanBytes(double bytes) {
    const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB"};
    int unit = 0;
    while (bytes >= 1000.0 && unit < 5) {
        bytes /= 1000.0;
        ++unit;
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.3g %s", bytes, units[unit]);
    return text;
}

/// "1:02:03" or "2:05" (h:mm:ss or m:ss), rounded to the second.
std::string clockTime(double seconds) {
    const auto total = static_cast<long long>(std::llround(seconds));
    char text[48];
    if (total >= 3600) {
        std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", total / 3600, total / 60 % 60,
                      total % 60);
    } else {
        std::snprintf(text, sizeof text, "%lld:%02lld", total / 60, total % 60);
    }
    return text;
}

std::string line(const std::string& key, const std::string& value) {
    return key + ": " + value + "\n";
}

} // namespace

std::string dryRunText(const vis::ExportEstimate& e, const vis::ExportPlan& plan) {
    std::string arrays;
    for (const std::string& name : plan.arrays) {
        arrays += (arrays.empty() ? "" : ",") + name;
    }
    std::string text;
    text += line("frames", std::to_string(e.frames));
    text += line("first_frame_time_s", formatNumber(plan.firstTime));
    text += line("last_frame_time_s", formatNumber(plan.lastTime));
    text += line("grid_points", formatNumber(e.resources.gridPoints));
    text += line("grid_side_m", formatNumber(std::round(e.coverage.gridSide * 10.0) / 10.0));
    text += line("components_max", formatNumber(e.resources.components));
    text += line("arrays", arrays.empty() ? "none" : arrays);
    text += line("compression", core::toString(plan.compression));
    text += line("memory_bytes", formatNumber(std::round(e.resources.bytes)));
    text += line("bytes_per_frame", formatNumber(std::round(e.bytesPerFrame)));
    text += line("disk_bytes", formatNumber(std::round(e.diskBytes)));
    text += line("disk_size", humanBytes(e.diskBytes));
    text += line("seconds", formatNumber(std::round(e.seconds * 10.0) / 10.0));
    text += line("time", clockTime(e.seconds) + " (measured on 2 cores; machine-dependent)");
    text += line("peak_wavelength_m",
                 formatNumber(std::round(e.coverage.peakWavelength * 10.0) / 10.0));
    return text;
}

std::string gridCoverageWarning(const vis::ExportEstimate& e) {
    if (!e.coverage.tooSmall()) {
        return {};
    }
    return "seastate: warning: the grid covers " + formatNumber(std::round(e.coverage.gridSide)) +
           " m, less than two peak wavelengths (2 x " +
           formatNumber(std::round(e.coverage.peakWavelength)) +
           " m) of the wind at t = " + formatNumber(e.coverage.peakWavelengthTime) +
           " s; the longest waves will repeat across it (raise grid.cells, grid.levels or "
           "grid.spacing)\n";
}

} // namespace seastate::app
