// `seastate components`: the steady-state component set of a sea, or the live component set of a
// scenario at a given time.
#include "Commands.h"
#include "ModelOptions.h"
#include "TextOutput.h"
#include "UsageError.h"

#include <seastate/core/Angles.h>
#include <seastate/core/Compass.h>
#include <seastate/core/Diagnostics.h>
#include <seastate/core/SeaSession.h>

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

nlohmann::json componentsJson(const core::ComponentSet& set, const core::SeaDiagnostics& d) {
    nlohmann::json list = nlohmann::json::array();
    for (const core::WaveComponent& c : set.components) {
        list.push_back({{"w", c.w},
                        {"theta_deg", degrees(c.theta)},
                        {"k", c.k},
                        {"amplitude", c.amplitude},
                        {"phase", c.phase},
                        {"dw", c.dw},
                        {"dtheta_deg", core::radToDeg(c.dtheta)}});
    }
    const core::SeaParams& p = set.params;
    return {{"wind_speed", p.windSpeed},
            {"direction_deg", core::radToDeg(p.direction)},
            {"seed", p.seed},
            {"class", set.seaStateClass},
            {"band", bandJson(set.band)},
            {"directions", p.directions},
            {"spectrum", core::toString(p.spectrum)},
            {"spreading", core::toString(p.spreading.model)},
            {"gravity", p.gravity},
            {"depth", p.depth}, // JSON null for deep water
            {"w_peak", d.peakFrequency},
            {"hs_full", d.hsFull},
            {"hs_band", d.hsBand},
            {"hs_components", d.hsComponents},
            {"components", list}};
}

/// The live set of a scenario at o.at, in the JSON shape of the steady set plus time, id and
/// target.
void runScenario(const ComponentsOptions& o) {
    const core::Scenario scenario = loadScenarioFile(o.scenario);
    if (!std::isfinite(o.at) || o.at < 0.0 || o.at > 1e7) {
        throw UsageError("--at must be a time in [0, 1e7] s (got " + formatNumber(o.at) + ")");
    }
    if (!std::isfinite(o.dt) || !(o.dt > 0.0)) {
        throw UsageError("--dt must be a finite number > 0 s (got " + formatNumber(o.dt) + ")");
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
    std::ostringstream out;
    const Format format = parseFormat(o.format);
    if (format == Format::Json) {
        nlohmann::json list = nlohmann::json::array();
        for (const core::LiveComponent& c : model.components()) {
            list.push_back({{"id", c.id},
                            {"w", c.wave.w},
                            {"theta_deg", degrees(c.wave.theta)},
                            {"k", c.wave.k},
                            {"amplitude", c.wave.amplitude},
                            {"target", c.target},
                            {"phase", c.wave.phase},
                            {"dw", c.wave.dw},
                            {"dtheta_deg", core::radToDeg(c.wave.dtheta)}});
        }
        nlohmann::json doc = componentsJson(steady, d);
        doc["scenario"] = o.scenario;
        doc["time"] = sim.time();
        doc["hs_components"] = live.hs;
        doc["hs_target"] = live.hsTarget;
        doc["components"] = list;
        out << doc.dump(2) << '\n';
    } else {
        NumberTable table(
            {"id", "w", "theta_deg", "k", "amplitude", "target", "phase", "dw", "dtheta_deg"});
        for (const core::LiveComponent& c : model.components()) {
            table.addRow({static_cast<double>(c.id), c.wave.w, degrees(c.wave.theta), c.wave.k,
                          c.wave.amplitude, c.target, c.wave.phase, c.wave.dw,
                          core::radToDeg(c.wave.dtheta)});
        }
        table.write(out, format);
    }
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
        out << componentsJson(set, d).dump(2) << '\n';
    } else {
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
