// `seastate transition`: the time series of a scenario's wind transition, per component
// (amplitude and target) or as totals (Hs, energy, component count).
#include <seastate/app/cli/Commands.h>
#include <seastate/app/cli/JsonText.h>
#include <seastate/app/cli/TextOutput.h>
#include <seastate/app/cli/UsageError.h>
#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Compass.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/common/ResourceEstimate.h>
#include <seastate/core/session/SeaSession.h>

#include <cmath>
#include <initializer_list>
#include <iostream>
#include <memory>
#include <string>

namespace seastate::app {
namespace {

struct TransitionOptions {
    std::string scenario;
    double dt = 0.1;            ///< (s)
    double duration = 0.0;      ///< (s), used when durationGiven
    bool durationGiven = false; ///< else the scenario's output.duration
    int every = 10;
    std::string format;
    bool totals = false;
    int digits = core::limits::kDefaultPrecision; ///< --precision of the CSV
};

/// The CSV columns of the component rows and of --totals (also the JSON steps' keys).
const std::vector<Column> kComponentColumns{{"t", "s"},         {"id", ""},
                                            {"w", "rad/s"},     {"theta_deg", "deg"},
                                            {"amplitude", "m"}, {"target", "m"}};
const std::vector<Column> kTotalColumns{
    {"t", "s"},         {"wind_speed", "m/s"}, {"direction_deg", "deg"}, {"hs", "m"},
    {"hs_target", "m"}, {"energy", "J/m^2"},   {"components", ""}};

constexpr double kMaxSteps = 1e7;
constexpr double kMaxRows = 2e7;

/// One step as a JSON object on one line.
void appendStepJson(std::string& out, const core::SeaSession& sim, bool totals) {
    const core::WindModelDiagnostics d = sim.model().diagnostics();
    const auto number = [&](const char* key, double value, bool first = false) {
        out += first ? "{" : ", ";
        appendJsonKey(out, key);
        appendJsonNumber(out, value);
    };
    number("t", sim.time(), true);
    number("wind_speed", d.windSpeed);
    number("direction_deg", core::radToDeg(d.direction));
    number("hs", d.hs);
    number("hs_target", d.hsTarget);
    number("energy", d.energy);
    out += ", ";
    appendJsonKey(out, "components");
    appendJsonInteger(out, static_cast<long long>(d.componentCount));
    if (!totals) {
        out += ", ";
        appendJsonKey(out, "amplitudes");
        out += '[';
        bool first = true;
        for (const core::LiveComponent& c : sim.model().components()) {
            out += first ? "" : ", ";
            first = false;
            out += "{";
            appendJsonKey(out, "id");
            appendJsonInteger(out, static_cast<long long>(c.id));
            number("w", c.wave.w);
            number("theta_deg", core::wrapDegrees(core::radToDeg(c.wave.theta)));
            number("amplitude", c.wave.amplitude);
            number("target", c.target);
            out += "}";
        }
        out += ']';
    }
    out += "}";
}

/// The lines of one output step: a JSON step object, one totals row, or one row per component.
void appendStep(std::string& out, const core::SeaSession& sim, const TransitionOptions& o,
                bool firstStep) {
    if (parseFormat(o.format) == Format::Json) {
        out += firstStep ? "    " : ",\n    ";
        appendStepJson(out, sim, o.totals);
    } else if (o.totals) {
        const core::WindModelDiagnostics d = sim.model().diagnostics();
        appendCsvRow(out,
                     {sim.time(), d.windSpeed, core::radToDeg(d.direction), d.hs, d.hsTarget,
                      d.energy, static_cast<double>(d.componentCount)},
                     o.digits);
    } else {
        for (const core::LiveComponent& c : sim.model().components()) {
            appendCsvRow(out,
                         {sim.time(), static_cast<double>(c.id), c.wave.w,
                          core::wrapDegrees(core::radToDeg(c.wave.theta)), c.wave.amplitude,
                          c.target},
                         o.digits);
        }
    }
}

void run(const TransitionOptions& o) {
    const core::Scenario scenario = loadScenarioFile(o.scenario);
    const double duration = o.durationGiven ? o.duration : scenario.output.duration;
    if (!core::limits::kSessionStep.contains(o.dt)) {
        throw UsageError("--dt must be a time step in " +
                         core::limits::toString(core::limits::kSessionStep) + " s (got " +
                         formatNumber(o.dt) + ")");
    }
    if (!std::isfinite(duration) || duration < 0.0) {
        throw UsageError("--duration must be a finite number >= 0 s (got " +
                         formatNumber(duration) + ")");
    }
    if (o.every < 1) {
        throw UsageError("--every must be an integer >= 1 (got " + std::to_string(o.every) + ")");
    }
    const double steps = std::floor(duration / o.dt * (1.0 + 1e-12));
    if (steps > kMaxSteps) {
        throw UsageError("--duration / --dt gives " + formatNumber(steps) +
                         " steps; at most 1e7 are allowed");
    }
    // Refused up front from the largest component count the schedule can reach, so that nothing
    // is printed of an output that would be cut off.
    const double printed = std::floor(steps / o.every) + 1.0;
    const double rows = printed * (o.totals ? 1.0 : core::estimateResources(scenario).components);
    if (rows > kMaxRows) {
        throw UsageError("the output could reach " + formatNumber(rows) +
                         " rows (at most 2e7 are allowed); raise --every or --dt, or use --totals");
    }
    core::SessionParams params;
    params.maxStep = o.dt;
    core::SeaSession sim(scenario, params);
    // Streamed: memory stays that of one step whatever the length of the output.
    StdoutWriter out;
    if (parseFormat(o.format) == Format::Json) {
        std::string& text = out.text();
        JsonFields header(text);
        header.text("scenario", o.scenario);
        header.number("dt", o.dt);
        header.text("mode", core::toString(scenario.transition.mode));
        header.number("rate", scenario.transition.rate);
        header.open("units");
        std::vector<Column> units{{"dt", "s"}, {"rate", "(m/s)/(m/s)"}};
        units.insert(units.end(), kTotalColumns.begin(), kTotalColumns.end());
        units.insert(units.end(), kComponentColumns.begin() + 2, kComponentColumns.end());
        appendJsonUnits(text, units);
        text += ",\n  \"steps\": [\n";
    } else {
        out.text() += headerLine(o.totals ? kTotalColumns : kComponentColumns) + '\n';
    }
    const auto n = static_cast<long long>(steps);
    for (long long i = 0; i <= n; ++i) {
        if (i > 0) {
            sim.advanceTo(static_cast<double>(i) * o.dt);
        }
        if (i % o.every == 0) {
            appendStep(out.text(), sim, o, i == 0);
            out.flushIfFull();
        }
    }
    if (parseFormat(o.format) == Format::Json) {
        out.text() += "\n  ]\n}\n";
    }
    out.flush();
}

} // namespace

void addTransitionCommand(CLI::App& app) {
    auto options = std::make_shared<TransitionOptions>();
    CLI::App* command = app.add_subcommand(
        "transition", "Time series of a scenario's wind transition: each component's amplitude "
                      "and target, or totals (Hs, energy, component count)");
    command->add_option("--scenario", options->scenario, "Scenario file (JSON)")->required();
    command->add_option("--dt", options->dt, "Time step (s), > 0")->capture_default_str();
    command->add_option("--duration", options->duration,
                        "Simulated time (s); default: the scenario's output.duration");
    command->add_option("--every", options->every, "Print every N-th step, N >= 1")
        ->capture_default_str();
    addFormatOption(*command, options->format, {Format::Csv, Format::Json});
    addPrecisionOption(*command, options->digits);
    command->add_flag("--totals", options->totals,
                      "Print t, wind_speed, direction_deg, hs, hs_target, energy, components per "
                      "step instead of one row per component");
    command->callback([options, command] {
        options->durationGiven = command->count("--duration") > 0;
        run(*options);
    });
}

} // namespace seastate::app
