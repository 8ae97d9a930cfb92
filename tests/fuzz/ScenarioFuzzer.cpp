// libFuzzer target for the scenario reader: any text either parses to a scenario that validates,
// is within the resource caps or is refused by them, and writes back to JSON that reads back to
// the same JSON; or it is refused with a ScenarioError. Any other exception, crash or sanitizer
// report is a failure.
#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/ResourceEstimate.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace seastate;
    const std::string text(reinterpret_cast<const char*>(data), size);
    core::Scenario scenario;
    try {
        scenario = app::parseScenarioText(text, "fuzz.json");
    } catch (const app::ScenarioError&) {
        return 0; // refused with a message: the expected outcome for most inputs
    }
    try {
        core::checkResourceLimits(core::estimateResources(scenario));
    } catch (const core::ResourceLimitError&) {
        // refused up front: fine
    }
    const std::string json = app::scenarioToJson(scenario);
    const std::string again = app::scenarioToJson(app::parseScenarioText(json, "round-trip.json"));
    if (json != again) {
        std::abort(); // the written form does not read back to itself
    }
    return 0;
}
