// What a session has recorded on its way to the time shown: the Hs history, the wave gauges'
// samples, and the spectrum curves and cells of the current sea. Every sample is taken on a fixed
// grid of simulated time from the session's state there, so the record at time t is a function of
// the session (scenario and edits) and its gauges: seeking back (SeaSession::replay) and forth
// gives the record a straight run gives.
#pragma once

#include <seastate/core/records/GaugeRecords.h>
#include <seastate/core/session/SeaSession.h>
#include <seastate/core/spectra/EffectiveSpectrum.h>

#include <deque>
#include <vector>

namespace seastate::core {

/// One sample of the Hs history.
struct HsSample {
    double t = 0.0;        ///< (s), a multiple of SessionRecord::kHistoryInterval
    double hs = 0.0;       ///< Hs of the live components (m)
    double hsTarget = 0.0; ///< Hs of their targets (m)
    /// The wind speed (m/s) of the last settled sea at or before t, the wind a scheduled change
    /// comes from; < 0 before the sea first settled.
    double settledWind = -1.0;
};

/// The spectrum chart's data of the current sea: S(w) of the current wind (and, while a change
/// runs, of the wind it comes from) sampled on w, and the live components' effective spectrum.
struct SpectrumCurves {
    std::vector<double>
        w; ///< (rad/s), evenly up to 1.15 times the band's top or the live components' highest cell
    std::vector<double> target;   ///< S(w) of the current wind (m^2 s/rad)
    std::vector<double> previous; ///< S(w) of the wind the change comes from; empty when settled
    std::vector<EffectiveSpectrumPoint> live; ///< effectiveSpectrum of the live components
    double bandMin = 0.0;                     ///< (rad/s)
    double bandMax = 0.0;                     ///< (rad/s)
    double peak = 0.0;                        ///< peak frequency (rad/s); 0 for a calm sea
    double tp = 0.0;                          ///< peak period (s); 0 for a calm sea
    double hs = 0.0;                          ///< Hs of the live components (m)
    double hsTarget = 0.0;                    ///< Hs of their targets (m)
};

/// The record of one session. It steps the session it is given (advance, seek) and samples it on
/// the way; it must be given the same session each time. Not thread-safe.
class SessionRecord {
public:
    /// Interval of the Hs history (s of simulated time).
    static constexpr double kHistoryInterval = 0.25;
    /// Longest Hs history kept (s); the gauges keep GaugeRecords::kMaxSeconds.
    static constexpr double kMaxSeconds = GaugeRecords::kMaxSeconds;
    /// Samples of the spectrum curves.
    static constexpr int kCurveSamples = 200;

    /// A record of `session` from its time on (its first sample there when on the grid).
    explicit SessionRecord(const SeaSession& session);

    /// Advances `session` to t (s, >= session.time(); throws std::invalid_argument otherwise as
    /// SeaSession::advanceTo), stepping it to every sample time on the way.
    void advance(SeaSession& session, double t);
    /// Shows time t (s), finite and >= 0: forward as advance; back by replacing `session` with its
    /// replay (SeaSession::replay) advanced to t and dropping the samples later than t.
    /// Throws std::invalid_argument for a bad t.
    void seek(SeaSession& session, double t);
    /// Starts again for a new session (at its time): every sample goes, the gauges stay.
    void restart(const SeaSession& session);

    /// Adds a wave gauge at (x, z) (m): it records from the record's time on (from the sample at
    /// that time when it is on the grid). Throws std::invalid_argument (GaugeRecords::add).
    std::size_t addGauge(const SeaSession& session, double x, double z);
    void removeGauge(std::size_t i) { m_gauges.remove(i); }
    const GaugeRecords& gauges() const { return m_gauges; }

    /// The Hs history, oldest first, at most kMaxSeconds long.
    const std::deque<HsSample>& history() const { return m_history; }
    /// The simulated time (s) up to which every sample has been taken.
    double time() const { return m_time; }

    /// The spectrum chart's data of `session` now: the change comes from the wind at the first
    /// edit of the latest run of edits, else from the last settled wind of the history.
    SpectrumCurves spectrum(const SeaSession& session) const;

private:
    void sampleAt(const SeaSession& session, double t, bool history, bool gauges);
    void truncateAfter(double t);
    double nextHistoryTime() const;
    double nextGaugeTime() const;

    std::deque<HsSample> m_history;
    GaugeRecords m_gauges;
    double m_time = 0.0;
    long long m_nextHistory = 0; ///< index n of the next history sample, at n kHistoryInterval
    long long m_nextGauge = 0;   ///< index n of the next gauge sample, at n GaugeRecords::kInterval
};

} // namespace seastate::core
