// The GUI's per-frame simulation: Qt timing of the session, the surface poly data and chart data.
#include "SimulationController.h"

#include "CameraMath.h"
#include "measured/RecordSummary.h"
#include "run/SeaRun.h"

#include <seastate/core/Angles.h>
#include <seastate/core/Diagnostics.h>
#include <seastate/core/Limits.h>
#include <seastate/core/MeasuredSpectrum.h>
#include <seastate/core/SeaStateTable.h>
#include <seastate/core/Spectrum.h>
#include <seastate/vis/FrameInfo.h>
#include <seastate/vis/SurfaceArrays.h>
#include <seastate/vis/SurfacePolyData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

namespace seastate::app {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Samples of the spectrum curves.
constexpr int kCurveSamples = 200;
// Interval between Hs history samples (s of simulated time).
constexpr double kHistoryInterval = 0.25;

core::FrequencyBand bandOf(const core::SeaParams& sea) {
    return core::simulatedBand(sea);
}

} // namespace

SimulationController::SimulationController(const core::Scenario& scenario) {
    start(scenario);
}

SimulationController::~SimulationController() = default;

void SimulationController::start(const core::Scenario& scenario) {
    core::SessionParams params;            // steps of kDefaultSessionStep, the default edit window
    params.horizonLevels = kHorizonLevels; // the sea on to the horizon
    if (m_session) {
        params.evaluator = m_session->evaluatorParams(); // choppiness and threads stay
    }
    auto session = std::make_unique<core::SeaSession>(scenario, params); // validates
    auto surface = std::make_unique<vis::SurfacePolyData>(m_surfaceArrays);
    surface->setGrid(session->grid());
    // Everything that can throw is built; from here on nothing does.
    m_session = std::move(session);
    m_surface = std::move(surface);
    m_surfaceGrid = m_session->gridGeneration();
    m_fromSpeed = -1.0;
    m_latestTime = 0.0;
    m_gauges.clearRecords();
    m_historyT.clear();
    m_historyHs.clear();
    m_historyTarget.clear();
    refreshSpectrumCurves();
    recordHistory();
    updateSurface();
}

void SimulationController::load(const core::Scenario& scenario) {
    start(scenario); // strong guarantee: the session is built before anything changes
}

void SimulationController::reset() {
    start(m_session->scenario());
}

void SimulationController::advance(double wallDt) {
    const auto begin = Clock::now();
    if (!m_paused && wallDt > 0.0) {
        // A stalled frame (window moved, debugger) must not jump the sea by seconds.
        stepTo(m_session->time() + std::min(wallDt, 0.25) * m_timeScale);
        followSession();
        recordHistory();
    }
    m_timings.simulation = msSince(begin);
}

void SimulationController::seek(double t) {
    if (!std::isfinite(t) || t < 0.0 || t > core::limits::kWindTime.hi) {
        throw std::invalid_argument("a time to show must be in " +
                                    core::limits::toString(core::limits::kWindTime) + " s (got " +
                                    std::to_string(t) + ")");
    }
    if (t < m_session->time()) {
        auto replayed = std::make_unique<core::SeaSession>(m_session->replay());
        if (m_session->viewpointSetByUser()) {
            replayed->setViewpoint(viewX(), viewZ());
        }
        m_session = std::move(replayed);
        m_historyT.clear();
        m_historyHs.clear();
        m_historyTarget.clear();
        m_gauges.truncateAfter(t);
        m_session->advanceTo(std::max(0.0, t - kHistorySeconds));
    }
    advanceRecording(t);
    followSession();
}

void SimulationController::advanceRecording(double t) {
    recordHistory();
    while (m_session->time() < t) {
        stepTo(std::min(t, m_session->time() + kHistoryInterval));
        recordHistory();
    }
}

void SimulationController::stepTo(double t) {
    if (!m_gauges.empty()) {
        // The session's state at a time does not depend on the times it is advanced to, so the
        // samples are those of a session stepped straight to each sample time.
        for (long long n = GaugeRecords::firstSampleAt(m_session->time());
             GaugeRecords::sampleTime(n) <= t; ++n) {
            if (GaugeRecords::sampleTime(n) < m_session->time()) {
                continue; // a hair behind (firstSampleAt's rounding): taken by the last step
            }
            m_session->advanceTo(GaugeRecords::sampleTime(n));
            m_gauges.sample(m_session->waves(), m_session->time(), choppiness());
        }
    }
    m_session->advanceTo(t);
}

std::size_t SimulationController::addGauge(double x, double z) {
    const std::size_t index = m_gauges.add(x, z);
    if (GaugeRecords::sampleTime(GaugeRecords::firstSampleAt(time())) == time()) {
        m_gauges.sample(m_session->waves(), time(), choppiness());
    }
    return index;
}

