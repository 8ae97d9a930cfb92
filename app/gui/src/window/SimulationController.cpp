// The GUI's per-frame simulation: wall-clock timing of the session and its record, the surface
// poly data, and the record adapted to the charts.
#include <seastate/app/gui/docks/SessionCharts.h>
#include <seastate/app/gui/view/CameraMath.h>
#include <seastate/app/gui/window/SimulationController.h>
#include <seastate/app/run/SeaRun.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Limits.h>
#include <seastate/vis/datasets/SurfaceArrays.h>
#include <seastate/vis/datasets/SurfacePolyData.h>
#include <seastate/vis/export/FrameInfo.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace seastate::app {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// A session of `scenario` for the view (validates): the sea on to the horizon, and the
/// evaluator of `previous` (choppiness and threads stay across loads).
std::unique_ptr<core::SeaSession> viewSession(const core::Scenario& scenario,
                                              const core::SeaSession* previous) {
    core::SessionParams params;            // steps of kDefaultSessionStep, the default edit window
    params.horizonLevels = kHorizonLevels; // the sea on to the horizon
    if (previous != nullptr) {
        params.evaluator = previous->evaluatorParams();
    }
    return std::make_unique<core::SeaSession>(scenario, params);
}

} // namespace

SimulationController::SimulationController(const core::Scenario& scenario)
    : m_session(viewSession(scenario, nullptr)), m_record(*m_session), m_loaded(scenario) {
    start(scenario);
}

SimulationController::~SimulationController() = default;

void SimulationController::start(const core::Scenario& scenario) {
    auto session = viewSession(scenario, m_session.get()); // validates
    auto surface = std::make_unique<vis::SurfacePolyData>(m_surfaceArrays);
    surface->setGrid(session->grid());
    // Everything that can throw is built; from here on nothing does.
    m_session = std::move(session);
    m_surface = std::move(surface);
    m_surfaceGrid = m_session->gridGeneration();
    m_latestTime = 0.0;
    m_record.restart(*m_session);
    updateSurface();
}

void SimulationController::load(const core::Scenario& scenario) {
    start(scenario); // strong guarantee: the session is built before anything changes
    m_loaded = scenario;
}

void SimulationController::reset() {
    start(m_loaded); // the edits made since are gone; a saved session's own edits stay
}

void SimulationController::advance(double wallDt) {
    const auto begin = Clock::now();
    if (!m_paused && wallDt > 0.0) {
        // A stalled frame (window moved, debugger) must not jump the sea by seconds.
        m_record.advance(*m_session, m_session->time() + std::min(wallDt, 0.25) * m_timeScale);
        m_latestTime = std::max(m_latestTime, time());
        followSession();
    }
    m_timings.simulation = msSince(begin);
}

void SimulationController::seek(double t) {
    m_record.seek(*m_session, t); // validates t
    m_latestTime = std::max(m_latestTime, time());
    followSession();
}

void SimulationController::followSession() {
    if (m_session->gridGeneration() != m_surfaceGrid) {
        m_surface->setGrid(m_session->grid());
        m_surfaceGrid = m_session->gridGeneration();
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
    if (m_session->hasEditsAfterNow()) {
        m_latestTime = time(); // the edit drops them: the later part of the timeline is gone
    }
    m_session->setWind(speed, direction); // the one check of a wind set by hand
    followSession();
}

void SimulationController::moveViewpoint(double dx, double dz) {
    setViewpoint(viewX() + dx, viewZ() + dz);
}

void SimulationController::setViewpoint(double x, double z) {
    if (x == viewX() && z == viewZ()) {
        return;
    }
    const bool drops = m_session->hasEditsAfterNow();
    m_session->setViewpoint(x, z); // validates
    if (drops) {
        m_latestTime = time();
    }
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
    s.edits = {};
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

vis::SpectrumChartData SimulationController::spectrumChart() const {
    return spectrumChartOf(m_record.spectrum(*m_session));
}

vis::AmplitudeChartData SimulationController::amplitudeChart() const {
    return amplitudeChartOf(model());
}

vis::HsHistoryData SimulationController::history() const {
    return historyChartOf(m_record.history(), kHistorySeconds);
}

} // namespace seastate::app
