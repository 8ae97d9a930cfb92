// The seastate command line as a function: parses arguments, runs one subcommand and maps errors
// to exit statuses, so that main() and in-process tests (the argument fuzzer) share one path.
#pragma once

#include <iosfwd>

namespace seastate::app {

/// Runs `seastate argv[1..argc)` and returns its exit status (0 ok, 1 failed work, 2 bad input,
/// 128 + signal after SIGINT/SIGTERM). Help and version go to `out`, error messages to `err`;
/// the subcommands print their results on std::cout. Never throws.
int runCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

} // namespace seastate::app