void SimulationController::dropEditsAfterNow() {
    const std::vector<core::WindEdit>& edits = m_session->edits();
    const double now = m_session->time();
    if (edits.empty() || edits.back().time <= now) {
        return;
    }
    std::vector<core::WindEdit> kept;
    std::copy_if(edits.begin(), edits.end(), std::back_inserter(kept),
                 [now](const core::WindEdit& edit) { return edit.time <= now; });
    auto session =
        std::make_unique<core::SeaSession>(m_session->scenario(), m_session->params(), kept);
    if (m_session->viewpointSetByUser()) {
        session->setViewpoint(viewX(), viewZ());
    }
    session->advanceTo(now);
    m_session = std::move(session);
    m_latestTime = now; // the later part of the timeline is gone
}

void SimulationController::followSession() {
    if (m_session->gridGeneration() != m_surfaceGrid) {
        m_surface->setGrid(m_session->grid());
        m_surfaceGrid = m_session->gridGeneration();
    }
    const core::WindModel& model = m_session->model();
    if (model.windSpeed() != m_curveSpeed || model.direction() != m_curveDirection ||
        model.currentSea().measured.get() != m_curveRecord) {
        refreshSpectrumCurves();
    }
}

void SimulationController::updateSurface() {
    const auto begin = Clock::now();
    followSession();
    m_session->evaluate(m_surface->evaluatorFields(), m_surface->output());
    const double evaluated = msSince(begin);
    const auto update = Clock::now();
    m_surface->update(
        describeFrame(m_session->diagnostics(), m_session->time(), m_session->scenario().sea.seed));
    m_timings.simulation += evaluated;
    m_timings.vtkUpdate = msSince(update);
}

void SimulationController::setWind(double speed, double direction) {
    dropEditsAfterNow();
    m_session->setWind(std::clamp(speed, core::limits::kWindSpeed.lo, core::limits::kWindSpeed.hi),
                       core::wrapAngle(direction));
    followSession();
}

void SimulationController::moveViewpoint(double dx, double dz) {
    setViewpoint(viewX() + dx, viewZ() + dz);
}

void SimulationController::setViewpoint(double x, double z) {
    if (x == viewX() && z == viewZ()) {
        return;
    }
    m_session->setViewpoint(x, z); // validates
    followSession();
}

void SimulationController::setChoppiness(double lambda) {
    core::EvaluatorParams params = m_session->evaluatorParams();
    params.choppiness = lambda;
    m_session->setEvaluator(params); // validates lambda
}

void SimulationController::setSurfaceArrays(unsigned arrays) {
    if (arrays == m_surfaceArrays) {
        return;
    }
    auto surface = std::make_unique<vis::SurfacePolyData>(arrays); // validates the flags
    surface->setGrid(m_session->grid());
    m_surface = std::move(surface);
    m_surfaceGrid = m_session->gridGeneration();
    m_surfaceArrays = arrays;
    updateSurface();
}

void SimulationController::setThreads(int threads) {
    core::EvaluatorParams params = m_session->evaluatorParams();
    params.threads = threads;
    m_session->setEvaluator(params); // validates threads
}

void SimulationController::setTimeScale(double scale) {
    if (!core::limits::kTimeScale.contains(scale)) {
        throw std::invalid_argument("time scale must be in " +
                                    core::limits::toString(core::limits::kTimeScale) + " (got " +
                                    std::to_string(scale) + ")");
    }
    m_timeScale = scale;
}

core::Scenario SimulationController::scenario() const {
    core::Scenario s = m_session->scenario();
    if (!m_session->followingSchedule()) {
        core::WindPoint point;
        point.time = 0.0;
        point.speed = windSpeed();
        point.directionDeg = core::radToDeg(windDirection());
        s.wind = {point};
    }
    if (m_session->viewpointSetByUser()) {
        s.viewpoint.startX = viewX();
        s.viewpoint.startZ = viewZ();
        s.viewpoint.path.clear();
    }
    return s;
}

void SimulationController::refreshSpectrumCurves() {
    const core::SeaParams sea = model().currentSea();
    const core::FrequencyBand& band = m_session->band();
    const core::Spectrum& spectrum = m_session->spectrum();
    std::unique_ptr<core::Spectrum> previous;
    double wTop = band.wMax;
    // The wind the change came from: before a run of edits, the wind at its first edit (not
    // that of the run's latest edit); before a scheduled change, the last settled wind.
    const core::WindModel* runStart = m_session->runStart();
    const double fromSpeed = runStart != nullptr ? runStart->windSpeed() : m_fromSpeed;
    if (fromSpeed >= 0.0 && fromSpeed != sea.windSpeed) {
        core::SeaParams old = sea;
        old.windSpeed = fromSpeed;
        previous = core::makeSpectrum(old.spectrumParams());
        wTop = std::max(wTop, bandOf(old).wMax);
    }
    wTop *= 1.15;
    m_curves = {};
    m_curves.w.resize(kCurveSamples);
    m_curves.target.resize(kCurveSamples);
    if (previous) {
        m_curves.previous.resize(kCurveSamples);
    }
    for (int i = 0; i < kCurveSamples; ++i) {
        const double w = wTop * (i + 1) / kCurveSamples;
        const auto u = static_cast<std::size_t>(i);
        m_curves.w[u] = w;
        m_curves.target[u] = spectrum.density(w);
        if (previous) {
            m_curves.previous[u] = previous->density(w);
        }
    }
    m_curves.bandMin = band.wMin;
    m_curves.bandMax = band.wMax;
    const core::SeaDiagnostics d = m_session->seaDiagnostics();
    m_curves.peak = d.tp > 0.0 ? d.peakFrequency : 0.0;
    m_curves.tp = d.tp;
    m_curveSpeed = sea.windSpeed;
    m_curveDirection = sea.direction;
    m_curveRecord = sea.measured.get();
}

