// The component pool of the wind model (seed paper section 3.2; see WindModel.h).
#include "common/Validate.h"
#include "wind/CellCover.h"

#include <seastate/core/common/Angles.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/core/wind/WindModel.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace seastate::core {

WindModel::WindModel(const SeaParams& sea, const TransitionParams& transition)
    : m_sea(sea), m_transition(transition), m_phases(sea.seed),
      m_frequencies(frequencySeed(sea.seed)) {
    detail::requirePositive("transition rate da0", transition.rate);
    detail::requireIn("transition speedup", transition.speedup, limits::kTransitionSpeedup);
    const ComponentSet set = buildComponents(sea); // validates sea
    m_speed = sea.windSpeed;
    m_direction = wrapAngle(sea.direction);
    m_components.reserve(set.components.size());
    for (const WaveComponent& wave : set.components) {
        m_phases.next(); // keep the sources in step with the draws buildComponents made
        if (sea.frequencies != FrequencySampling::Centre) {
            m_frequencies.nextUnit(); // one draw per component, random and periodic alike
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

using detail::CellCover;
using detail::WindTargets;

/// Sets a new target and rate. A change during a transition never slows a component that keeps
/// moving the same way (a ramp right after a step would otherwise drop the step's rate).
void retarget(LiveComponent& c, double target, double rate) {
    const double a = c.wave.amplitude;
    const bool sameWay = (c.target - a) * (target - a) > 0.0;
    c.rate = sameWay ? std::max(c.rate, rate) : rate;
    c.target = target;
}

/// Case 3 (and case 2) of paper section 3.2: keeps what the new wind (direction (rad)) feeds,
/// with the target of eq. 6, and lets the rest die. Returns the kept indices, increasing.
std::vector<std::size_t> retargetExisting(std::vector<LiveComponent>& pool, double direction,
                                          const WindTargets& t) {
    std::vector<std::size_t> kept;
    for (std::size_t n = 0; n < pool.size(); ++n) {
        LiveComponent& c = pool[n];
        const double relative = wrapAngle(c.wave.theta - direction);
        const double w = binFrequency(c.wave);
        if (t.band.contains(w) && std::abs(relative) <= 0.5 * kPi) {
            // Eq. 6 over the direction interval the component represents (its whole cell unless
            // it was created next to kept cells).
            retarget(c, t.amplitude(w, c.wave.dw, relative, c.ownedLow, c.ownedHigh),
                     t.approachRate);
            c.dying = false;
            kept.push_back(n);
        } else {
            retarget(c, 0.0, t.decayRate);
            c.dying = true;
        }
    }
    return kept;
}

/// The rates of the relaxation and synchronized modes (the paper's are set per component).
void setModeRates(std::vector<LiveComponent>& pool, const TransitionParams& transition,
                  double speed) {
    if (transition.mode == TransitionMode::Relaxation) {
        // Amplitude ~ sqrt(energy): it relaxes at half the energy rate. The wind is floored at
        // 1 m/s so that a calm does not freeze the sea.
        const double wind = std::max(speed, 1.0);
        for (LiveComponent& c : pool) {
            c.relaxationRate = transition.speedup * 0.5 * windInputRate(wind, c.wave.w, c.wave.k);
        }
    }
    if (transition.mode == TransitionMode::Synchronized) {
        // Everyone arrives when the paper's slowest component would.
        double duration = 0.0;
        for (const LiveComponent& c : pool) {
            duration = std::max(duration, std::abs(c.target - c.wave.amplitude) / c.rate);
        }
        for (LiveComponent& c : pool) {
            if (duration > 0.0) {
                c.rate = std::abs(c.target - c.wave.amplitude) / duration;
            }
        }
    }
}

/// What a wind change to `sea`'s wind asks for. speedChange (m/s) is |u2 - u1|.
WindTargets windTargets(const SeaParams& sea, const TransitionParams& transition,
                        double speedChange) {
    WindTargets t;
    t.sea = sea;
    t.band = simulatedBand(t.sea);
    t.spectrum = makeSpectrum(t.sea.spectrumParams());
    t.spreading = makeSpreading(t.sea.spreading);
    t.bins = directionBins(*t.spreading, t.sea.directions);
    // Paper eqs. 8 and 9 with |u2 - u1|, floored at 1 m/s so a pure turn has a finite duration.
    t.approachRate = std::max(speedChange, 1.0) * transition.rate;
    t.decayRate = transition.rate;
    return t;
}

/// Covers every cell of u2's grid (table band x eq. 7 directions around `direction` (rad)).
void coverGrid(CellCover& cover, const WindTargets& t, double direction) {
    for (int i = 0; i < t.band.count; ++i) {
        cover.frequency(i);
        for (int j = 0; j < t.sea.directions; ++j) {
            cover.cover(j, direction);
        }
    }
}

} // namespace

void WindModel::setWind(double speed, double direction, double speedChange) {
    detail::requireIn("wind speed (m/s)", speed, limits::kWindSpeed);
    detail::requireFinite("wind direction (rad)", direction);
    detail::requireNonNegative("wind speed change (m/s)", speedChange);
    m_speed = speed;
    if (m_sea.spectrum == SpectrumModel::Measured) {
        return; // the record, not the wind, sets a measured sea
    }
    m_direction = wrapAngle(direction);
    const WindTargets targets = windTargets(currentSea(), m_transition, speedChange);
    const std::vector<std::size_t> kept = retargetExisting(m_components, m_direction, targets);
    CellCover cover(m_components, kept, targets, m_phases, m_frequencies, m_nextId);
    coverGrid(cover, targets, m_direction);
    // Widened components carry the energy of their whole interval.
    for (const std::size_t n : cover.widened()) {
        LiveComponent& c = m_components[n];
        c.target = targets.amplitude(binFrequency(c.wave), c.wave.dw,
                                     wrapAngle(c.wave.theta - m_direction), c.ownedLow,
                                     c.ownedHigh); // eq. 6
    }
    applyModeRates(speed);
}

void WindModel::applyModeRates(double speed) {
    setModeRates(m_components, m_transition, speed);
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
