// Shared model options of the seastate command line.
#include "ModelOptions.h"

#include "MeasuredFiles.h"
#include "NameOption.h"
#include "UsageError.h"

#include <seastate/core/Angles.h>

#include <cmath>
#include <sstream>

namespace seastate::app {
namespace {

std::string show(double value) {
    std::ostringstream out;
    out.precision(12);
    out << value;
    return out.str();
}

/// Throws UsageError "--name must be RANGE (got VALUE)" unless lo <= value <= hi and finite.
void requireRange(const std::string& option, double value, double lo, double hi,
                  const std::string& range) {
    if (!std::isfinite(value) || value < lo || value > hi) {
        throw UsageError(option + " must be " + range + " (got " + show(value) + ")");
    }
}

} // namespace

void ModelOptions::addSpectrumOptions(CLI::App& command) {
    m_command = &command;
    command.add_option("--wind", wind, "Wind speed at 19.5 m (m/s), 0 to 100; 0 is a calm sea")
        ->capture_default_str();
    addNameOption<core::SpectrumModel>(command, "--spectrum", spectrum,
                                       "Spectrum model (tma is JONSWAP on finite depth; needs "
                                       "--depth; a measured spectrum comes with --spectrum-file)",
                                       {core::SpectrumModel::Measured});
    command.add_option("--fetch", fetch, "JONSWAP fetch (m), 1 to 1e8")->capture_default_str();
    command.add_option("--gravity", gravity, "Gravitational acceleration (m/s^2), (0, 100]")
        ->capture_default_str();
}

void ModelOptions::addModelOptions(CLI::App& command) {
    addSpectrumOptions(command);
    command
        .add_option("--direction", directionDeg,
                    "Direction the wind blows toward (deg, from +x toward +z)")
        ->capture_default_str();
    command.add_option("--directions", directions, "Number of directions m, 1 to 1024")
        ->capture_default_str();
    addNameOption<core::SpreadingModel>(command, "--spreading", spreading, "Spreading model");
    command.add_option("--s", s, "cos-2s spreading parameter s, (0, 1000]")->capture_default_str();
    command.add_option("--depth", depth, "Water depth (m), > 0; omitted: deep water");
    command.add_option("--seed", seed, "Seed of the random initial phases")->capture_default_str();
    addNameOption<core::FrequencySampling>(
        command, "--frequencies", frequencies,
        "Component frequencies: bin centres, or seeded random ones inside each bin");
    auto* wMinOption =
        command.add_option("--w-min", wMin, "Override the band: lowest frequency (rad/s)");
    auto* wMaxOption =
        command.add_option("--w-max", wMax, "Override the band: highest frequency (rad/s)");
    auto* dwOption = command.add_option("--dw", dw, "Override the band: frequency step (rad/s)");
    wMinOption->needs(wMaxOption)->needs(dwOption);
    wMaxOption->needs(wMinOption)->needs(dwOption);
    dwOption->needs(wMinOption)->needs(wMaxOption);
    auto* fileOption = command.add_option(
        "--spectrum-file", spectrumFile,
        "Measured spectrum: NDBC file (.data_spec or historical w file, plain or gzip) or CSV");
    fileOption->excludes("--spectrum")->excludes(wMinOption);
    command.add_option("--record", record, "Record time in --spectrum-file, \"YYYY-MM-DD hh:mm\"")
        ->needs(fileOption);
}

core::SpectrumParams ModelOptions::toSpectrumParams() const {
    requireRange("--wind", wind, 0.0, 100.0, "in [0, 100] m/s");
    requireRange("--gravity", gravity, 1e-6, 100.0, "in (0, 100] m/s^2");
    requireRange("--fetch", fetch, 1.0, 1e8, "in [1, 1e8] m");
    core::SpectrumParams params{core::parseName<core::SpectrumModel>(spectrum), wind, gravity,
                                fetch};
    if (params.model == core::SpectrumModel::Tma) {
        if (m_command == nullptr || m_command->get_option_no_throw("--depth") == nullptr ||
            m_command->count("--depth") == 0) {
            throw UsageError("--spectrum tma needs --depth (m)");
        }
        params.depth = depth;
    }
    return params;
}

core::SeaParams ModelOptions::toSeaParams() const {
    const core::SpectrumParams spectrumParams = toSpectrumParams();
    core::SeaParams params;
    params.windSpeed = spectrumParams.windSpeed;
    params.gravity = spectrumParams.gravity;
    params.fetch = spectrumParams.fetch;
    params.spectrum = spectrumParams.model;
    requireRange("--direction", directionDeg, -1e6, 1e6, "a finite angle in [-1e6, 1e6] deg");
    params.direction = core::wrapAngle(core::degToRad(directionDeg));
    if (directions < 1 || directions > 1024) {
        throw UsageError("--directions must be in [1, 1024] (got " + std::to_string(directions) +
                         ")");
    }
    params.directions = directions;
    params.spreading.model = core::parseName<core::SpreadingModel>(spreading);
    requireRange("--s", s, 1e-9, 1000.0, "in (0, 1000]");
    params.spreading.s = s;
    if (m_command != nullptr && m_command->count("--depth") > 0) {
        if (!(depth > 0.0) || std::isnan(depth)) {
            throw UsageError("--depth must be > 0 m (got " + show(depth) +
                             "); omit it for deep water");
        }
        params.depth = depth;
    }
    params.seed = seed;
    params.frequencies = core::parseName<core::FrequencySampling>(frequencies);
    if (m_command != nullptr && m_command->count("--w-min") > 0) {
        requireRange("--w-min", wMin, 0.0, 1e3, "in [0, 1000] rad/s");
        requireRange("--w-max", wMax, 1e-9, 1e3, "in (0, 1000] rad/s");
        requireRange("--dw", dw, 1e-9, 1e3, "in (0, 1000] rad/s");
        if (!(wMin < wMax)) {
            throw UsageError("--w-min must be below --w-max (got " + show(wMin) + " and " +
                             show(wMax) + ")");
        }
        try {
            params.band = core::FrequencyBand::fromEdges(wMin, wMax, dw, 10000);
        } catch (const std::invalid_argument& error) {
            throw UsageError(std::string("--w-min/--w-max/--dw: ") + error.what());
        }
    }
    if (!spectrumFile.empty()) {
        try {
            params.measured = MeasuredSource(spectrumFile).record(record);
        } catch (const std::invalid_argument& error) {
            throw UsageError(error.what());
        }
        params.spectrum = core::SpectrumModel::Measured;
    }
    try {
        params.validate();
    } catch (const std::invalid_argument& error) {
        throw UsageError(error.what());
    }
    return params;
}

void addFormatOption(CLI::App& command, std::string& value,
                     const std::vector<std::string>& choices) {
    value = choices.front();
    std::string joined;
    for (const auto& choice : choices) {
        joined += (joined.empty() ? "" : "|") + choice;
    }
    command.add_option("--format", value, "Output format: " + joined)
        ->check(CLI::IsMember(choices))
        ->capture_default_str();
}

Format parseFormat(const std::string& value) {
    if (value == "csv") {
        return Format::Csv;
    }
    if (value == "json") {
        return Format::Json;
    }
    return Format::Table;
}

} // namespace seastate::app
