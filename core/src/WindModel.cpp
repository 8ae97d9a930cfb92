// The component pool of the wind model (seed paper section 3.2; see WindModel.h).
#include "Validate.h"

#include <seastate/core/Angles.h>
#include <seastate/core/ComponentSet.h>
#include <seastate/core/Diagnostics.h>
#include <seastate/core/WindModel.h>

#include <algorithm>
#include <cmath>

namespace seastate::core {

WindModel::WindModel(const SeaParams& sea, const TransitionParams& transition)
    : m_sea(sea), m_transition(transition), m_phases(sea.seed),
      m_frequencies(frequencySeed(sea.seed)) {
    detail::requirePositive("transition rate da0", transition.rate);
    detail::requireInRange("transition speedup", transition.speedup, 1e-12, 1e9, "in (0, 1e9]");
    const ComponentSet set = buildComponents(sea); // validates sea
    m_speed = sea.windSpeed;
    m_direction = wrapAngle(sea.direction);
    m_components.reserve(set.components.size());
    for (const WaveComponent& wave : set.components) {
        m_phases.next(); // keep the sources in step with the draws buildComponents made
        if (sea.frequencies == FrequencySampling::Random) {
            m_frequencies.nextUnit();
        }
        LiveComponent c;
        c.id = m_nextId++;
        c.wave = wave;
        c.target = wave.amplitude;
        c.ownedLow = -0.5 * wave.dtheta;
        c.ownedHigh = 0.5 * wave.dtheta;
        m_components.push_back(c);
    }
}

SeaParams WindModel::currentSea() const {
    SeaParams p = m_sea;
    p.windSpeed = m_speed;
    p.direction = m_direction;
    return p;
}

void WindModel::setWind(double speed, double direction) {
    setWind(speed, direction, std::abs(speed - m_speed));
}

double windInputRate(double windSpeed, double w, double k) {
    const double dragCoefficient = windSpeed < 11.0 ? 1.2e-3 : (0.49 + 0.065 * windSpeed) * 1e-3;
    const double frictionVelocity = std::sqrt(dragCoefficient) * windSpeed; // Large & Pond 1981
    const double phaseSpeed = w / k;
    const double ratio = frictionVelocity / phaseSpeed;
    return 0.04 * ratio * ratio * w; // Plant 1982
}

namespace {

/// Sets a new target and rate. A change during a transition never slows a component that keeps
/// moving the same way (a ramp right after a step would otherwise drop the step's rate).
void retarget(LiveComponent& c, double target, double rate) {
    const double a = c.wave.amplitude;
    const bool sameWay = (c.target - a) * (target - a) > 0.0;
    c.rate = sameWay ? std::max(c.rate, rate) : rate;
    c.target = target;
}

} // namespace

void WindModel::setWind(double speed, double direction, double speedChange) {
    detail::requireInRange("wind speed (m/s)", speed, 0.0, 100.0, "in [0, 100]");
    detail::requireFinite("wind direction (rad)", direction);
    detail::requireNonNegative("wind speed change (m/s)", speedChange);
    if (m_sea.spectrum == SpectrumModel::Measured) {
        m_speed = speed; // the record, not the wind, sets a measured sea
        return;
    }
    m_speed = speed;
    m_direction = wrapAngle(direction);
    const SeaParams sea = currentSea();
    const FrequencyBand band = simulatedBand(sea);
    const auto spectrum = makeSpectrum(sea.spectrumParams());
    const auto spreading = makeSpreading(sea.spreading);
    const DirectionBins bins = directionBins(*spreading, sea.directions);

    // Paper eqs. 8 and 9 with |u2 - u1|, floored at 1 m/s so a pure turn has a finite duration.
    const double approachRate = std::max(speedChange, 1.0) * m_transition.rate;
    const double decayRate = m_transition.rate;

    // Case 3 (and case 2): keep what the new wind feeds, let the rest die.
    std::vector<std::size_t> kept;
    for (std::size_t n = 0; n < m_components.size(); ++n) {
        LiveComponent& c = m_components[n];
        const double relative = wrapAngle(c.wave.theta - m_direction);
        if (band.contains(binFrequency(c.wave)) && std::abs(relative) <= 0.5 * kPi) {
            // Eq. 6 over the direction interval the component represents (its whole cell unless
            // it was created next to kept cells), midpoint rule as for a steady set.
            const double middle = 0.5 * (c.ownedLow + c.ownedHigh);
            const double weight = spreading->density(relative + middle) *
                                  (c.ownedHigh - c.ownedLow) * bins.normalisation;
            retarget(c, componentAmplitude(*spectrum, binFrequency(c.wave), c.wave.dw, weight),
                     approachRate);
            c.dying = false;
            kept.push_back(n);
        } else {
            retarget(c, 0.0, decayRate);
            c.dying = true;
        }
    }

    // Case 1, extended to directions: the parts of u2's grid that kept cells do not cover. A cell
    // whose centre is free becomes a component at its centre representing the free interval
    // around it. A free interval beside a covered centre (a turn by an angle that is not a multiple
    // of dtheta leaves one at the edge of the kept range) widens the neighbouring kept component,
    // up to one cell width, or else becomes a component at that interval's middle. So each
    // direction of u2's range is represented once, without slivers during a direction ramp.
    struct Taken {
        double low, high; ///< relative to the new cell's centre (rad)
        std::size_t index;
    };
    const double half = 0.5 * bins.dtheta;
    std::vector<Taken> taken;
    std::vector<std::size_t> widened;
    const auto widen = [&](std::size_t n, double offset, double low, double high) {
        LiveComponent& c = m_components[n];
        const double newLow = std::min(c.ownedLow, low - offset);
        const double newHigh = std::max(c.ownedHigh, high - offset);
        if (newHigh - newLow > c.wave.dtheta * (1.0 + 1e-9)) {
            return false;
        }
        c.ownedLow = newLow;
        c.ownedHigh = newHigh;
        widened.push_back(n);
        return true;
    };
    for (int i = 0; i < band.count; ++i) {
        const double w = band.centre(i);
        const double k = waveNumber(w, sea.gravity, sea.depth);
        for (int j = 0; j < sea.directions; ++j) {
            const double theta = wrapAngle(m_direction + bins.relative[j]);
            taken.clear();
            for (const std::size_t n : kept) {
                const LiveComponent& c = m_components[n];
                // Cells that only touch in frequency do not overlap (allowing for rounding of the
                // edges, 1e-9 of a bin); the table's grids nest, so others overlap fully.
                if (std::abs(w - binFrequency(c.wave)) >=
                    0.5 * (band.dw + c.wave.dw) * (1.0 - 1e-9)) {
                    continue;
                }
                const double offset = wrapAngle(c.wave.theta - theta);
                const double low = offset + c.ownedLow;
                const double high = offset + c.ownedHigh;
                if (high > -half && low < half) {
                    taken.push_back({low, high, n});
                }
            }
            std::sort(taken.begin(), taken.end(),
                      [](const Taken& x, const Taken& y) { return x.low < y.low; });
            const auto create = [&](double low, double high) {
                const double middle = 0.5 * (low + high);
                const bool centred = low <= 0.0 && high > 0.0;
                LiveComponent c;
                c.id = m_nextId++;
                c.wave.w = w;
                c.wave.wBin = w;
                c.wave.k = k;
                if (sea.frequencies == FrequencySampling::Random) {
                    c.wave.w = w + (m_frequencies.nextUnit() - 0.5) * band.dw;
                    c.wave.k = waveNumber(c.wave.w, sea.gravity, sea.depth);
                }
                c.wave.horizontalScale = orbitHorizontalScale(c.wave.k, sea.depth);
                c.wave.theta = centred ? theta : wrapAngle(theta + middle);
                c.wave.phase = m_phases.next();
                c.wave.amplitude = 0.0;
                c.wave.dw = band.dw;
                c.wave.dtheta = bins.dtheta;
                c.ownedLow = centred ? low : low - middle;
                c.ownedHigh = centred ? high : high - middle;
                const double weight = spreading->density(bins.relative[j] + middle) * (high - low) *
                                      bins.normalisation;
                c.target = componentAmplitude(*spectrum, w, band.dw, weight); // eq. 6
                c.rate = approachRate;
                m_components.push_back(c);
            };
            // Fill the free interval [low, high] between the taken ones before and after it.
            const auto fill = [&](double low, double high, const Taken* before,
                                  const Taken* after) {
                if (high - low < 1e-9 * bins.dtheta) {
                    return; // rounding at coinciding edges, not a gap
                }
                if (low <= 0.0 && high > 0.0) {
                    create(low, high);
                    return;
                }
                const auto offsetOf = [&](const Taken* t) {
                    return wrapAngle(m_components[t->index].wave.theta - theta);
                };
                if (before != nullptr && widen(before->index, offsetOf(before), low, high)) {
                    return;
                }
                if (after != nullptr && widen(after->index, offsetOf(after), low, high)) {
                    return;
                }
                create(low, high);
            };
            double from = -half;
            const Taken* previous = nullptr;
            for (const Taken& t : taken) {
                if (t.low > from) {
                    fill(from, std::min(t.low, half), previous, &t);
                }
                if (t.high > from) {
                    from = t.high;
                    previous = &t;
                }
                if (from >= half) {
                    break;
                }
            }
            if (from < half) {
                fill(from, half, previous, nullptr);
            }
        }
    }
    // Widened components carry the energy of their whole interval.
    for (const std::size_t n : widened) {
        LiveComponent& c = m_components[n];
        const double relative = wrapAngle(c.wave.theta - m_direction);
        const double middle = 0.5 * (c.ownedLow + c.ownedHigh);
        const double weight =
            spreading->density(relative + middle) * (c.ownedHigh - c.ownedLow) * bins.normalisation;
        c.target = componentAmplitude(*spectrum, binFrequency(c.wave), c.wave.dw, weight); // eq. 6
    }

    applyModeRates(speed);
}

void WindModel::applyModeRates(double speed) {
    if (m_transition.mode == TransitionMode::Relaxation) {
        // Amplitude ~ sqrt(energy): it relaxes at half the energy rate. The wind is floored at
        // 1 m/s so that a calm does not freeze the sea.
        const double wind = std::max(speed, 1.0);
        for (LiveComponent& c : m_components) {
            c.relaxationRate = m_transition.speedup * 0.5 * windInputRate(wind, c.wave.w, c.wave.k);
        }
    }
    if (m_transition.mode == TransitionMode::Synchronized) {
        // Everyone arrives when the paper's slowest component would.
        double duration = 0.0;
        for (const LiveComponent& c : m_components) {
            duration = std::max(duration, std::abs(c.target - c.wave.amplitude) / c.rate);
        }
        for (LiveComponent& c : m_components) {
            if (duration > 0.0) {
                c.rate = std::abs(c.target - c.wave.amplitude) / duration;
            }
        }
    }
}

void WindModel::step(double dt) {
    if (!(dt >= 0.0) || !std::isfinite(dt)) {
        detail::fail("time step dt (s)", "a finite number >= 0", dt);
    }
    const bool relax = m_transition.mode == TransitionMode::Relaxation;
    for (LiveComponent& c : m_components) {
        double& a = c.wave.amplitude;
        if (relax) {
            // Exact solution of da/dt = -(a - a') / tau over dt, so the step size does not matter.
            a = c.target + (a - c.target) * std::exp(-c.relaxationRate * dt);
            if (std::abs(a - c.target) <= kSettleTolerance) {
                a = c.target;
            }
            continue;
        }
        const double change = c.rate * dt;
        // Linear approach, clamped at the target: no overshoot, and never below 0 (targets >= 0).
        a = a < c.target ? std::min(a + change, c.target) : std::max(a - change, c.target);
    }
    m_components.erase(
        std::remove_if(m_components.begin(), m_components.end(),
                       [](const LiveComponent& c) { return c.dying && c.wave.amplitude <= 0.0; }),
        m_components.end());
    m_time += dt;
}

std::vector<WaveComponent> WindModel::waves() const {
    std::vector<WaveComponent> out;
    out.reserve(m_components.size());
    for (const LiveComponent& c : m_components) {
        out.push_back(c.wave);
    }
    return out;
}

WindModelDiagnostics WindModel::diagnostics() const {
    WindModelDiagnostics d;
    d.time = m_time;
    d.windSpeed = m_speed;
    d.direction = m_direction;
    d.settled = true;
    for (const LiveComponent& c : m_components) {
        d.variance += 0.5 * c.wave.amplitude * c.wave.amplitude;
        d.targetVariance += 0.5 * c.target * c.target;
        d.dyingCount += c.dying ? 1 : 0;
        d.settled = d.settled && !c.dying && c.wave.amplitude == c.target;
    }
    d.hs = significantHeight(d.variance);
    d.hsTarget = significantHeight(d.targetVariance);
    d.energy = kSeaWaterDensity * m_sea.gravity * d.variance;
    d.targetEnergy = kSeaWaterDensity * m_sea.gravity * d.targetVariance;
    d.componentCount = static_cast<int>(m_components.size());
    return d;
}

} // namespace seastate::core
