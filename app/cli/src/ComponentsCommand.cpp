// `seastate components`: the steady-state component set of a sea, or the live component set of a
// scenario at a given time.
#include <seastate/app/cli/Commands.h>
#include <seastate/app/cli/JsonText.h>
#include <seastate/app/cli/ModelOptions.h>
#include <seastate/app/cli/ScenarioAt.h>
#include <seastate/app/cli/TextOutput.h>
#include <seastate/app/cli/UsageError.h>
#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Compass.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/session/SeaSession.h>
#include <seastate/core/spectra/Diagnostics.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <iostream>
#include <memory>
#include <sstream>

namespace seastate::app {
namespace {

struct ComponentsOptions {
    ModelOptions model;
    std::string format;
    std::string scenario; ///< empty = build a steady sea from the model options
    double at = 0.0;      ///< scenario time (s)
    double dt = 0.1;      ///< scenario time step (s)
    int digits = 6;       ///< --precision of the table and CSV
};

/// A direction (rad) as printed: degrees in [0, 360), from +x toward +z (docs/directions.md).
double degrees(double theta) {
    return core::wrapDegrees(core::radToDeg(theta));
}

/// The columns of the steady set and of a scenario's live set (also the JSON list's keys).
const std::vector<Column> kSteadyColumns{
    {"i", ""},          {"j", ""},        {"w", "rad/s"},  {"theta_deg", "deg"}, {"k", "rad/m"},
    {"amplitude", "m"}, {"phase", "rad"}, {"dw", "rad/s"}, {"dtheta_deg", "deg"}};
const std::vector<Column> kLiveColumns{{"id", ""},       {"w", "rad/s"},     {"theta_deg", "deg"},
                                       {"k", "rad/m"},   {"amplitude", "m"}, {"target", "m"},
                                       {"phase", "rad"}, {"dw", "rad/s"},    {"dtheta_deg", "deg"}};
/// The units of the set's own JSON fields (appendSetFields, hs_components, time, hs_target).
const std::vector<Column> kSetUnits{
    {"wind_speed", "m/s"}, {"direction_deg", "deg"}, {"w_min", "rad/s"},     {"w_max", "rad/s"},
    {"dw", "rad/s"},       {"gravity", "m/s^2"},     {"depth", "m"},         {"w_peak", "rad/s"},
    {"hs_full", "m"},      {"hs_band", "m"},         {"hs_components", "m"}, {"time", "s"},
    {"hs_target", "m"}};

/// The "units" of a component set's JSON document: its fields', then its list's.
void appendUnits(JsonFields& fields, std::string& out, const std::vector<Column>& list) {
    std::vector<Column> all = kSetUnits;
    for (const Column& column : list) {
        const bool listed = std::any_of(all.begin(), all.end(), [&column](const Column& known) {
            return known.name == column.name;
        });
        if (!listed) {
            all.push_back(column);
        }
    }
    fields.open("units");
    appendJsonUnits(out, all);
}

/// The fields of a component set's JSON document before its "components" list.
void appendSetFields(JsonFields& fields, std::string& out, const core::ComponentSet& set,
                     const core::SeaDiagnostics& d) {
    const core::SeaParams& p = set.params;
    fields.number("wind_speed", p.windSpeed);
    fields.number("direction_deg", core::radToDeg(p.direction));
    fields.integer("seed", static_cast<long long>(p.seed));
    fields.integer("class", set.seaStateClass);
    fields.open("band");
    appendBandJson(out, set.band);
    fields.integer("directions", p.directions);
    fields.text("spectrum", core::toString(p.spectrum));
    fields.text("spreading", core::toString(p.spreading.model));
    fields.number("gravity", p.gravity);
    fields.numberOrNull("depth", p.depth);          // null for deep water (+inf)
    fields.numberOrNull("w_peak", d.peakFrequency); // null for a calm sea (+inf)
    fields.number("hs_full", d.hsFull);
    fields.number("hs_band", d.hsBand);
}

/// One `{"key": number, ...}` line of a component list, led by `"id": id` when id >= 0.
void appendComponentLine(std::string& out, bool first, long long id,
                         std::initializer_list<std::pair<const char*, double>> values) {
    out += first ? "\n    {" : ",\n    {";
    bool firstValue = true;
    if (id >= 0) {
        appendJsonKey(out, "id");
        appendJsonInteger(out, id);
        firstValue = false;
    }
    for (const auto& [key, value] : values) {
        out += firstValue ? "" : ", ";
        firstValue = false;
        appendJsonKey(out, key);
        appendJsonNumber(out, value);
    }
    out += "}";
}

/// Throws std::runtime_error unless every component's numbers are finite: checked before a
/// streamed output starts, so that a non-finite value is a failure, not half a document.
void requireFinite(const core::WaveComponent& c) {
    for (const double value : {c.w, c.theta, c.k, c.amplitude, c.phase, c.dw, c.dtheta}) {
        if (!std::isfinite(value)) {
            throw std::runtime_error("the model gave a non-finite component; nothing was written");
        }
    }
}

/// The steady set as JSON, streamed to standard output (its text can reach hundreds of MB).
void writeComponentsJson(const core::ComponentSet& set, const core::SeaDiagnostics& d) {
    for (const core::WaveComponent& c : set.components) {
        requireFinite(c);
    }
    StdoutWriter stream;
    std::string& out = stream.text();
    JsonFields fields(out);
    appendSetFields(fields, out, set, d);
    fields.number("hs_components", d.hsComponents);
    appendUnits(fields, out, kSteadyColumns);
    fields.open("components");
    out += "[";
    bool first = true;
    for (const core::WaveComponent& c : set.components) {
        appendComponentLine(out, first, -1,
                            {{"w", c.w},
                             {"theta_deg", degrees(c.theta)},
                             {"k", c.k},
                             {"amplitude", c.amplitude},
                             {"phase", c.phase},
                             {"dw", c.dw},
                             {"dtheta_deg", core::radToDeg(c.dtheta)}});
        first = false;
        stream.flushIfFull();
    }
    out += first ? "]\n}\n" : "\n  ]\n}\n";
    stream.flush();
}

/// The live set of a scenario at o.at, in the JSON shape of the steady set plus time, id and
/// target.
void runScenario(const ComponentsOptions& o) {
    const auto session = scenarioSessionAt(o.scenario, o.at, o.dt);
    const core::SeaSession& sim = *session;
    const core::WindModel& model = sim.model();
    // The steady set of the current wind gives the band, class and spectrum diagnostics.
    const core::ComponentSet steady = core::buildComponents(model.currentSea());
    const core::SeaDiagnostics d = core::diagnose(steady);
    const core::WindModelDiagnostics live = model.diagnostics();
    const Format format = parseFormat(o.format);
    if (format == Format::Json) {
        for (const core::LiveComponent& c : model.components()) {
            requireFinite(c.wave);
            if (!std::isfinite(c.target)) {
                throw std::runtime_error("the model gave a non-finite target; nothing was written");
            }
        }
        StdoutWriter stream;
        std::string& text = stream.text();
        JsonFields fields(text);
        appendSetFields(fields, text, steady, d);
        fields.text("scenario", o.scenario);
        fields.number("time", sim.time());
        fields.number("hs_components", live.hs);
        fields.number("hs_target", live.hsTarget);
        appendUnits(fields, text, kLiveColumns);
        fields.open("components");
        text += "[";
        bool first = true;
        for (const core::LiveComponent& c : model.components()) {
            appendComponentLine(text, first, static_cast<long long>(c.id),
                                {{"w", c.wave.w},
                                 {"theta_deg", degrees(c.wave.theta)},
                                 {"k", c.wave.k},
                                 {"amplitude", c.wave.amplitude},
                                 {"target", c.target},
                                 {"phase", c.wave.phase},
                                 {"dw", c.wave.dw},
                                 {"dtheta_deg", core::radToDeg(c.wave.dtheta)}});
            first = false;
            stream.flushIfFull();
        }
        text += first ? "]\n}\n" : "\n  ]\n}\n";
        stream.flush();
        return;
    }
    std::ostringstream out;
    NumberTable table(kLiveColumns, o.digits);
    for (const core::LiveComponent& c : model.components()) {
        table.addRow({static_cast<double>(c.id), c.wave.w, degrees(c.wave.theta), c.wave.k,
                      c.wave.amplitude, c.target, c.wave.phase, c.wave.dw,
                      core::radToDeg(c.wave.dtheta)});
    }
    table.write(out, format);
    writeStdout(out.str());
}

void run(const ComponentsOptions& o, const CLI::App& command) {
    if (!o.scenario.empty()) {
        o.model.refuseWithScenario();
        runScenario(o);
        return;
    }
    if (command.count("--at") > 0) {
        throw UsageError("--at needs --scenario");
    }
    const core::ComponentSet set = core::buildComponents(o.model.toSeaParams());
    const core::SeaDiagnostics d = core::diagnose(set);
    std::ostringstream out;
    const Format format = parseFormat(o.format);
    if (format == Format::Json) {
        writeComponentsJson(set, d);
        return;
    }
    {
        NumberTable table(kSteadyColumns, o.digits);
        const int m = set.params.directions;
        for (std::size_t n = 0; n < set.components.size(); ++n) {
            const core::WaveComponent& c = set.components[n];
            const std::size_t i = n / m + 1; // frequency bin, from 1
            const std::size_t j = n % m + 1; // direction bin, from 1
            table.addRow({static_cast<double>(i), static_cast<double>(j), c.w, degrees(c.theta),
                          c.k, c.amplitude, c.phase, c.dw, core::radToDeg(c.dtheta)});
        }
        if (format == Format::Table) {
            writeSeaSummary(out, set, d, o.digits);
            out << '\n';
        }
        table.write(out, format);
    }
    writeStdout(out.str());
}

} // namespace

void addComponentsCommand(CLI::App& app) {
    auto options = std::make_shared<ComponentsOptions>();
    CLI::App* command = app.add_subcommand(
        "components", "List the wave components (w, theta, k, amplitude, phase) of a sea");
    options->model.addModelOptions(*command);
    addFormatOption(*command, options->format, {Format::Table, Format::Csv, Format::Json});
    addPrecisionOption(*command, options->digits);
    command->add_option("--scenario", options->scenario,
                        "Scenario file (JSON): list its live components at --at instead");
    command->add_option("--at", options->at, "Scenario time (s), >= 0")->capture_default_str();
    command->add_option("--dt", options->dt, "Scenario time step (s), > 0")->capture_default_str();
    command->callback([options, command] { run(*options, *command); });
}

} // namespace seastate::app