void SimulationController::recordHistory() {
    const double t = m_session->time();
    m_latestTime = std::max(m_latestTime, t);
    const core::WindModelDiagnostics d = m_session->diagnostics();
    if (d.settled) {
        m_fromSpeed = d.windSpeed; // the wind the next transition comes from
    }
    if (!m_historyT.empty() && t - m_historyT.back() < kHistoryInterval) {
        return;
    }
    m_historyT.push_back(t);
    m_historyHs.push_back(d.hs);
    m_historyTarget.push_back(d.hsTarget);
    while (!m_historyT.empty() && m_historyT.front() < t - kHistorySeconds) {
        m_historyT.pop_front();
        m_historyHs.pop_front();
        m_historyTarget.pop_front();
    }
}

SeaInfo SimulationController::info() const {
    const core::SeaParams sea = model().currentSea();
    const core::SeaStateClass& seaClass = core::SeaStateTable::builtin().lookup(sea.windSpeed);
    const core::FrequencyBand& band = m_session->band();
    const core::WindModelDiagnostics live = m_session->diagnostics();
    const core::SeaDiagnostics d = m_session->seaDiagnostics();
    SeaInfo info;
    info.seaStateClass = seaClass.number;
    info.className = seaClass.name;
    info.bandMin = band.wMin;
    info.bandMax = band.wMax;
    info.dw = band.dw;
    info.frequencies = band.count;
    info.directions = sea.directions;
    info.components = live.componentCount;
    info.hsFull = d.hsFull;
    info.hsBand = d.hsBand;
    info.hsTarget = live.hsTarget;
    info.hsComponents = live.hs;
    info.tp = d.tp;
    info.wPeak = d.tp > 0.0 ? d.peakFrequency : 0.0;
    info.vertices = grid().vertexCount();
    info.spacing = grid().spacing();
    info.settled = live.settled;
    info.gridSide = m_session->gridSide();
    info.peakWavelength = m_session->peakWavelength();
    info.arrowDirection = sea.direction;
    if (sea.spectrum == core::SpectrumModel::Measured && sea.measured) {
        // A measured sea has no wind class: its bins (uneven) over the full circle (2m).
        const core::MeasuredSpectrum& record = *sea.measured;
        info.seaStateClass = 0;
        info.className = "measured, record " + (record.time.empty() ? "of a table" : record.time);
        info.bandMin = record.bins.front().wLow;
        info.bandMax = record.bins.back().wHigh;
        info.dw = 0.0;
        info.frequencies = static_cast<int>(record.bins.size());
        info.directions = 2 * sea.directions;
        const RecordSummary summary = summarizeRecord(record);
        info.measured = true;
        info.recordTime = record.time;
        info.recordFacts = recordFacts(summary);
        info.meanDirection = summary.meanDirection;
        info.assumedDirections = assumedDirectionNote(sea);
        info.arrowDirection =
            std::isnan(summary.meanDirection) ? sea.direction : summary.meanDirection;
    }
    return info;
}

vis::SpectrumChartData SimulationController::spectrumChart() const {
    vis::SpectrumChartData data = m_curves;
    const core::WindModelDiagnostics d = m_session->diagnostics();
    if (d.settled) {
        data.previous.clear(); // the previous wind's curve only while a transition runs
    }
    // Each component over its own cell (kept ones on the old wind's grid, new ones on the new
    // wind's during a change), so the chart shows the density the set carries at every w.
    data.cells.clear();
    for (const core::WaveComponent& wave : m_session->waves()) {
        if (wave.dw > 0.0) {
            const double w = core::binFrequency(wave);
            data.cells.push_back({w - 0.5 * wave.dw, w + 0.5 * wave.dw,
                                  wave.amplitude * wave.amplitude / (2.0 * wave.dw)});
        }
    }
    data.hs = d.hs;
    data.hsTarget = d.hsTarget;
    return data;
}

vis::AmplitudeChartData SimulationController::amplitudeChart() const {
    vis::AmplitudeChartData data;
    const auto& components = model().components();
    data.w.reserve(components.size());
    for (const core::LiveComponent& c : components) {
        data.id.push_back(c.id);
        data.w.push_back(c.wave.w);
        data.theta.push_back(c.wave.theta);
        data.k.push_back(c.wave.k);
        data.relative.push_back(core::wrapAngle(c.wave.theta - model().direction()));
        data.dw.push_back(c.wave.dw);
        data.amplitude.push_back(c.wave.amplitude);
        data.target.push_back(c.target);
    }
    return data;
}

vis::HsHistoryData SimulationController::history() const {
    return {{m_historyT.begin(), m_historyT.end()},
            {m_historyHs.begin(), m_historyHs.end()},
            {m_historyTarget.begin(), m_historyTarget.end()}};
}

} // namespace seastate::app
