// seastate: the command line of SeaState. Parses arguments, runs one subcommand, maps errors to
// exit statuses (2 for bad input with a one-line message, 1 for failed work).
#include "Commands.h"
#include "UsageError.h"

#include <scenario/ScenarioJson.h>

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
    using namespace seastate::app;
    CLI::App app{"SeaState: wind-driven ocean waves as a sum of spectrum-based Gerstner waves.\n"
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
