// The small sea the simulation controller's and the analysis tools' tests watch: the replay
// tests' 16-cell, 2-level grid under an 8 m/s wind that ramps to 12 m/s, turning 0.4 degrees,
// from 0 to 0.8 s.
#pragma once

#include "ReplayScenario.h"

#include <seastate/core/session/Scenario.h>

namespace seastate::test {

inline core::Scenario smallScenario() {
    core::Scenario scenario = replayScenario();
    scenario.wind = {{0.0, 8.0, 0.0, core::WindChange::Step},
                     {0.8, 12.0, 0.4, core::WindChange::Ramp}};
    return scenario;
}

} // namespace seastate::test
