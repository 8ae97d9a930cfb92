// The one simulation every view steps: schedule and edits -> wind model -> grid and surface.
#include "common/Validate.h"

#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/grid/GridSpacing.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/session/SeaSession.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Dispersion.h>

#include <algorithm>
#include <cmath>
#include <iterator>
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

const SessionParams& validParams(const SessionParams& params) {
    detail::requireIn("session time step (s)", params.maxStep, limits::kSessionStep);
    detail::requireIn("wind edit run window (s)", params.editRunWindow, limits::kEditWindow);
    detail::requireInRange("horizon levels", params.horizonLevels, 0, kMaxHorizonLevels,
                           "in [0, " + std::to_string(kMaxHorizonLevels) + "]");
    return params;
}

/// Wavelength (m) of frequency w (rad/s) on the sea's depth; 0 for no frequency (a calm sea).
double wavelengthOf(double w, const SeaParams& sea) {
    return wavelength(w, sea.gravity, sea.depth);
}

/// The highest simulated frequency of a steady sea (rad/s): its band's top, a record's last bin.
double bandTop(const SeaParams& sea) {
    if (sea.spectrum == SpectrumModel::Measured) {
        return sea.measured ? sea.measured->bins.back().wHigh : 0.0;
    }
    return simulatedBand(sea).wMax;
}

