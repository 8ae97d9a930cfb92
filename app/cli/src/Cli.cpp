// The command line of SeaState: parses arguments, runs one subcommand, maps errors to exit
// statuses (2 for bad input with a one-line message, 1 for failed work).
#include <seastate/app/cli/Cli.h>
#include <seastate/app/cli/Commands.h>
#include <seastate/app/cli/ModelOptions.h>
#include <seastate/app/cli/UsageError.h>
#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/Quoted.h>

#include <CLI/CLI.hpp>

#include <exception>
#include <new>
#include <ostream>

namespace seastate::app {
namespace {

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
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
    addStatsCommand(app);
    addKinematicsCommand(app);
    addExportInputsCommand(app);
    requireDecimalNumbers(app);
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
        return app.exit(help, out, err);
    } catch (const CLI::CallForAllHelp& help) {
        return app.exit(help, out, err);
    } catch (const CLI::CallForVersion& version) {
        return app.exit(version, out, err);
    } catch (const CLI::ParseError& error) {
        err << "seastate: " << core::boundedLine(error.what()) << " (see seastate --help)\n";
        return kExitUsage;
    } catch (const ExitStatus& status) {
        return status.status();
    } catch (const ScenarioError& error) {
        err << "seastate: " << core::boundedLine(error.what()) << '\n';
        return kExitUsage;
    } catch (const UsageError& error) {
        err << "seastate: " << core::boundedLine(error.what()) << '\n';
        return kExitUsage;
    } catch (const std::invalid_argument& error) {
        err << "seastate: " << core::boundedLine(error.what()) << '\n';
        return kExitUsage;
    } catch (const std::bad_alloc&) {
        err << "seastate: error: out of memory\n";
        return kExitFailure;
    } catch (const std::exception& error) {
        err << "seastate: error: " << core::boundedLine(error.what()) << '\n';
        return kExitFailure;
    }
    return kExitOk;
}

} // namespace

int runCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
    try {
        return run(argc, argv, out, err);
    } catch (...) {
        err << "seastate: internal error\n"; // anything run() did not map to a status
        return kExitFailure;
    }
}

} // namespace seastate::app
