// The command line of SeaState: parses arguments, runs one subcommand, maps errors to exit
// statuses (2 for bad input with a one-line message, 1 for failed work).
#include "Cli.h"

#include "Commands.h"
#include "UsageError.h"

#include <seastate/core/Quoted.h>

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdlib>
#include <exception>
#include <new>
#include <ostream>
#include <regex>
#include <scenario/ScenarioJson.h>

namespace seastate::app {
namespace {

/// Numbers on the command line are plain decimals: CLI11 would also take 0x1F, 0b101, 0o17 or
/// 1'000 and (for unsigned options) wrap a sign, which are never what a person meant.
CLI::Validator decimalNumber(bool integer, bool isUnsigned) {
    static const std::regex real(R"([+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?)");
    static const std::regex whole(R"([+-]?[0-9]+)");
    static const std::regex natural(R"([0-9]+)");
    const std::regex& pattern = isUnsigned ? natural : integer ? whole : real;
    const char* what = isUnsigned ? "a whole number >= 0"
                       : integer  ? "a whole number"
                                  : "a decimal number";
    return {[&pattern, what, integer, isUnsigned](std::string& value) {
                if (!std::regex_match(value, pattern)) {
                    return "'" + value + "' is not " + what;
                }
                // strto* saturate on overflow; say so instead of using the saturated value.
                errno = 0;
                if (isUnsigned) {
                    (void)std::strtoull(value.c_str(), nullptr, 10);
                } else if (integer) {
                    (void)std::strtoll(value.c_str(), nullptr, 10);
                }
                return errno == ERANGE ? "'" + value + "' is out of range" : std::string();
            },
            ""};
}

/// A text option given as "" (a file, a folder, a list, a name): never what a person meant, and
/// an empty value must not stand for the option's absence (the default).
CLI::Validator nonEmptyText() {
    return {[](std::string& value) {
                return value.empty() ? std::string("an empty value is not allowed; leave the "
                                                   "option out for its default")
                                     : std::string();
            },
            ""};
}

/// Adds decimalNumber() to every numeric option of `app` and its subcommands, and nonEmptyText()
/// to every text option.
void requireDecimalNumbers(CLI::App& app) {
    for (CLI::Option* option : app.get_options()) {
        const std::string type = option->get_type_name();
        if (type == "UINT") {
            // -0 is the whole number 0: read it so, rather than call it negative.
            option->transform(CLI::Validator(
                [](std::string& value) {
                    if (value.size() > 1 && value[0] == '-' &&
                        value.find_first_not_of('0', 1) == std::string::npos) {
                        value = "0";
                    }
                    return std::string();
                },
                ""));
        }
        if (type == "FLOAT" || type == "INT" || type == "UINT") {
            option->check(decimalNumber(type != "FLOAT", type == "UINT"));
        } else if (type == "TEXT") {
            option->check(nonEmptyText());
        }
    }
    for (CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
        requireDecimalNumbers(*command);
    }
}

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
