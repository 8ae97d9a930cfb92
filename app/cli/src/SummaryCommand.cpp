// `seastate summary`: the sea state for a wind, or for a scenario's session at a time, as a person
// reads it (table) or as JSON.
#include <seastate/app/cli/Commands.h>
#include <seastate/app/cli/JsonText.h>
#include <seastate/app/cli/ModelOptions.h>
#include <seastate/app/cli/ScenarioAt.h>
#include <seastate/app/cli/TextOutput.h>
#include <seastate/app/cli/UsageError.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/common/Quoted.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/spectra/Diagnostics.h>

#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

namespace seastate::app {
namespace {

struct SummaryOptions {
    ModelOptions model;
    std::string format;
    int digits = core::limits::kDefaultPrecision;
    std::string scenario; ///< empty = the model options' steady sea
    double at = 0.0;      ///< scenario time (s)
    double dt = 0.1;      ///< scenario time step (s)
};

/// The live state of a scenario's session at a time.
struct LiveState {
    std::string scenario;
    core::WindModelDiagnostics model;
};

/// The units of the JSON document's numbers.
const std::vector<Column> kSummaryUnits{{"wind_speed", "m/s"},  {"direction_deg", "deg"},
                                        {"gravity", "m/s^2"},   {"fetch", "m"},
                                        {"depth", "m"},         {"w_min", "rad/s"},
                                        {"w_max", "rad/s"},     {"dw", "rad/s"},
                                        {"w_peak", "rad/s"},    {"tp", "s"},
                                        {"tm01", "s"},          {"tm02", "s"},
                                        {"hs_full", "m"},       {"hs_band", "m"},
                                        {"hs_components", "m"}, {"variance", "m^2"},
                                        {"energy", "J/m^2"},    {"steepness", ""},
                                        {"time", "s"},          {"hs_live", "m"},
                                        {"hs_target", "m"}};

/// A period (s), or null for a calm sea (which has none).
void period(JsonFields& fields, const char* key, double value, bool calm) {
    fields.numberOrNull(key, calm ? HUGE_VAL : value);
}

std::string summaryJson(const core::ComponentSet& set, const core::SeaDiagnostics& d,
                        const std::optional<LiveState>& live) {
    const core::SeaParams& p = set.params;
    const bool calm = !std::isfinite(d.peakFrequency);
    std::string out;
    JsonFields fields(out);
    fields.text("spectrum", core::toString(p.spectrum));
    if (p.spectrum == core::SpectrumModel::Measured && p.measured) {
        fields.text("source", p.measured->source);
        fields.text("record", p.measured->time);
    } else {
        fields.number("wind_speed", p.windSpeed);
        fields.integer("class", set.seaStateClass);
    }
    fields.number("direction_deg", core::radToDeg(p.direction));
    fields.number("gravity", p.gravity);
    if (p.spectrum == core::SpectrumModel::Jonswap || p.spectrum == core::SpectrumModel::Tma) {
        fields.number("fetch", p.fetch);
    }
    fields.numberOrNull("depth", p.depth); // null for deep water
    fields.open("band");
    appendBandJson(out, set.band);
    fields.integer("directions", p.directions);
    fields.text("spreading", core::toString(p.spreading.model));
    fields.text("frequencies", core::toString(p.frequencies));
    fields.integer("seed", static_cast<long long>(p.seed));
    fields.integer("component_count", d.componentCount);
    fields.numberOrNull("w_peak", d.peakFrequency); // null for a calm sea
    period(fields, "tp", d.tp, calm);
    period(fields, "tm01", d.tm01, calm);
    period(fields, "tm02", d.tm02, calm);
    fields.number("hs_full", d.hsFull);
    fields.number("hs_band", d.hsBand);
    fields.number("hs_components", d.hsComponents);
    fields.number("variance", d.variance);
    fields.number("energy", d.energy);
    fields.number("steepness", d.steepness);
    if (live) {
        fields.text("scenario", live->scenario);
        fields.number("time", live->model.time);
        fields.integer("live_components", live->model.componentCount);
        fields.number("hs_live", live->model.hs);
        fields.number("hs_target", live->model.hsTarget);
    }
    fields.open("units");
    appendJsonUnits(out, kSummaryUnits);
    fields.close();
    return out;
}

void write(const SummaryOptions& o, const core::ComponentSet& set,
           const std::optional<LiveState>& live) {
    const core::SeaDiagnostics d = core::diagnose(set);
    if (parseFormat(o.format) == Format::Json) {
        writeStdout(summaryJson(set, d, live));
        return;
    }
    std::ostringstream out;
    writeSeaSummary(out, set, d, o.digits);
    if (live) {
        const auto fmt = [&o](double value) { return formatNumber(value, o.digits); };
        out << "  scenario            " << core::quotePath(live->scenario)
            << ", t = " << fmt(live->model.time) << " s (the steady sea of its wind now, above)\n"
            << "  live components     K = " << live->model.componentCount << ", Hs "
            << fmt(live->model.hs) << " m (target " << fmt(live->model.hsTarget) << " m)\n";
    }
    writeStdout(out.str());
}

/// The sea of a scenario's session at o.at: the steady sea of its wind then, and the live state.
void runScenario(const SummaryOptions& o) {
    o.model.refuseWithScenario();
    const auto session = scenarioSessionAt(o.scenario, o.at, o.dt);
    const core::ComponentSet steady = core::buildComponents(session->model().currentSea());
    write(o, steady, LiveState{o.scenario, session->model().diagnostics()});
}

void run(const SummaryOptions& o, const CLI::App& command) {
    if (!o.scenario.empty()) {
        runScenario(o);
        return;
    }
    for (const char* name : {"--at", "--dt"}) {
        if (command.count(name) > 0) {
            throw UsageError(std::string(name) + " needs --scenario");
        }
    }
    write(o, core::buildComponents(o.model.toSeaParams()), std::nullopt);
}

} // namespace

void addSummaryCommand(CLI::App& app) {
    auto options = std::make_shared<SummaryOptions>();
    CLI::App* command = app.add_subcommand(
        "summary", "Print the sea state for a wind (default 10 m/s), or of a scenario at a time");
    options->model.addModelOptions(*command);
    addFormatOption(*command, options->format, {Format::Table, Format::Json});
    addPrecisionOption(*command, options->digits);
    command->add_option("--scenario", options->scenario,
                        "Scenario file (JSON): the sea of its session at --at instead of the "
                        "model options, which it excludes");
    command->add_option("--at", options->at, "Scenario time (s), in [0, 1e7]")
        ->capture_default_str();
    command->add_option("--dt", options->dt, "Scenario time step (s), > 0")->capture_default_str();
    command->callback([options, command] { run(*options, *command); });
}

} // namespace seastate::app
