// The wind model's pool following measured records (see WindModel::setRecord).
#include <seastate/core/common/Angles.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/wind/WindModel.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seastate::core {

void WindModel::setRecord(std::shared_ptr<const MeasuredSpectrum> record) {
    if (m_sea.spectrum != SpectrumModel::Measured) {
        throw std::invalid_argument("setRecord needs a measured sea");
    }
    if (!record) {
        throw std::invalid_argument("setRecord needs a record");
    }
    SeaParams sea = m_sea;
    sea.measured = record;
    const ComponentSet target = buildComponents(sea); // validates the record
    m_sea.measured = std::move(record);

    // Records carry no wind speed: |u2 - u1| is the 1 m/s floor of the wind model's rates.
    const double rate = m_transition.rate;
    const auto retarget = [rate](LiveComponent& c, double a) {
        // As for a wind change: never slow a component that keeps moving the same way.
        const double now = c.wave.amplitude;
        const bool sameWay = (c.target - now) * (a - now) > 0.0;
        c.rate = sameWay ? std::max(c.rate, rate) : rate;
        c.target = a;
    };
    const auto sameCell = [](const WaveComponent& a, const WaveComponent& b) {
        const double wa = binFrequency(a);
        const double wb = binFrequency(b);
        return std::abs(wa - wb) <= 1e-9 * wb && std::abs(wrapAngle(a.theta - b.theta)) <= 1e-9;
    };
    std::vector<bool> matched(target.components.size(), false);
    for (LiveComponent& c : m_components) {
        bool found = false;
        for (std::size_t n = 0; n < target.components.size() && !found; ++n) {
            if (!matched[n] && sameCell(c.wave, target.components[n])) {
                matched[n] = true;
                found = true;
                retarget(c, target.components[n].amplitude);
                c.wave.dw = target.components[n].dw; // the same frequency may sit in a wider bin
                c.dying = false;
            }
        }
        if (!found) {
            retarget(c, 0.0);
            c.dying = true;
        }
    }
    for (std::size_t n = 0; n < target.components.size(); ++n) {
        if (matched[n]) {
            continue;
        }
        LiveComponent c;
        c.id = m_nextId++;
        c.wave = target.components[n];
        c.wave.amplitude = 0.0;
        c.target = target.components[n].amplitude;
        c.rate = rate;
        c.ownedLow = -0.5 * c.wave.dtheta;
        c.ownedHigh = 0.5 * c.wave.dtheta;
        m_components.push_back(c);
    }
    applyModeRates(m_speed);
}

} // namespace seastate::core
