// A scenario's session at a time given on the command line (ScenarioAt.h).
#include <seastate/app/cli/ScenarioAt.h>
#include <seastate/app/cli/TextOutput.h>
#include <seastate/app/cli/UsageError.h>
#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/Limits.h>

#include <cmath>

namespace seastate::app {

std::unique_ptr<core::SeaSession> scenarioSessionAt(const std::string& path, double at, double dt) {
    const core::Scenario scenario = loadScenarioFile(path);
    if (!std::isfinite(at) || at < 0.0 || at > 1e7) {
        throw UsageError("--at must be a time in [0, 1e7] s (got " + formatNumber(at) + ")");
    }
    if (!core::limits::kSessionStep.contains(dt)) {
        throw UsageError("--dt must be a time step in " +
                         core::limits::toString(core::limits::kSessionStep) + " s (got " +
                         formatNumber(dt) + ")");
    }
    if (at / dt > 1e8) {
        throw UsageError("--at / --dt gives more than 1e8 steps; raise --dt");
    }
    core::SessionParams params;
    params.maxStep = dt;
    auto session = std::make_unique<core::SeaSession>(scenario, params);
    session->advanceTo(at);
    return session;
}

} // namespace seastate::app
