// The GUI's per-frame simulation: wind model, view grid, evaluator and surface poly data.
#include "SimulationController.h"

#include "run/SeaRun.h"

#include <seastate/core/Angles.h>
#include <seastate/core/Diagnostics.h>
#include <seastate/core/EffectiveSpectrum.h>
#include <seastate/core/Limits.h>
#include <seastate/core/MeasuredSpectrum.h>
#include <seastate/core/SeaStateTable.h>
#include <seastate/core/Spectrum.h>
#include <seastate/core/SurfaceEvaluator.h>
#include <seastate/vis/FrameInfo.h>
#include <seastate/vis/SurfaceArrays.h>
#include <seastate/vis/SurfacePolyData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace seastate::app {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Longest wind-model step (s): schedule changes and ramps are followed to this resolution.
constexpr double kMaxStep = 0.05;
// Samples of the spectrum curves.
constexpr int kCurveSamples = 200;
// Interval between Hs history samples (s of simulated time).
constexpr double kHistoryInterval = 0.25;

core::FrequencyBand bandOf(const core::SeaParams& sea) {
    return core::simulatedBand(sea);
}

/// Throws std::invalid_argument for a choppiness or thread count out of range.
std::unique_ptr<core::SurfaceEvaluator> makeEvaluator(double choppiness, int threads) {
    core::EvaluatorParams params;
    params.choppiness = choppiness;
    params.threads = threads;
    return std::make_unique<core::SurfaceEvaluator>(params);
}

} // namespace

SimulationController::SimulationController(const core::Scenario& scenario) {
    start(scenario);
}

SimulationController::~SimulationController() = default;

void SimulationController::start(const core::Scenario& scenario) {
    scenario.validate();
    const core::WindPoint& first = scenario.wind.front();
    auto model = std::make_unique<core::WindModel>(
        scenario.seaParams(first.speed, core::degToRad(first.directionDeg)), scenario.transition);
    auto schedule = std::make_unique<core::WindSchedule>(scenario.wind);
    auto evaluator = makeEvaluator(m_choppiness, m_threads);
    auto surface = std::make_unique<vis::SurfacePolyData>(m_surfaceArrays);
    // Everything that can throw is built; from here on nothing does.
    m_scenario = scenario;
    m_model = std::move(model);
    m_schedule = std::move(schedule);
    m_evaluator = std::move(evaluator);
    m_surface = std::move(surface);
    m_followSchedule = true;
    m_viewX = scenario.viewpoint.startX;
    m_viewZ = scenario.viewpoint.startZ;
    m_previousSpeed = -1.0;
    m_historyT.clear();
    m_historyHs.clear();
    m_historyTarget.clear();
    m_grid.reset();
    rebuildGrid();
    refreshSpectrumCurves();
    recordHistory();
    updateSurface();
}

void SimulationController::load(const core::Scenario& scenario) {
    scenario.validate(); // before anything changes
    start(scenario);
}

void SimulationController::reset() {
    start(m_scenario);
}

void SimulationController::advance(double wallDt) {
    const auto begin = Clock::now();
    if (!m_paused && wallDt > 0.0) {
        // A stalled frame (window moved, debugger) must not jump the sea by seconds.
        double remaining = std::min(wallDt, 0.25) * m_timeScale;
        while (remaining > 0.0) {
            const double h = std::min(remaining, kMaxStep);
            remaining -= h;
            m_model->step(h);
            const double t = m_model->time();
            if (m_followSchedule) {
                const core::WindState wind = m_schedule->at(t);
                if (wind.speed != m_model->windSpeed() || wind.direction != m_model->direction()) {
                    applyWind(wind.speed, wind.direction, m_schedule->speedChangeAt(t));
                }
                if (!m_scenario.viewpoint.path.empty()) {
                    const auto position = m_scenario.viewpoint.at(t);
                    setViewpoint(position.x, position.z);
                }
            }
        }
        recordHistory();
    }
    m_timings.simulation = msSince(begin);
}

void SimulationController::updateSurface() {
    const auto begin = Clock::now();
    const std::vector<core::WaveComponent> waves = m_model->waves();
    m_evaluator->evaluateGrid(waves, *m_grid, m_model->time(), m_surface->evaluatorFields(),
                              m_surface->output());
    const double evaluated = msSince(begin);
    const auto update = Clock::now();
    m_surface->update(describeFrame(m_model->diagnostics(), m_model->time(), m_scenario.sea.seed));
    m_timings.simulation += evaluated;
    m_timings.vtkUpdate = msSince(update);
}

void SimulationController::setWind(double speed, double direction) {
    m_followSchedule = false;
    applyWind(std::clamp(speed, core::limits::kWindSpeed.lo, core::limits::kWindSpeed.hi),
              core::wrapAngle(direction), std::nullopt);
}

void SimulationController::applyWind(double speed, double direction,
                                     std::optional<double> speedChange) {
    if (speed == m_model->windSpeed() && direction == m_model->direction()) {
        return;
    }
    m_previousSpeed = m_model->windSpeed();
    if (speedChange) {
        m_model->setWind(speed, direction, *speedChange);
    } else {
        m_model->setWind(speed, direction);
    }
    if (m_scenario.grid.spacing <= 0.0 && bandOf(m_model->currentSea()).wMax != m_gridWMax) {
        rebuildGrid(); // the automatic spacing follows the band of the new wind
    }
    refreshSpectrumCurves();
}

void SimulationController::moveViewpoint(double dx, double dz) {
    setViewpoint(m_viewX + dx, m_viewZ + dz);
}

