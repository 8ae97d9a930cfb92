// Shared model options of the seastate command line.
#include <seastate/app/cli/ModelOptions.h>
#include <seastate/app/cli/NameOption.h>
#include <seastate/app/cli/UsageError.h>
#include <seastate/app/measured/MeasuredFiles.h>
#include <seastate/app/measured/RecordSummary.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/common/NumberText.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <regex>

namespace seastate::app {
namespace {

namespace limits = core::limits;

std::string show(double value) {
    return core::formatDecimal(value, limits::kMessageDigits);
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

/// Numbers on the command line are plain decimals: CLI11 would also take 0x1F, 0b101, 0o17 or
/// 1'000 and (for unsigned options) wrap a sign, which are never what a person meant.
CLI::Validator decimalNumber(bool integer, bool isUnsigned) {
    static const std::regex real(R"([+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?)");
    static const std::regex whole(R"([+-]?[0-9]+)");
    static const std::regex natural(R"([0-9]+)");
    const std::regex& pattern = isUnsigned ? natural : integer ? whole : real;
    const char* what = isUnsigned ? "a whole number >= 0"
                       : integer  ? "a whole number"
                                  : "a decimal number";
    return {[&pattern, what, integer, isUnsigned](std::string& value) {
                if (!std::regex_match(value, pattern)) {
                    return "'" + value + "' is not " + what;
                }
                // strto* saturate on overflow; say so instead of using the saturated value.
                errno = 0;
                if (isUnsigned) {
                    (void)std::strtoull(value.c_str(), nullptr, 10);
                } else if (integer) {
                    (void)std::strtoll(value.c_str(), nullptr, 10);
                }
                return errno == ERANGE ? "'" + value + "' is out of range" : std::string();
            },
            ""};
}

/// A text option given as "" (a file, a folder, a list, a name): never what a person meant, and
/// an empty value must not stand for the option's absence (the default).
CLI::Validator nonEmptyText() {
    return {[](std::string& value) {
                return value.empty() ? std::string("an empty value is not allowed; leave the "
                                                   "option out for its default")
                                     : std::string();
            },
            ""};
}

} // namespace

/// Adds decimalNumber() to every numeric option of `app` and its subcommands, and nonEmptyText()
/// to every text option.
void requireDecimalNumbers(CLI::App& app) {
    for (CLI::Option* option : app.get_options()) {
        const std::string type = option->get_type_name();
        if (type == "UINT") {
            // -0 is the whole number 0: read it so, rather than call it negative.
            option->transform(CLI::Validator(
                [](std::string& value) {
                    if (value.size() > 1 && value[0] == '-' &&
                        value.find_first_not_of('0', 1) == std::string::npos) {
                        value = "0";
                    }
                    return std::string();
                },
                ""));
        }
        if (type == "FLOAT" || type == "INT" || type == "UINT") {
            option->check(decimalNumber(type != "FLOAT", type == "UINT"));
        } else if (type == "TEXT") {
            option->check(nonEmptyText());
        }
    }
    for (CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
        requireDecimalNumbers(*command);
    }
}

void ModelOptions::addSpectrumOptions(CLI::App& command) {
    m_command = &command;
    const std::size_t before = command.get_options().size();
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
    command.add_option("--depth", sea.depth, "Water depth (m), > 0; omitted: deep water");
    auto* fileOption = command.add_option(
        "--spectrum-file", spectrumFile,
        "Measured spectrum: NDBC file (.data_spec or historical w file, plain or gzip) or CSV");
    fileOption->excludes("--spectrum");
    command.add_option("--record", record, "Record time in --spectrum-file, \"YYYY-MM-DD hh:mm\"")
        ->needs(fileOption);
    addNameOption<core::BinEdges>(command, "--bin-edges", edges,
                                  "Widths of an NDBC file's bins: midpoints between frequencies, "
                                  "or NDBC's published bandwidths");
    for (std::size_t i = before; i < command.get_options().size(); ++i) {
        m_names.push_back(command.get_options()[i]->get_name());
    }
}

void ModelOptions::addModelOptions(CLI::App& command) {
    addSpectrumOptions(command);
    const std::size_t before = command.get_options().size();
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
    command.get_option("--spectrum-file")->excludes(wMinOption);
    addNameOption<core::DirectionEstimator>(
        command, "--direction-estimator", estimator,
        "Directions of a measured bin from its four Fourier coefficients: maximum entropy, or the "
        "truncated series clipped at 0 (broader)");
    for (std::size_t i = before; i < command.get_options().size(); ++i) {
        m_names.push_back(command.get_options()[i]->get_name());
    }
}

void ModelOptions::refuseWithScenario() const {
    for (const std::string& name : m_names) {
        if (given(m_command, name)) {
            throw UsageError(name + " cannot be combined with --scenario: the scenario file sets "
                                    "the sea (wind, spectrum, spreading, depth, seed)");
        }
    }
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
    if (given(m_command, "--depth") && (!(sea.depth > 0.0) || std::isnan(sea.depth))) {
        throw UsageError("--depth must be > 0 m (got " + show(sea.depth) +
                         "); omit it for deep water");
    }
    if (!spectrumFile.empty()) {
        try {
            named.measured =
                MeasuredSource(spectrumFile).record(record, core::parseName<core::BinEdges>(edges));
        } catch (const std::invalid_argument& error) {
            throw UsageError(error.what());
        }
        named.spectrum = core::SpectrumModel::Measured;
    }
    return named;
}

core::SeaParams ModelOptions::toSeaParams() const {
    core::SeaParams params = toSpectrumSea();
    requireRange("--direction", directionDeg, limits::kWindDirectionDeg, " deg");
    params.direction = core::wrapAngle(core::degToRad(directionDeg));
    if (!limits::kDirections.contains(sea.directions)) {
        throw UsageError("--directions must be in " + limits::toString(limits::kDirections) +
                         " (got " + std::to_string(sea.directions) + ")");
    }
    params.spreading.model = core::parseName<core::SpreadingModel>(spreading);
    requireRange("--s", sea.spreading.s, limits::kSpreadingS);
    params.frequencies = core::parseName<core::FrequencySampling>(frequencies);
    requireRange("--frequency-period", sea.repeatPeriod, limits::kRepeatPeriod, " s");
    params.directionEstimator = core::parseName<core::DirectionEstimator>(estimator);
    if (given(m_command, "--w-min")) {
        requireRange("--w-min", wMin, limits::kBandFrequency, " rad/s");
        requireRange("--w-max", wMax, limits::kBandFrequency, " rad/s");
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

void addPrecisionOption(CLI::App& command, int& digits) {
    digits = limits::kDefaultPrecision;
    command
        .add_option("--precision", digits,
                    "Significant digits of the printed numbers, in " +
                        limits::toString(limits::kPrecision) +
                        " (17 give every value back exactly); JSON numbers are always exact")
        ->capture_default_str()
        ->check(CLI::Validator(
            [](std::string& value) {
                // Anything but a plain whole number is left to the decimal-number check.
                if (value.empty() || value.size() > 18 ||
                    value.find_first_not_of("+-0123456789") != std::string::npos) {
                    return std::string();
                }
                long long n = 0;
                try {
                    n = std::stoll(value);
                } catch (const std::exception&) {
                    return std::string();
                }
                return limits::kPrecision.contains(n)
                           ? std::string()
                           : "must be in " + limits::toString(limits::kPrecision) + " (got " +
                                 value + ")";
            },
            ""));
}

} // namespace seastate::app
