// The component pool of the wind model (seed paper section 3.2; see WindModel.h).
#include "Validate.h"

#include <seastate/core/Angles.h>
#include <seastate/core/ComponentSet.h>
#include <seastate/core/Diagnostics.h>
#include <seastate/core/WindModel.h>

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

/// What the new wind asks for: its band, spectrum, spreading, direction grid (eq. 7) and the
/// rates of eqs. 8 and 9.
struct WindTargets {
    SeaParams sea;
    FrequencyBand band;
    std::unique_ptr<Spectrum> spectrum;
    std::unique_ptr<Spreading> spreading;
    DirectionBins bins;
    double approachRate = 0.0; ///< (m/s)
    double decayRate = 0.0;    ///< (m/s)

    /// Eq. 6 for a component at (w, dw) representing the direction interval [low, high] (rad)
    /// around relative (rad, from the wind), by the midpoint rule as for a steady set.
    double amplitude(double w, double dw, double relative, double low, double high) const {
        const double middle = 0.5 * (low + high);
        const double weight =
            spreading->density(relative + middle) * (high - low) * bins.normalisation;
        return componentAmplitude(*spectrum, w, dw, weight);
    }
};

/// The kept components by direction (buckets one cell wide), each bucket sorted by frequency, so
/// that a cell of the new grid finds the kept cells that may overlap it in O(log n) instead of
/// scanning the pool: setWind is then O(n log n) in the component count, not O(n^2).
class KeptIndex {
public:
    KeptIndex(const std::vector<LiveComponent>& pool, const std::vector<std::size_t>& kept,
              double dtheta)
        : m_count(std::max(1, static_cast<int>(std::lround(kTwoPi / dtheta)))),
          m_width(kTwoPi / m_count), m_reach(2.0 * dtheta),
          m_buckets(static_cast<std::size_t>(m_count)) {
        for (const std::size_t n : kept) {
            const LiveComponent& c = pool[n];
            m_buckets[static_cast<std::size_t>(bucket(c.wave.theta))].push_back(
                {binFrequency(c.wave), n});
            m_maxDw = std::max(m_maxDw, c.wave.dw);
        }
        for (auto& entries : m_buckets) {
            std::sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) {
                return x.w < y.w || (x.w == y.w && x.index < y.index);
            });
        }
    }

    /// Indices of the kept components, in increasing order, that may overlap the cell at (w,
    /// theta) of width dw (w: bin frequencies, which random in-bin sampling leaves at the centre):
    /// a superset of those that do. An owned interval contains its component's theta and is at most
    /// a cell wide (1 + 1e-9), so an overlapping component lies within 1.5 cells of theta; two
    /// cells of reach, plus a bucket each side, leave room.
    void candidates(double w, double dw, double theta, std::vector<std::size_t>& out) const {
        out.clear();
        const int lo = static_cast<int>(std::floor((theta - m_reach + kPi) / m_width)) - 1;
        const int hi = static_cast<int>(std::floor((theta + m_reach + kPi) / m_width)) + 1;
        const int spanned = std::min(hi - lo + 1, m_count);
        const double wReach = 0.5 * (dw + m_maxDw) * (1.0 + 1e-6);
        for (int b = 0; b < spanned; ++b) {
            const auto& entries =
                m_buckets[static_cast<std::size_t>(((lo + b) % m_count + m_count) % m_count)];
            auto it = std::lower_bound(entries.begin(), entries.end(), w - wReach,
                                       [](const Entry& e, double x) { return e.w < x; });
            for (; it != entries.end() && it->w <= w + wReach; ++it) {
                out.push_back(it->index);
            }
        }
        std::sort(out.begin(), out.end());
    }

private:
    struct Entry {
        double w;
        std::size_t index;
    };
    int bucket(double angle) const {
        const int b = static_cast<int>(std::floor((wrapAngle(angle) + kPi) / m_width));
        return std::clamp(b, 0, m_count - 1);
    }
    int m_count;    ///< buckets tiling the circle
    double m_width; ///< 2 pi / m_count, about one cell (rad)
    double m_reach; ///< two cells (rad)
    std::vector<std::vector<Entry>> m_buckets;
    double m_maxDw = 0.0;
};