void SimulationController::setViewpoint(double x, double z) {
    if (!std::isfinite(x) || !std::isfinite(z)) {
        throw std::invalid_argument("viewpoint must be finite");
    }
    if (x == m_viewX && z == m_viewZ) {
        return;
    }
    m_viewX = x;
    m_viewZ = z;
    rebuildGrid();
}

void SimulationController::rebuildGrid() {
    const core::SeaParams sea = m_model->currentSea();
    const core::ViewGridParams params = gridParams(m_scenario, m_viewX, m_viewZ);
    m_gridWMax = bandOf(sea).wMax;
    if (m_grid) {
        m_grid->rebuild(params, m_gridWMax, sea.gravity); // reuses the arrays' storage
    } else {
        m_grid = std::make_unique<core::ViewGrid>(params, m_gridWMax, sea.gravity);
    }
    m_surface->setGrid(*m_grid);
}

void SimulationController::setChoppiness(double lambda) {
    m_evaluator = makeEvaluator(lambda, m_threads); // validates lambda
    m_choppiness = lambda;
}

void SimulationController::setSurfaceArrays(unsigned arrays) {
    if (arrays == m_surfaceArrays) {
        return;
    }
    auto surface = std::make_unique<vis::SurfacePolyData>(arrays); // validates the flags
    surface->setGrid(*m_grid);
    m_surface = std::move(surface);
    m_surfaceArrays = arrays;
    updateSurface();
}

void SimulationController::setThreads(int threads) {
    m_evaluator = makeEvaluator(m_choppiness, threads); // validates threads
    m_threads = threads;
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
    core::Scenario s = m_scenario;
    if (!m_followSchedule) {
        core::WindPoint point;
        point.time = 0.0;
        point.speed = m_model->windSpeed();
        point.directionDeg = core::radToDeg(m_model->direction());
        s.wind = {point};
        s.viewpoint.startX = m_viewX;
        s.viewpoint.startZ = m_viewZ;
        s.viewpoint.path.clear();
    }
    return s;
}

void SimulationController::refreshSpectrumCurves() {
    const core::SeaParams sea = m_model->currentSea();
    const core::FrequencyBand band = bandOf(sea);
    const auto spectrum = core::makeSpectrum(sea.spectrumParams());
    std::unique_ptr<core::Spectrum> previous;
    double wTop = band.wMax;
    if (m_previousSpeed >= 0.0) {
        core::SeaParams old = sea;
        old.windSpeed = m_previousSpeed;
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
        m_curves.target[u] = spectrum->density(w);
        if (previous) {
            m_curves.previous[u] = previous->density(w);
        }
    }
    m_curves.bandMin = band.wMin;
    m_curves.bandMax = band.wMax;
    const double peak = spectrum->peakFrequency();
    m_curves.peak = std::isfinite(peak) ? peak : 0.0;
    m_curves.tp = m_curves.peak > 0.0 ? 2.0 * core::kPi / m_curves.peak : 0.0;
}

void SimulationController::recordHistory() {
    const double t = m_model->time();
    if (!m_historyT.empty() && t - m_historyT.back() < kHistoryInterval) {
        return;
    }
    const core::WindModelDiagnostics d = m_model->diagnostics();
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
    const core::SeaParams sea = m_model->currentSea();
    const core::SeaStateClass& seaClass = core::SeaStateTable::builtin().lookup(sea.windSpeed);
    const core::FrequencyBand band = bandOf(sea);
    const auto spectrum = core::makeSpectrum(sea.spectrumParams());
    const core::WindModelDiagnostics d = m_model->diagnostics();
    SeaInfo info;
    info.seaStateClass = seaClass.number;
    info.className = seaClass.name;
    info.bandMin = band.wMin;
    info.bandMax = band.wMax;
    info.dw = band.dw;
    info.frequencies = band.count;
    info.directions = sea.directions;
    info.components = d.componentCount;
    info.hsFull = core::significantHeight(spectrum->moment(0));
    info.hsBand = core::significantHeight(spectrum->bandVariance(band.wMin, band.wMax));
    info.hsTarget = d.hsTarget;
    info.hsComponents = d.hs;
    const double peak = spectrum->peakFrequency();
    info.wPeak = std::isfinite(peak) ? peak : 0.0;
    info.tp = info.wPeak > 0.0 ? 2.0 * core::kPi / info.wPeak : 0.0;
    info.vertices = m_grid->vertexCount();
    info.spacing = m_grid->spacing();
    info.settled = d.settled;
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
    }
    return info;
}

vis::SpectrumChartData SimulationController::spectrumChart() const {
    vis::SpectrumChartData data = m_curves;
    const core::WindModelDiagnostics d = m_model->diagnostics();
    if (d.settled) {
        data.previous.clear(); // the previous wind's curve only while a transition runs
    }
    const auto points = core::effectiveSpectrum(m_model->waves());
    data.binW.clear();
    data.effective.clear();
    double narrowest = std::numeric_limits<double>::infinity();
    for (const core::EffectiveSpectrumPoint& p : points) {
        data.binW.push_back(p.w);
        data.effective.push_back(p.density);
    }
    for (const core::LiveComponent& c : m_model->components()) {
        narrowest = std::min(narrowest, c.wave.dw);
    }
    data.barWidth = std::isfinite(narrowest) ? narrowest : 0.05;
    data.hs = d.hs;
    data.hsTarget = d.hsTarget;
    return data;
}

vis::AmplitudeChartData SimulationController::amplitudeChart() const {
    vis::AmplitudeChartData data;
    const auto& components = m_model->components();
    data.w.reserve(components.size());
    for (const core::LiveComponent& c : components) {
        data.w.push_back(c.wave.w);
        data.relative.push_back(core::wrapAngle(c.wave.theta - m_model->direction()));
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
