// The subcommands of `seastate`. Each registers itself on the top-level CLI11 app; its callback
// builds its output in memory and prints it only when everything succeeded, except that the
// commands whose output can be large (probe, transition) stream it once the input is checked.
#pragma once

#include <CLI/CLI.hpp>

namespace seastate::app {

void addSummaryCommand(CLI::App& app);
void addSpectrumCommand(CLI::App& app);
void addComponentsCommand(CLI::App& app);
void addProbeCommand(CLI::App& app);
void addTransitionCommand(CLI::App& app);
void addRunCommand(CLI::App& app);
void addStatsCommand(CLI::App& app);
void addKinematicsCommand(CLI::App& app);
void addExportInputsCommand(CLI::App& app);

} // namespace seastate::app
