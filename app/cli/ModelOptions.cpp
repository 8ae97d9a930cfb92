// Shared model options of the seastate command line.
#include "ModelOptions.h"

#include "MeasuredFiles.h"
#include "NameOption.h"
#include "RecordSummary.h"
#include "UsageError.h"

#include <seastate/core/Angles.h>
#include <seastate/core/Limits.h>

#include <cmath>
#include <iostream>
#include <sstream>

namespace seastate::app {
namespace {

namespace limits = core::limits;

std::string show(double value) {
    std::ostringstream out;
    out.precision(12);
    out << value;
    return out.str();
}

/// Throws UsageError "--name must be in RANGE UNIT (got VALUE)" unless value is finite and in
/// range.
void requireRange(const std::string& option, double value, const limits::RealRange& range,
                  const std::string& unit = "") {
    if (!std::isfinite(value) || !range.contains(value)) {
        throw UsageError(option + " must be in " + limits::toString(range) + unit + " (got " +
                         show(value) + ")");
    }
}

/// " (m/s), in [0, 100]": an option's unit and range for its help text.
std::string unitAndRange(const std::string& unit, const limits::RealRange& range) {
    return " (" + unit + "), in " + limits::toString(range);
}

/// Whether `name` was given on `command` (false when the command has no such option).
bool given(const CLI::App* command, const std::string& name) {
    return command != nullptr && command->get_option_no_throw(name) != nullptr &&
           command->count(name) > 0;
}

} // namespace

void ModelOptions::addSpectrumOptions(CLI::App& command) {
    m_command = &command;
    command
        .add_option("--wind", sea.windSpeed,
                    "Wind speed at 19.5 m" + unitAndRange("m/s", limits::kWindSpeed) +
                        "; 0 is a calm sea")
        ->capture_default_str();
    addNameOption<core::SpectrumModel>(command, "--spectrum", spectrum,
                                       "Spectrum model (tma is JONSWAP on finite depth; needs "
                                       "--depth; a measured spectrum comes with --spectrum-file)",
                                       {core::SpectrumModel::Measured});
    command.add_option("--fetch", sea.fetch, "JONSWAP fetch" + unitAndRange("m", limits::kFetch))
        ->capture_default_str();
    command
        .add_option("--gravity", sea.gravity,
                    "Gravitational acceleration" + unitAndRange("m/s^2", limits::kGravity))
        ->capture_default_str();
}

void ModelOptions::addModelOptions(CLI::App& command) {
    addSpectrumOptions(command);
    command
        .add_option("--direction", directionDeg,
                    "Direction the wind blows toward (deg, from +x = east toward +z = south, "
                    "clockwise seen from above: 90 is a wind from the north)")
        ->capture_default_str();
    command
        .add_option("--directions", sea.directions,
                    "Number of directions m, in " + limits::toString(limits::kDirections))
        ->capture_default_str();
    addNameOption<core::SpreadingModel>(command, "--spreading", spreading, "Spreading model");
    command
        .add_option("--s", sea.spreading.s,
                    "cos-2s spreading parameter s, in " + limits::toString(limits::kSpreadingS))
        ->capture_default_str();
    command.add_option("--depth", sea.depth, "Water depth (m), > 0; omitted: deep water");
    command.add_option("--seed", sea.seed, "Seed of the random initial phases")
        ->capture_default_str();
    addNameOption<core::FrequencySampling>(
        command, "--frequencies", frequencies,
        "Component frequencies: bin centres, seeded random ones inside each bin, or periodic: "
        "each component its own multiple of 2 pi / --frequency-period inside its bin");
    command
        .add_option("--frequency-period", sea.repeatPeriod,
                    "Period T (s) of --frequencies periodic (OpenFAST's WaveTMax), in " +
                        limits::toString(limits::kRepeatPeriod))
        ->capture_default_str();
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
    addNameOption<core::DirectionEstimator>(
        command, "--direction-estimator", estimator,
        "Directions of a measured bin from its four Fourier coefficients: maximum entropy, or the "
        "truncated series clipped at 0 (broader)");
    addNameOption<core::BinEdges>(command, "--bin-edges", edges,
                                  "Widths of an NDBC file's bins: midpoints between frequencies, "
                                  "or NDBC's published bandwidths");
}

core::SeaParams ModelOptions::toSpectrumSea() const {
    requireRange("--wind", sea.windSpeed, limits::kWindSpeed, " m/s");
    requireRange("--gravity", sea.gravity, limits::kGravity, " m/s^2");
    requireRange("--fetch", sea.fetch, limits::kFetch, " m");
    core::SeaParams named = sea;
    named.spectrum = core::parseName<core::SpectrumModel>(spectrum);
    if (named.spectrum == core::SpectrumModel::Tma && !given(m_command, "--depth")) {
        throw UsageError("--spectrum tma needs --depth (m)");
    }
    return named;
}

core::SeaParams ModelOptions::toSeaParams() const {
    core::SeaParams params = sea;
    params.spectrum = toSpectrumSea().spectrum;
    requireRange("--direction", directionDeg, limits::kWindDirectionDeg, " deg");
    params.direction = core::wrapAngle(core::degToRad(directionDeg));
    if (!limits::kDirections.contains(sea.directions)) {
        throw UsageError("--directions must be in " + limits::toString(limits::kDirections) +
                         " (got " + std::to_string(sea.directions) + ")");
    }
    params.spreading.model = core::parseName<core::SpreadingModel>(spreading);
    requireRange("--s", sea.spreading.s, limits::kSpreadingS);
    if (given(m_command, "--depth") && (!(sea.depth > 0.0) || std::isnan(sea.depth))) {
        throw UsageError("--depth must be > 0 m (got " + show(sea.depth) +
                         "); omit it for deep water");
    }
    params.frequencies = core::parseName<core::FrequencySampling>(frequencies);
    requireRange("--frequency-period", sea.repeatPeriod, limits::kRepeatPeriod, " s");
    params.directionEstimator = core::parseName<core::DirectionEstimator>(estimator);
    if (given(m_command, "--w-min")) {
        requireRange("--w-min", wMin, limits::kBandFrequency, " rad/s");
        requireRange("--w-max", wMax, limits::kBandStep, " rad/s");
        requireRange("--dw", dw, limits::kBandStep, " rad/s");
        if (!(wMin < wMax)) {
            throw UsageError("--w-min must be below --w-max (got " + show(wMin) + " and " +
                             show(wMax) + ")");
        }
        try {
            params.band = core::FrequencyBand::fromEdges(wMin, wMax, dw, limits::kMaxBandBins);
        } catch (const std::invalid_argument& error) {
            throw UsageError(std::string("--w-min/--w-max/--dw: ") + error.what());
        }
    }
    if (!spectrumFile.empty()) {
        try {
            params.measured =
                MeasuredSource(spectrumFile).record(record, core::parseName<core::BinEdges>(edges));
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
    const std::string assumed = assumedDirectionNote(params);
    if (!assumed.empty()) {
        std::cerr << "seastate: note: " << assumed << "\n";
    }
    return params;
}

void addFormatOption(CLI::App& command, std::string& value, const std::vector<Format>& offered) {
    std::vector<Format> others;
    for (const core::NamedValue<Format>& row : core::NameTable<Format>::kTable) {
        if (!core::detail::isAmong(row.value, offered)) {
            others.push_back(row.value);
        }
    }
    value = core::toString(offered.front());
    addNameOption<Format>(command, "--format", value, "Output format", others);
}

Format parseFormat(const std::string& value) {
    return core::parseName<Format>(value);
}

} // namespace seastate::app
