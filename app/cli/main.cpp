// seastate: the command line of SeaState. Parses arguments, runs one subcommand, maps errors to
// exit statuses (2 for bad input with a one-line message, 1 for failed work).
#include "Commands.h"
#include "UsageError.h"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <scenario/ScenarioJson.h>

namespace {

int run(int argc, char** argv) {
    using namespace seastate::app;
    CLI::App app{
        "SeaState: wind-driven ocean waves as a sum of spectrum-based Gerstner waves.\n"
        "All quantities are SI: m, s, rad/s, m/s; directions on the command line in degrees.",
        "seastate"};
    app.set_version_flag("--version", std::string("seastate ") + SEASTATE_VERSION);
    app.require_subcommand(1);
    app.fallthrough(false);
    addSummaryCommand(app);
    addSpectrumCommand(app);
    addComponentsCommand(app);
    addProbeCommand(app);
    addTransitionCommand(app);
    addRunCommand(app);
    try {
        // CLI11 reports a missing subcommand before an unknown first word; name the word instead.
        if (argc > 1) {
            const std::string first = argv[1];
            std::string commands;
            bool known = first == "--help" || first == "-h" || first == "--version";
            for (const CLI::App* command :
                 app.get_subcommands([](const CLI::App*) { return true; })) {
                known = known || command->check_name(first);
                commands += (commands.empty() ? "" : ", ") + command->get_name();
            }
            if (!known) {
                throw UsageError("unknown command or option '" + first +
                                 "' (commands: " + commands + "; see seastate --help)");
            }
        }
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& help) {
        return app.exit(help);
    } catch (const CLI::CallForAllHelp& help) {
        return app.exit(help);
    } catch (const CLI::CallForVersion& version) {
        return app.exit(version);
    } catch (const CLI::ParseError& error) {
        std::cerr << "seastate: " << error.what() << " (see seastate --help)\n";
        return kExitUsage;
    } catch (const ExitStatus& status) {
        return status.status();
    } catch (const ScenarioError& error) {
        std::cerr << "seastate: " << error.what() << '\n';
        return kExitUsage;
    } catch (const UsageError& error) {
        std::cerr << "seastate: " << error.what() << '\n';
        return kExitUsage;
    } catch (const std::invalid_argument& error) {
        std::cerr << "seastate: " << error.what() << '\n';
        return kExitUsage;
    } catch (const std::exception& error) {
        std::cerr << "seastate: error: " << error.what() << '\n';
        return kExitFailure;
    }
    return kExitOk;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (...) {
        std::cerr << "seastate: internal error\n"; // anything run() did not map to a status
        return seastate::app::kExitFailure;
    }
}
