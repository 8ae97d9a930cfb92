// The one simulation every view steps: schedule and edits -> wind model -> grid and surface.
#include "Validate.h"

#include <seastate/core/Angles.h>
#include <seastate/core/ComponentSet.h>
#include <seastate/core/Limits.h>
#include <seastate/core/MeasuredSpectrum.h>
#include <seastate/core/SeaSession.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace seastate::core {
namespace {

SeaParams initialSea(const Scenario& scenario) {
    scenario.validate();
    const WindState wind = WindSchedule(scenario.wind).at(0.0);
    return scenario.seaParams(wind.speed, wind.direction);
}

/// Below this distance (s) from a step end a requested time counts as that step end: a rounding
/// artefact of t = n dt, not a step of its own.
double timeSlack(double t) {
    return 1e-9 * std::max(1.0, t);
}

void validateEdit(const WindEdit& edit) {
    detail::requireInRange("wind edit time (s)", edit.time, 0.0, 1e9, "in [0, 1e9]");
    detail::requireInRange("wind edit speed (m/s)", edit.speed, 0.0, 100.0, "in [0, 100]");
    detail::requireFinite("wind edit direction (rad)", edit.direction);
}

const SessionParams& validParams(const SessionParams& params) {
    detail::requireInRange("session time step (s)", params.maxStep, 1e-12, 1e9, "in (0, 1e9]");
    detail::requireInRange("wind edit run window (s)", params.editRunWindow, 0.0, 1e3,
                           "in [0, 1e3]");
    detail::requireInRange("horizon levels", params.horizonLevels, 0, kMaxHorizonLevels,
                           "in [0, " + std::to_string(kMaxHorizonLevels) + "]");
    return params;
}

std::vector<WindEdit> validEdits(std::vector<WindEdit> edits) {
    for (std::size_t n = 0; n < edits.size(); ++n) {
        validateEdit(edits[n]);
        if (n > 0 && edits[n].time < edits[n - 1].time) {
            detail::fail("wind edit time (s)", "not before the previous edit's", edits[n].time);
        }
    }
    return edits;
}

} // namespace

/// The highest frequency any wind of the schedule simulates, so that the automatic grid spacing
/// (a fraction of the shortest wavelength) stays the same while the schedule is followed.
double highestSimulatedFrequency(const Scenario& scenario) {
    double wMax = 0.0;
    if (scenario.sea.spectrum == SpectrumModel::Measured) {
        for (const auto& record : scenario.measured.records) {
            wMax = std::max(wMax, record->bins.back().wHigh);
        }
        return wMax;
    }
    for (const WindPoint& point : scenario.wind) {
        // A JONSWAP band may follow its peak, so every point's speed is looked at.
        wMax = std::max(wMax, simulatedBand(scenario.seaParams(point.speed, 0.0)).wMax);
    }
    return wMax;
}

SeaSession::SeaSession(const Scenario& scenario, const SessionParams& params,
                       std::vector<WindEdit> edits)
    : m_scenario(scenario), m_params(validParams(params)), m_schedule(scenario.wind),
      m_breakpoints(m_schedule.breakpoints()), m_edits(validEdits(std::move(edits))),
      m_model(initialSea(scenario), scenario.transition),
      m_gridWMax(highestSimulatedFrequency(scenario)),
      m_evaluator(std::make_unique<SurfaceEvaluator>(params.evaluator)) {
    while (m_nextBreakpoint < m_breakpoints.size() && m_breakpoints[m_nextBreakpoint] <= 0.0) {
        ++m_nextBreakpoint;
    }
    const ViewpointSettings::Position start = m_scenario.viewpoint.at(0.0);
    m_viewX = start.x;
    m_viewZ = start.z;
    commitTo(0.0); // edits at t = 0
    refreshShown();
}

SeaSession SeaSession::replay() const {
    return SeaSession(m_scenario, m_params, m_edits);
}

