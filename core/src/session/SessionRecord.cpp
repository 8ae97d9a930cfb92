// The record of a session: samples on fixed grids of simulated time, kept through seeks.
#include <seastate/core/common/Limits.h>
#include <seastate/core/session/SessionRecord.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/core/spectra/Spectrum.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace seastate::core {
namespace {

/// The index n of the first sample time n h at or after t (s); the factor keeps a time on the
/// grid from losing its sample to rounding (as GaugeRecords::firstSampleAt).
long long firstAtOrAfter(double t, double h) {
    return static_cast<long long>(std::ceil(t / h * (1.0 - 1.0e-12)));
}

/// The index of the first sample time later than t (s): one past t's own sample when t is on the
/// grid.
long long firstAfter(double t, double h) {
    const long long n = firstAtOrAfter(t, h);
    return static_cast<double>(n) * h <= t ? n + 1 : n;
}

} // namespace

SessionRecord::SessionRecord(const SeaSession& session)
    : m_time(session.time()), m_nextHistory(firstAtOrAfter(m_time, kHistoryInterval)),
      m_nextGauge(firstAtOrAfter(m_time, GaugeRecords::kInterval)) {
    sampleAt(session, m_time, nextHistoryTime() <= m_time, false);
}

double SessionRecord::nextHistoryTime() const {
    return static_cast<double>(m_nextHistory) * kHistoryInterval;
}

double SessionRecord::nextGaugeTime() const {
    return m_gauges.empty() ? std::numeric_limits<double>::infinity()
                            : GaugeRecords::sampleTime(m_nextGauge);
}

void SessionRecord::sampleAt(const SeaSession& session, double t, bool history, bool gauges) {
    if (history) {
        const WindModelDiagnostics d = session.diagnostics();
        const double before = m_history.empty() ? -1.0 : m_history.back().settledWind;
        m_history.push_back({t, d.hs, d.hsTarget, d.settled ? d.windSpeed : before});
        while (m_history.front().t < t - kMaxSeconds) {
            m_history.pop_front();
        }
        ++m_nextHistory;
    }
    if (gauges) {
        m_gauges.sample(session.waves(), t, session.evaluatorParams().choppiness);
        ++m_nextGauge;
    }
}

void SessionRecord::advance(SeaSession& session, double t) {
    if (!(t >= session.time())) {
        session.advanceTo(t); // throws, naming the time
    }
    // The session's state at a time does not depend on the times it was advanced to, so each
    // sample is that of a session stepped straight to its time.
    for (double next = std::min(nextHistoryTime(), nextGaugeTime()); next <= t;
         next = std::min(nextHistoryTime(), nextGaugeTime())) {
        if (next > session.time()) {
            session.advanceTo(next);
        }
        sampleAt(session, next, nextHistoryTime() <= next, nextGaugeTime() <= next);
    }
    session.advanceTo(t);
    m_time = t;
}

void SessionRecord::seek(SeaSession& session, double t) {
    if (!std::isfinite(t) || !limits::kWindTime.contains(t)) {
        throw std::invalid_argument("a time to show must be in " +
                                    limits::toString(limits::kWindTime) + " s (got " +
                                    std::to_string(t) + ")");
    }
    if (t < session.time()) {
        session = session.replay();
        truncateAfter(t); // every sample up to t was taken on the way out
    }
    advance(session, t);
}

void SessionRecord::truncateAfter(double t) {
    while (!m_history.empty() && m_history.back().t > t) {
        m_history.pop_back();
    }
    m_gauges.truncateAfter(t);
    m_time = t;
    m_nextHistory = firstAfter(t, kHistoryInterval);
    m_nextGauge = firstAfter(t, GaugeRecords::kInterval);
}

void SessionRecord::restart(const SeaSession& session) {
    m_history.clear();
    m_gauges.clearRecords();
    m_time = session.time();
    m_nextHistory = firstAtOrAfter(m_time, kHistoryInterval);
    m_nextGauge = firstAtOrAfter(m_time, GaugeRecords::kInterval);
    sampleAt(session, m_time, nextHistoryTime() <= m_time, false);
}

std::size_t SessionRecord::addGauge(const SeaSession& session, double x, double z) {
    const std::size_t index = m_gauges.add(x, z);
    const long long n = firstAtOrAfter(m_time, GaugeRecords::kInterval);
    m_nextGauge = n;
    if (GaugeRecords::sampleTime(n) <= m_time) {
        sampleAt(session, m_time, false, true); // the gauges sampled there already are skipped
    }
    return index;
}

SpectrumCurves SessionRecord::spectrum(const SeaSession& session) const {
    const SeaParams sea = session.model().currentSea();
    const FrequencyBand& band = session.band();
    const WindModelDiagnostics live = session.diagnostics();
    // The wind the change came from: before a run of edits, the wind at its first edit (not
    // that of the run's latest edit); before a scheduled change, the last settled wind.
    const WindModel* runStart = session.runStart();
    const double settled = m_history.empty() ? -1.0 : m_history.back().settledWind;
    const double fromSpeed = runStart != nullptr ? runStart->windSpeed() : settled;
    SpectrumCurves curves;
    curves.live = effectiveSpectrum(session.waves());
    // The axis reaches the band's top and the highest cell the live components still hold (the
    // dying ones of the wind a change comes from), not the whole band of that wind: a calm's band
    // to 7 rad/s would otherwise squeeze a gale's spectrum into a fifth of the chart long after
    // its components have gone.
    double wTop = band.wMax;
    if (!curves.live.empty()) {
        wTop = std::max(wTop, curves.live.back().w + 0.5 * curves.live.back().dw);
    }
    std::unique_ptr<Spectrum> previous;
    if (fromSpeed >= 0.0 && fromSpeed != sea.windSpeed && !live.settled) {
        SeaParams old = sea; // the previous wind's curve only while a change runs
        old.windSpeed = fromSpeed;
        previous = makeSpectrum(old.spectrumParams());
    }
    wTop *= 1.15;
    for (int i = 0; i < kCurveSamples; ++i) {
        const double w = wTop * (i + 1) / kCurveSamples;
        curves.w.push_back(w);
        curves.target.push_back(session.spectrum().density(w));
        if (previous) {
            curves.previous.push_back(previous->density(w));
        }
    }
    curves.bandMin = band.wMin;
    curves.bandMax = band.wMax;
    const SeaDiagnostics d = session.seaDiagnostics();
    curves.peak = d.tp > 0.0 ? d.peakFrequency : 0.0;
    curves.tp = d.tp;
    curves.hs = live.hs;
    curves.hsTarget = live.hsTarget;
    return curves;
}

} // namespace seastate::core
