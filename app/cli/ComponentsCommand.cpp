// `seastate components`: the steady-state component set of a sea.
#include "Commands.h"
#include "ModelOptions.h"
#include "TextOutput.h"

#include <seastate/core/Angles.h>
#include <seastate/core/Diagnostics.h>

#include <iostream>
#include <memory>
#include <sstream>

namespace seastate::app {
namespace {

struct ComponentsOptions {
    ModelOptions model;
    std::string format;
};

nlohmann::json componentsJson(const core::ComponentSet& set, const core::SeaDiagnostics& d) {
    nlohmann::json list = nlohmann::json::array();
    for (const core::WaveComponent& c : set.components) {
        list.push_back({{"w", c.w},
                        {"theta", c.theta},
                        {"k", c.k},
                        {"amplitude", c.amplitude},
                        {"phase", c.phase},
                        {"dw", c.dw},
                        {"dtheta", c.dtheta}});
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

void run(const ComponentsOptions& o) {
    const core::ComponentSet set = core::buildComponents(o.model.toSeaParams());
    const core::SeaDiagnostics d = core::diagnose(set);
    std::ostringstream out;
    const Format format = parseFormat(o.format);
    if (format == Format::Json) {
        out << componentsJson(set, d).dump(2) << '\n';
    } else {
        NumberTable table({"i", "j", "w", "theta", "k", "amplitude", "phase", "dw", "dtheta"});
        const int m = set.params.directions;
        for (std::size_t n = 0; n < set.components.size(); ++n) {
            const core::WaveComponent& c = set.components[n];
            table.addRow({static_cast<double>(n / m + 1), static_cast<double>(n % m + 1), c.w,
                          c.theta, c.k, c.amplitude, c.phase, c.dw, c.dtheta});
        }
        if (format == Format::Table) {
            writeSeaSummary(out, set, d);
            out << '\n';
        }
        table.write(out, format);
    }
    std::cout << out.str();
}

} // namespace

void addComponentsCommand(CLI::App& app) {
    auto options = std::make_shared<ComponentsOptions>();
    CLI::App* command = app.add_subcommand(
        "components", "List the wave components (w, theta, k, amplitude, phase) of a sea");
    options->model.addModelOptions(*command);
    addFormatOption(*command, options->format, {"table", "csv", "json"});
    command->callback([options] { run(*options); });
}

} // namespace seastate::app