double SeaSession::nextCommitPoint() const {
    // The next multiple of maxStep after the model's time, computed as k * maxStep so that every
    // session puts its step ends at the same times.
    const double h = m_params.maxStep;
    double k = std::floor(m_modelTime / h);
    while (k * h <= m_modelTime) {
        k += 1.0;
    }
    double next = k * h;
    if (followingSchedule() && m_nextBreakpoint < m_breakpoints.size()) {
        next = std::min(next, m_breakpoints[m_nextBreakpoint]);
    }
    if (m_appliedEdits < m_edits.size()) {
        next = std::min(next, m_edits[m_appliedEdits].time);
    }
    return next;
}

void SeaSession::stepModel(WindModel& model, double& time, double to) const {
    const double h = m_params.maxStep;
    while (time < to) {
        double k = std::floor(time / h);
        while (k * h <= time) {
            k += 1.0;
        }
        const double end = std::min(k * h, to);
        model.step(end - time);
        time = end; // exactly the grid point or `to`, not a sum of steps
    }
}

void SeaSession::commitTo(double t) {
    // Edits at the model's own time (the constructor's at t = 0, setWind's right after a step).
    while (m_appliedEdits < m_edits.size() && m_edits[m_appliedEdits].time <= m_modelTime) {
        applyEdit(m_appliedEdits++);
    }
    for (double next = nextCommitPoint(); next <= t + timeSlack(t); next = nextCommitPoint()) {
        stepModel(m_model, m_modelTime, next);
        while (m_nextBreakpoint < m_breakpoints.size() &&
               m_breakpoints[m_nextBreakpoint] <= m_modelTime) {
            ++m_nextBreakpoint;
        }
        if (followingSchedule()) {
            applySchedule();
        }
        while (m_appliedEdits < m_edits.size() && m_edits[m_appliedEdits].time <= m_modelTime) {
            applyEdit(m_appliedEdits++);
        }
    }
}

void SeaSession::applySchedule() {
    const WindState wind = m_schedule.at(m_modelTime);
    if (wind.speed != m_model.windSpeed() || wind.direction != m_model.direction()) {
        m_model.setWind(wind.speed, wind.direction, m_schedule.speedChangeAt(m_modelTime));
    }
    if (m_scenario.sea.spectrum != SpectrumModel::Measured) {
        return;
    }
    // The record of the last schedule point at or before now (a record change is a step).
    const std::vector<WindPoint>& points = m_schedule.points();
    std::size_t last = 0;
    while (last + 1 < points.size() && points[last + 1].time <= m_modelTime) {
        ++last;
    }
    const auto record = m_scenario.measured.find(points[last].record);
    if (record && record != m_model.currentSea().measured) {
        m_model.setRecord(record);
    }
}

void SeaSession::applyEdit(std::size_t n) {
    const WindEdit& edit = m_edits[n];
    const bool joinsRun =
        n > 0 && m_runStart && edit.time - m_edits[n - 1].time <= m_params.editRunWindow;
    if (!joinsRun) {
        m_runStart = m_model; // the state the run's one change starts from
        m_runTime = m_modelTime;
    }
    // Back to the run's start, the run's latest wind there, and stepped again to now.
    m_model = *m_runStart;
    double time = m_runTime;
    if (edit.speed != m_model.windSpeed() || wrapAngle(edit.direction) != m_model.direction()) {
        m_model.setWind(edit.speed, edit.direction); // |u2 - u1| of the whole run
    }
    stepModel(m_model, time, m_modelTime);
    const SeaParams sea = m_scenario.seaParams(edit.speed, 0.0);
    if (sea.spectrum != SpectrumModel::Measured) {
        m_gridWMax = std::max(m_gridWMax, simulatedBand(sea).wMax);
    }
}

void SeaSession::advanceTo(double t) {
    if (!std::isfinite(t) || t < m_time) {
        detail::fail("end time (s)", "finite and >= the current time", t);
    }
    commitTo(t);
    m_time = t;
    if (!m_userView) {
        const ViewpointSettings::Position view = m_scenario.viewpoint.at(t);
        m_viewX = view.x;
        m_viewZ = view.z;
    }
    refreshShown();
}

