// The small sea the replay tests watch: a 16-cell, 2-level grid and an 8 m/s wind that ramps to
// 11 m/s, turning 0.3 degrees, by 0.7 s; small enough to export and replay in a test.
#pragma once

#include <seastate/core/session/Scenario.h>

namespace seastate::test {

inline core::Scenario replayScenario() {
    core::Scenario scenario;
    scenario.grid.cells = 16;
    scenario.grid.levels = 2;
    scenario.wind = {{0.0, 8.0, 0.0, core::WindChange::Step},
                     {0.7, 11.0, 0.3, core::WindChange::Ramp}};
    return scenario;
}

} // namespace seastate::test