bool calmSea(const SeaParams& sea) {
    return sea.spectrum == SpectrumModel::Measured ? !sea.measured : !(sea.windSpeed > 0.0);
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

SeaSession::SeaSession(const Scenario& scenario, const SessionParams& params)
    : m_scenario(scenario), m_params(validParams(params)), m_schedule(scenario.wind),
      m_breakpoints(m_schedule.breakpoints()), m_model(initialSea(scenario), scenario.transition),
      m_gridWMax(highestSimulatedFrequency(scenario)),
      m_evaluator(std::make_unique<SurfaceEvaluator>(params.evaluator)) {
    while (m_nextBreakpoint < m_breakpoints.size() && m_breakpoints[m_nextBreakpoint] <= 0.0) {
        ++m_nextBreakpoint;
    }
    refreshViewpoint();
    if (followsSea()) {
        m_spacing = wantedSpacing(m_model);
        if (!(m_spacing > 0.0)) {
            m_spacing = automaticSpacing(m_gridWMax, m_scenario.sea.gravity);
        }
    }
    commitTo(0.0); // edits at t = 0
    refreshShown();
}

SeaSession SeaSession::replay() const {
    SeaSession session(m_scenario, m_params);
    if (m_held) {
        session.holdViewpoint(m_held->x, m_held->z);
    }
    return session;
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
    if (m_appliedEdits < m_scenario.edits.wind.size()) {
        next = std::min(next, m_scenario.edits.wind[m_appliedEdits].time);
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
    const std::size_t applied = m_appliedEdits;
    while (m_appliedEdits < m_scenario.edits.wind.size() &&
           m_scenario.edits.wind[m_appliedEdits].time <= m_modelTime) {
        applyEdit(m_appliedEdits++);
    }
    if (m_appliedEdits != applied) {
        followSea(); // as a replay, which applies the edit on reaching its time, would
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
        while (m_appliedEdits < m_scenario.edits.wind.size() &&
               m_scenario.edits.wind[m_appliedEdits].time <= m_modelTime) {
            applyEdit(m_appliedEdits++);
        }
        followSea();
    }
}

bool SeaSession::followsSea() const {
    return m_scenario.grid.spacing <= 0.0 && m_params.gridFollowsSea;
}

double SeaSession::wantedSpacing(const WindModel& model) {
    const SeaParams sea = model.currentSea();
    if (sea.windSpeed != m_steadySpeed || sea.measured.get() != m_steadyRecord) {
        m_steadySpeed = sea.windSpeed;
        m_steadyRecord = sea.measured.get();
        m_steadyWMax = bandTop(sea);
        m_steadyWavelength =
            calmSea(sea) ? 0.0
                         : wavelengthOf(makeSpectrum(sea.spectrumParams())->peakFrequency(), sea);
    }
    if (!(m_steadyWMax > 0.0)) {
        return 0.0;
    }
    const double live = wavelengthOf(livePeakFrequency(model.waves()), sea);
    return seaSpacing(m_steadyWMax, std::max(m_steadyWavelength, live), m_scenario.sea.gravity,
                      m_scenario.grid.cells, m_scenario.grid.levels);
}

void SeaSession::followSea() {
    if (!followsSea()) {
        return;
    }
    if (m_followedAt == m_modelTime) {
        m_spacing = m_spacingBefore;
        m_spacingTime = m_spacingTimeBefore;
        m_spacingChanges = m_spacingChangesBefore;
    } else {
        m_followedAt = m_modelTime;
        m_spacingBefore = m_spacing;
        m_spacingTimeBefore = m_spacingTime;
        m_spacingChangesBefore = m_spacingChanges;
    }
    const double wanted = wantedSpacing(m_model);
    if (spacingNeedsRechoice(m_spacing, wanted)) {
        m_spacing = wanted;
        m_spacingTime = m_modelTime;
        ++m_spacingChanges;
    }
}

double SeaSession::gridSpacing() const {
    if (m_scenario.grid.spacing > 0.0) {
        return m_scenario.grid.spacing;
    }
    if (followsSea()) {
        return m_spacing;
    }
    return automaticSpacing(m_gridWMax, m_scenario.sea.gravity);
}

double SeaSession::gridSide() const {
    return m_scenario.grid.cells * gridSpacing() * std::ldexp(1.0, m_scenario.grid.levels - 1);
}

double SeaSession::peakWavelength() const {
    const SeaParams sea = model().currentSea();
    const double steady = calmSea(sea) ? 0.0 : wavelengthOf(m_spectrum->peakFrequency(), sea);
    return std::max(steady, wavelengthOf(livePeakFrequency(m_waves), sea));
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
    const WindEdit& edit = m_scenario.edits.wind[n];
    const bool joinsRun = n > 0 && m_runStart &&
                          edit.time - m_scenario.edits.wind[n - 1].time <= m_params.editRunWindow;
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
    refreshViewpoint();
    refreshShown();
}

void SeaSession::holdViewpoint(double x, double z) {
    detail::requireIn("viewpoint x (m)", x, limits::kViewpoint);
    detail::requireIn("viewpoint z (m)", z, limits::kViewpoint);
    m_held = ViewpointSettings::Position{x, z};
    refreshViewpoint();
}

void SeaSession::refreshViewpoint() {
    if (m_held) {
        m_userView = true;
        m_viewX = m_held->x;
        m_viewZ = m_held->z;
        return;
    }
    // The last move by hand at or before now, else the scenario's path.
    const std::vector<ViewpointEdit>& moves = m_scenario.edits.viewpoint;
    const auto next =
        std::upper_bound(moves.begin(), moves.end(), m_time,
                         [](double t, const ViewpointEdit& edit) { return t < edit.time; });
    m_userView = next != moves.begin();
    if (m_userView) {
        m_viewX = std::prev(next)->x;
        m_viewZ = std::prev(next)->z;
        return;
    }
    const ViewpointSettings::Position view = m_scenario.viewpoint.at(m_time);
    m_viewX = view.x;
    m_viewZ = view.z;
}

bool SeaSession::hasEditsAfterNow() const {
    const std::vector<WindEdit>& winds = m_scenario.edits.wind;
    const std::vector<ViewpointEdit>& moves = m_scenario.edits.viewpoint;
    return (!winds.empty() && winds.back().time > std::max(m_time, m_modelTime)) ||
           (!moves.empty() && moves.back().time > m_time);
}

void SeaSession::dropEditsAfterNow() {
    // Wind edits up to the model's time are applied (setWind's note on the rounding slack);
    // the later ones are not, so dropping them leaves the state as a replay without them has it.
    std::vector<WindEdit>& winds = m_scenario.edits.wind;
    const double windNow = std::max(m_time, m_modelTime);
    while (!winds.empty() && winds.back().time > windNow) {
        winds.pop_back();
    }
    std::vector<ViewpointEdit>& moves = m_scenario.edits.viewpoint;
    while (!moves.empty() && moves.back().time > m_time) {
        moves.pop_back();
    }
}

void SeaSession::setWind(double speed, double direction) {
    detail::requireFinite("wind speed (m/s)", speed);
    detail::requireFinite("wind direction (rad)", direction);
    // The model may already stand a rounding slack past time() (at a step end): the edit is
    // then at the model's time, so that a replay, which steps to the edit, does the same.
    const double time = std::max(m_time, m_modelTime);
    dropEditsAfterNow();
    m_scenario.edits.wind.push_back(
        {time, std::clamp(speed, limits::kWindSpeed.lo, limits::kWindSpeed.hi),
         editDirection(direction)});
    commitTo(m_time);
    refreshShown();
}

void SeaSession::setViewpoint(double x, double z) {
    detail::requireIn("viewpoint x (m)", x, limits::kViewpoint);
    detail::requireIn("viewpoint z (m)", z, limits::kViewpoint);
    dropEditsAfterNow();
    std::vector<ViewpointEdit>& moves = m_scenario.edits.viewpoint;
    if (!moves.empty() && moves.back().time == m_time) {
        moves.back() = {m_time, x, z}; // a drag within one frame is one move
    } else {
        moves.push_back({m_time, x, z});
    }
    refreshViewpoint();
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
    if (sea.spectrum == SpectrumModel::Measured && sea.measured) {
        // The record's own bins (uneven: dw 0), not the table band of the schedule's speed.
        const MeasuredSpectrum& record = *sea.measured;
        m_band = {};
        m_band.wMin = record.bins.front().wLow;
        m_band.wMax = record.bins.back().wHigh;
        m_band.count = static_cast<int>(record.bins.size());
    } else {
        m_band = simulatedBand(sea);
    }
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
    const double spacing = gridSpacing();
    const bool spacingChanged = m_grid && spacing != m_grid->spacing();
    if (m_grid && !spacingChanged && m_grid->isCurrentFor(m_viewX, m_viewZ)) {
        return;
    }
    ViewGridParams params;
    params.cellsPerLevel = m_scenario.grid.cells;
    params.levels = m_scenario.grid.levels;
    params.horizonLevels =
        std::clamp(std::min(m_params.horizonLevels, limits::kGridLevels.hi - params.levels), 0,
                   kMaxHorizonLevels);
    params.spacing = spacing;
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