/// Case 1 of paper section 3.2, extended to directions: the parts of u2's grid that kept cells do
/// not cover. A cell whose centre is free becomes a component at its centre representing the
/// free interval around it. A free interval beside a covered centre (a turn by an angle that is
/// not a multiple of dtheta leaves one at the edge of the kept range) widens the neighbouring
/// kept component, up to one cell width, or else becomes a component at that interval's middle.
/// So each direction of u2's range is represented once, without slivers during a direction ramp.
class CellCover {
public:
    CellCover(std::vector<LiveComponent>& pool, const std::vector<std::size_t>& kept,
              const WindTargets& targets, PhaseSource& phases, PhaseSource& frequencies,
              std::uint64_t& nextId)
        : m_pool(pool), m_index(pool, kept, targets.bins.dtheta), m_targets(targets),
          m_phases(phases), m_frequencies(frequencies), m_nextId(nextId),
          m_half(0.5 * targets.bins.dtheta) {}

    /// Selects frequency bin i of u2's band for the following cover() calls.
    void frequency(int i) {
        m_w = m_targets.band.centre(i);
        m_k = waveNumber(m_w, m_targets.sea.gravity, m_targets.sea.depth);
    }

    /// Covers cell j of the current frequency row: direction bin j around `direction` (rad).
    void cover(int j, double direction) {
        const WindTargets& t = m_targets;
        m_j = j;
        m_theta = wrapAngle(direction + t.bins.relative[static_cast<std::size_t>(j)]);
        collectTaken();
        double from = -m_half;
        const Taken* previous = nullptr;
        for (const Taken& taken : m_taken) {
            if (taken.low > from) {
                fill(from, std::min(taken.low, m_half), previous, &taken);
            }
            if (taken.high > from) {
                from = taken.high;
                previous = &taken;
            }
            if (from >= m_half) {
                break;
            }
        }
        if (from < m_half) {
            fill(from, m_half, previous, nullptr);
        }
    }

    /// Kept components whose interval grew (possibly listed more than once).
    const std::vector<std::size_t>& widened() const { return m_widened; }

private:
    struct Taken {
        double low, high; ///< relative to the new cell's centre (rad)
        std::size_t index;
    };

    /// The kept cells overlapping the current cell, by increasing low edge.
    void collectTaken() {
        const double dw = m_targets.band.dw;
        m_index.candidates(m_w, dw, m_theta, m_candidates);
        m_taken.clear();
        for (const std::size_t n : m_candidates) {
            const LiveComponent& c = m_pool[n];
            // Cells that only touch in frequency do not overlap (allowing for rounding of the
            // edges, 1e-9 of a bin); the table's grids nest, so others overlap fully.
            if (std::abs(m_w - binFrequency(c.wave)) >= 0.5 * (dw + c.wave.dw) * (1.0 - 1e-9)) {
                continue;
            }
            const double offset = wrapAngle(c.wave.theta - m_theta);
            const double low = offset + c.ownedLow;
            const double high = offset + c.ownedHigh;
            if (high > -m_half && low < m_half) {
                m_taken.push_back({low, high, n});
            }
        }
        std::sort(m_taken.begin(), m_taken.end(),
                  [](const Taken& x, const Taken& y) { return x.low < y.low; });
    }

    /// Fills the free interval [low, high] between the taken ones before and after it.
    void fill(double low, double high, const Taken* before, const Taken* after) {
        if (high - low < 1e-9 * m_targets.bins.dtheta) {
            return; // rounding at coinciding edges, not a gap
        }
        if (low <= 0.0 && high > 0.0) {
            create(low, high);
            return;
        }
        if (before != nullptr && widen(before->index, low, high)) {
            return;
        }
        if (after != nullptr && widen(after->index, low, high)) {
            return;
        }
        create(low, high);
    }

