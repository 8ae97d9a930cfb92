// Scenario files (JSON, DESIGN.md section 6): reading them into core::Scenario with errors that
// name the file and the key path, and writing a scenario back as JSON.
#pragma once

#include <seastate/core/session/Scenario.h>

#include <stdexcept>
#include <string>

namespace seastate::app {

using Scenario = core::Scenario;

/// A scenario file that cannot be used. what() reads
/// "FILE: KEY.PATH: expected WHAT, found WHAT" (the key path is left out for file-level errors;
/// FILE is core::quotePath(source)).
class ScenarioError : public std::runtime_error {
public:
    ScenarioError(const std::string& source, const std::string& keyPath,
                  const std::string& message);
    /// The file name (or the source name given to parseScenarioText).
    const std::string& source() const { return m_source; }
    /// The key path of the offending value, e.g. "wind[2].speed"; empty for the whole document.
    const std::string& keyPath() const { return m_keyPath; }

private:
    std::string m_source;
    std::string m_keyPath;
};

/// Reads and checks a scenario file. Throws ScenarioError when the file is missing, unreadable,
/// not a regular file (a directory, FIFO or device is refused at once, without blocking), larger
/// than 16 MiB, not UTF-8 text, not JSON, shaped beyond the caps of docs/limits.md (nesting,
/// array entries, keys per object, values), or when a value is unknown, of the wrong type or out
/// of range (the message names the key path).
Scenario loadScenarioFile(const std::string& path);

/// Parses scenario JSON text, in time linear in its length; sourceName is used in error
/// messages. Throws ScenarioError.
Scenario parseScenarioText(const std::string& text, const std::string& sourceName);

/// A scenario of the measured spectrum in `file` (an NDBC buoy file or a CSV table, see
/// measured/MeasuredFiles.h) at one of its records ("YYYY-MM-DD hh:mm"; empty: the file's first),
/// every other setting at its default: what opening a buoy file means. Throws ScenarioError
/// naming the file (and line), exactly as for a scenario file naming that source.
Scenario measuredScenario(const std::string& file, const std::string& record);

/// The scenario as JSON text (2-space indented, every key written) that parseScenarioText reads
/// back to an equal scenario. Throws std::invalid_argument when the scenario does not validate.
std::string scenarioToJson(const core::Scenario& scenario);

} // namespace seastate::app
