// Python keywords into the command line's ModelOptions: the given ones become the arguments of
// a parse by the same CLI11 options, so ranges, defaults and messages are the CLI's.
#include "SeaOptions.h"

#include <seastate/app/cli/ModelOptions.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <vector>

namespace seastate::python {
namespace {

/// A double as text that CLI11 reads back to the same value (17 significant digits).
std::string exact(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

/// The arguments of the given options, "--name value" each.
std::vector<std::string> arguments(const SeaOptions& o) {
    std::vector<std::string> args{"seastate"};
    const auto real = [&args](const char* name, const std::optional<double>& value) {
        if (value) {
            args.insert(args.end(), {name, exact(*value)});
        }
    };
    const auto text = [&args](const char* name, const std::optional<std::string>& value) {
        if (value) {
            args.insert(args.end(), {name, *value});
        }
    };
    real("--wind", o.wind);
    text("--spectrum", o.spectrum);
    real("--fetch", o.fetch);
    real("--gravity", o.gravity);
    real("--direction", o.direction);
    text("--directions", o.directions);
    text("--spreading", o.spreading);
    real("--s", o.s);
    real("--depth", o.depth);
    text("--seed", o.seed);
    text("--frequencies", o.frequencies);
    real("--frequency-period", o.frequencyPeriod);
    real("--w-min", o.wMin);
    real("--w-max", o.wMax);
    real("--dw", o.dw);
    text("--spectrum-file", o.spectrumFile);
    text("--record", o.record);
    return args;
}

} // namespace

core::SeaParams SeaOptions::toSeaParams() const {
    // ModelOptions keeps a pointer to its command (to ask which options were given): both live
    // until the sea is built.
    CLI::App command;
    app::ModelOptions model;
    model.addModelOptions(command);
    app::requireDecimalNumbers(command); // the command line's checks and messages
    const std::vector<std::string> args = arguments(*this);
    std::vector<const char*> argv;
    argv.reserve(args.size());
    for (const std::string& arg : args) {
        argv.push_back(arg.c_str());
    }
    command.parse(static_cast<int>(argv.size()), argv.data());
    return model.toSeaParams();
}

} // namespace seastate::python
