// The states of live components.
#include <seastate/vis/charts/ComponentStates.h>

#include <algorithm>
#include <cmath>

namespace seastate::vis {

ComponentState classifyComponent(double amplitude, double target, double tolerance) {
    if (target <= 0.0) {
        return amplitude > 0.0 ? ComponentState::Dying : ComponentState::Steady;
    }
    if (std::abs(amplitude - target) <= tolerance) {
        return ComponentState::Steady;
    }
    return amplitude < target ? ComponentState::Growing : ComponentState::Approaching;
}

ComponentState componentState(double amplitude, double target) {
    return classifyComponent(amplitude, target, std::max(1e-6, 0.01 * target));
}

} // namespace seastate::vis