void SeaSession::setWind(double speed, double direction) {
    detail::requireFinite("wind speed (m/s)", speed);
    detail::requireFinite("wind direction (rad)", direction);
    // The model may already stand a rounding slack past time() (at a step end): the edit is
    // then at the model's time, so that a replay, which steps to the edit, does the same.
    const double time = std::max(m_time, m_modelTime);
    if (!m_edits.empty() && m_edits.back().time > time) {
        detail::fail("wind edit time (s)", "not before the last edit's", time);
    }
    m_edits.push_back({time, std::clamp(speed, 0.0, 100.0), wrapAngle(direction)});
    commitTo(m_time);
    refreshShown();
}

void SeaSession::setViewpoint(double x, double z) {
    detail::requireInRange("viewpoint x (m)", x, -1e9, 1e9, "in [-1e9, 1e9]");
    detail::requireInRange("viewpoint z (m)", z, -1e9, 1e9, "in [-1e9, 1e9]");
    m_userView = true;
    m_viewX = x;
    m_viewZ = z;
}

void SeaSession::setEvaluator(const EvaluatorParams& params) {
    m_evaluator = std::make_unique<SurfaceEvaluator>(params); // validates
    m_params.evaluator = params;
}

void SeaSession::evaluate(unsigned fields, const SurfaceOutput& out) {
    m_evaluator->evaluateGrid(m_waves, grid(), m_time, fields, out);
}

void SeaSession::refreshShown() {
    if (m_time - m_modelTime > timeSlack(m_time)) {
        m_shown = m_model;
        double time = m_modelTime;
        stepModel(*m_shown, time, m_time);
    } else {
        m_shown.reset();
    }
    m_waves = model().waves();
    refreshWind();
}

void SeaSession::refreshWind() {
    const SeaParams sea = model().currentSea();
    if (m_spectrum && sea.windSpeed == m_spectrumSpeed && sea.measured.get() == m_spectrumRecord) {
        return;
    }
    m_spectrum = makeSpectrum(sea.spectrumParams());
    m_band = simulatedBand(sea);
    m_spectrumSpeed = sea.windSpeed;
    m_spectrumRecord = sea.measured.get(); // a measured sea changes with its record
}

const ViewGrid& SeaSession::grid() const {
    refreshGrid();
    return *m_grid;
}

unsigned long long SeaSession::gridGeneration() const {
    refreshGrid();
    return m_gridGeneration;
}

void SeaSession::refreshGrid() const {
    const bool spacingChanged =
        m_grid && m_scenario.grid.spacing <= 0.0 &&
        automaticSpacing(m_gridWMax, m_scenario.sea.gravity) != m_grid->spacing();
    if (m_grid && !spacingChanged && m_grid->isCurrentFor(m_viewX, m_viewZ)) {
        return;
    }
    ViewGridParams params;
    params.cellsPerLevel = m_scenario.grid.cells;
    params.levels = m_scenario.grid.levels;
    params.horizonLevels =
        std::clamp(std::min(m_params.horizonLevels, limits::kGridLevels.hi - params.levels), 0,
                   kMaxHorizonLevels);
    params.spacing = m_scenario.grid.spacing;
    params.viewX = m_viewX;
    params.viewZ = m_viewZ;
    if (m_grid) {
        m_grid->rebuild(params, m_gridWMax, m_scenario.sea.gravity); // reuses the arrays' storage
    } else {
        m_grid.emplace(params, m_gridWMax, m_scenario.sea.gravity);
    }
    ++m_gridGeneration;
}

SeaDiagnostics SeaSession::seaDiagnostics() const {
    return diagnose(*m_spectrum, m_band, m_waves, m_scenario.sea.gravity);
}

} // namespace seastate::core
