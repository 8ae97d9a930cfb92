// The cells a wind change creates or widens (seed paper section 3.2, case 1, extended to
// direction changes; see WindModel.h and docs/wind-model.md): what the new wind asks for, an
// index of the kept components, and the cover of the new wind's grid. Internal to WindModel.cpp.
#pragma once

#include <seastate/core/common/Angles.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Dispersion.h>
#include <seastate/core/spectra/Spectrum.h>
#include <seastate/core/spectra/Spreading.h>
#include <seastate/core/wind/WindModel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace seastate::core::detail {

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
        } else if (t.sea.frequencies == FrequencySampling::Periodic) {
            // A multiple of 2 pi / T inside the bin, drawn alone: a component created by a wind
            // change may share its multiple with another (docs/interop.md says what then).
            c.wave.w = periodicFrequencies(m_w - 0.5 * t.band.dw, m_w + 0.5 * t.band.dw, 1,
                                           t.sea.repeatPeriod, m_frequencies)
                           .front();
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

} // namespace seastate::core::detail
