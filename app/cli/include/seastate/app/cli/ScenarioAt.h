// A scenario's session at a time given on the command line (`--scenario FILE --at T --dt DT` of
// `summary` and `components`).
#pragma once

#include <seastate/core/session/SeaSession.h>

#include <memory>
#include <string>

namespace seastate::app {

/// The session of the scenario file `path` stepped to `at` (s, in [0, 1e7]) with steps of at
/// most `dt` (s, core::limits::kSessionStep). Throws UsageError naming --at or --dt, and what
/// loadScenarioFile() throws.
std::unique_ptr<core::SeaSession> scenarioSessionAt(const std::string& path, double at, double dt);

} // namespace seastate::app
