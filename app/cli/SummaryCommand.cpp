// `seastate summary`: the sea state for a wind, as a person reads it.
#include "Commands.h"
#include "ModelOptions.h"
#include "TextOutput.h"

#include <seastate/core/Diagnostics.h>

#include <iostream>
#include <memory>
#include <sstream>

namespace seastate::app {

void addSummaryCommand(CLI::App& app) {
    auto options = std::make_shared<ModelOptions>();
    CLI::App* command =
        app.add_subcommand("summary", "Print the sea state for a wind (default 10 m/s)");
    options->addModelOptions(*command);
    command->callback([options] {
        const core::ComponentSet set = core::buildComponents(options->toSeaParams());
        std::ostringstream out;
        writeSeaSummary(out, set, core::diagnose(set));
        writeStdout(out.str());
    });
}

} // namespace seastate::app
