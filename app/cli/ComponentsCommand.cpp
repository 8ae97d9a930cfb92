// `seastate components`: the steady-state component set of a sea, or the live component set of a
// scenario at a given time.
#include "Commands.h"
#include "JsonText.h"
#include "ModelOptions.h"
#include "TextOutput.h"
#include "UsageError.h"

#include <seastate/core/Angles.h>
#include <seastate/core/Compass.h>
#include <seastate/core/Diagnostics.h>
#include <seastate/core/Limits.h>
#include <seastate/core/SeaSession.h>

#include <cmath>
#include <initializer_list>
#include <iostream>
#include <memory>
#include <scenario/ScenarioJson.h>
#include <sstream>

namespace seastate::app {
namespace {

struct ComponentsOptions {
    ModelOptions model;
    std::string format;
    std::string scenario; ///< empty = build a steady sea from the model options
    double at = 0.0;      ///< scenario time (s)
    double dt = 0.1;      ///< scenario time step (s)
};

/// Options that describe a steady sea and so cannot be combined with --scenario.
const std::vector<std::string> kModelOptionNames{
    "--wind", "--spectrum", "--fetch", "--gravity", "--direction", "--directions", "--spreading",
    "--s",    "--depth",    "--seed",  "--w-min",   "--w-max",     "--dw"};

/// A direction (rad) as printed: degrees in [0, 360), from +x toward +z (docs/directions.md).
double degrees(double theta) {
    return core::wrapDegrees(core::radToDeg(theta));
}

/// `  "key": value,` lines of a JSON object, streamed: the value is appended by `value`.
class JsonFields {
public:
    explicit JsonFields(std::string& out) : m_out(out) {}
    void number(const char* key, double value) {
        open(key);
        appendJsonNumber(m_out, value);
    }
    void integer(const char* key, long long value) {
        open(key);
        appendJsonInteger(m_out, value);
    }
    void text(const char* key, const std::string& value) {
        open(key);
        appendJsonString(m_out, value);
    }
    /// Opens `key` and leaves the value to the caller.
    void open(const char* key) {
        m_out += m_first ? "{\n  " : ",\n  ";
        m_first = false;
        appendJsonKey(m_out, key);
    }

private:
    std::string& m_out;
    bool m_first = true;
};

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
    fields.open("depth");
    if (p.depth == core::kDeepWater) {
        out += "null"; // deep water
    } else {
        appendJsonNumber(out, p.depth);
    }
    fields.open("w_peak");
    appendJsonNumberOrInfinity(out, d.peakFrequency); // null (+inf) for a calm sea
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
    const core::Scenario scenario = loadScenarioFile(o.scenario);
    if (!std::isfinite(o.at) || o.at < 0.0 || o.at > 1e7) {
        throw UsageError("--at must be a time in [0, 1e7] s (got " + formatNumber(o.at) + ")");
    }
    if (!core::limits::kSessionStep.contains(o.dt)) {
        throw UsageError("--dt must be a time step in " +
                         core::limits::toString(core::limits::kSessionStep) + " s (got " +
                         formatNumber(o.dt) + ")");
    }
    if (o.at / o.dt > 1e8) {
        throw UsageError("--at / --dt gives more than 1e8 steps; raise --dt");
    }
    core::SessionParams params;
    params.maxStep = o.dt;
    core::SeaSession sim(scenario, params);
    sim.advanceTo(o.at);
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
    NumberTable table(
        {"id", "w", "theta_deg", "k", "amplitude", "target", "phase", "dw", "dtheta_deg"});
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
        for (const std::string& name : kModelOptionNames) {
            if (command.count(name) > 0) {
                throw UsageError(name +
                                 " cannot be combined with --scenario (the scenario sets the sea)");
            }
        }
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
        NumberTable table(
            {"i", "j", "w", "theta_deg", "k", "amplitude", "phase", "dw", "dtheta_deg"});
        const int m = set.params.directions;
        for (std::size_t n = 0; n < set.components.size(); ++n) {
            const core::WaveComponent& c = set.components[n];
            const std::size_t i = n / m + 1; // frequency bin, from 1
            const std::size_t j = n % m + 1; // direction bin, from 1
            table.addRow({static_cast<double>(i), static_cast<double>(j), c.w, degrees(c.theta),
                          c.k, c.amplitude, c.phase, c.dw, core::radToDeg(c.dtheta)});
        }
        if (format == Format::Table) {
            writeSeaSummary(out, set, d);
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
    command->add_option("--scenario", options->scenario,
                        "Scenario file (JSON): list its live components at --at instead");
    command->add_option("--at", options->at, "Scenario time (s), >= 0")->capture_default_str();
    command->add_option("--dt", options->dt, "Scenario time step (s), > 0")->capture_default_str();
    command->callback([options, command] { run(*options, *command); });
}

} // namespace seastate::app