    /// Widens kept component n to take [low, high] (relative to the current cell) if it stays
    /// within one cell width.
    bool widen(std::size_t n, double low, double high) {
        LiveComponent& c = m_pool[n];
        const double offset = wrapAngle(c.wave.theta - m_theta);
        const double newLow = std::min(c.ownedLow, low - offset);
        const double newHigh = std::max(c.ownedHigh, high - offset);
        if (newHigh - newLow > c.wave.dtheta * (1.0 + 1e-9)) {
            return false;
        }
        c.ownedLow = newLow;
        c.ownedHigh = newHigh;
        m_widened.push_back(n);
        return true;
    }

    /// A new component with a = 0 for [low, high] of the current cell, at the cell's centre when
    /// that lies inside, else at the interval's middle.
    void create(double low, double high) {
        const WindTargets& t = m_targets;
        const double middle = 0.5 * (low + high);
        const bool centred = low <= 0.0 && high > 0.0;
        LiveComponent c;
        c.id = m_nextId++;
        c.wave.w = m_w;
        c.wave.wBin = m_w;
        c.wave.k = m_k;
        if (t.sea.frequencies == FrequencySampling::Random) {
            c.wave.w = m_w + (m_frequencies.nextUnit() - 0.5) * t.band.dw;
            c.wave.k = waveNumber(c.wave.w, t.sea.gravity, t.sea.depth);
        }
        c.wave.horizontalScale = orbitHorizontalScale(c.wave.k, t.sea.depth);
        c.wave.theta = centred ? m_theta : wrapAngle(m_theta + middle);
        c.wave.phase = m_phases.next();
        c.wave.amplitude = 0.0;
        c.wave.dw = t.band.dw;
        c.wave.dtheta = t.bins.dtheta;
        c.ownedLow = centred ? low : low - middle;
        c.ownedHigh = centred ? high : high - middle;
        c.target = t.amplitude(m_w, t.band.dw, t.bins.relative[static_cast<std::size_t>(m_j)], low,
                               high); // eq. 6
        c.rate = t.approachRate;
        m_pool.push_back(c);
    }

    std::vector<LiveComponent>& m_pool; ///< grows; kept indices stay valid
    KeptIndex m_index;
    const WindTargets& m_targets;
    PhaseSource& m_phases;
    PhaseSource& m_frequencies;
    std::uint64_t& m_nextId;
    double m_half;
    std::vector<std::size_t> m_candidates;
    std::vector<Taken> m_taken;
    std::vector<std::size_t> m_widened;
    double m_w = 0.0;
    double m_k = 0.0;
    double m_theta = 0.0;
    int m_j = 0;
};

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

} // namespace

void WindModel::setWind(double speed, double direction, double speedChange) {
    detail::requireIn("wind speed (m/s)", speed, limits::kWindSpeed);
    detail::requireFinite("wind direction (rad)", direction);
    detail::requireNonNegative("wind speed change (m/s)", speedChange);
    if (m_sea.spectrum == SpectrumModel::Measured) {
        m_speed = speed; // the record, not the wind, sets a measured sea
        return;
    }
    m_speed = speed;
    m_direction = wrapAngle(direction);
    WindTargets t;
    t.sea = currentSea();
    t.band = simulatedBand(t.sea);
    t.spectrum = makeSpectrum(t.sea.spectrumParams());
    t.spreading = makeSpreading(t.sea.spreading);
    t.bins = directionBins(*t.spreading, t.sea.directions);
    // Paper eqs. 8 and 9 with |u2 - u1|, floored at 1 m/s so a pure turn has a finite duration.
    t.approachRate = std::max(speedChange, 1.0) * m_transition.rate;
    t.decayRate = m_transition.rate;

    const std::vector<std::size_t> kept = retargetExisting(m_components, m_direction, t);
    CellCover cover(m_components, kept, t, m_phases, m_frequencies, m_nextId);
    for (int i = 0; i < t.band.count; ++i) {
        cover.frequency(i);
        for (int j = 0; j < t.sea.directions; ++j) {
            cover.cover(j, m_direction);
        }
    }
    // Widened components carry the energy of their whole interval.
    for (const std::size_t n : cover.widened()) {
        LiveComponent& c = m_components[n];
        c.target = t.amplitude(binFrequency(c.wave), c.wave.dw,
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
