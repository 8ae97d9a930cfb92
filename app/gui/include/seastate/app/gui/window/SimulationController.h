// The GUI's simulation, without widgets: the wall-clock timing of one core::SeaSession (the
// session `seastate run` and the export step too) and its core::SessionRecord, the surface poly
// data it is evaluated into, and the record adapted to what the charts and the info panel take.
#pragma once

#include <seastate/app/gui/docks/SeaInfo.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/records/GaugeRecords.h>
#include <seastate/core/session/Scenario.h>
#include <seastate/core/session/SeaSession.h>
#include <seastate/core/session/SessionRecord.h>
#include <seastate/core/wind/WindModel.h>
#include <seastate/vis/charts/ChartOverlays.h>

#include <memory>
#include <string>

namespace seastate::vis {
class SurfacePolyData;
}

namespace seastate::app {

/// Per-frame cost of the last frame (ms).
struct FrameTimings {
    double simulation = 0.0; ///< session step and surface evaluation
    double vtkUpdate = 0.0;  ///< poly data, colouring and chart data
};

/// Owns the session and its record and advances them with the wall clock. Not thread-safe; the
/// GUI thread owns it.
class SimulationController {
public:
    /// Starts steady in the scenario's first wind at its start viewpoint. Throws
    /// std::invalid_argument when the scenario does not validate.
    explicit SimulationController(const core::Scenario& scenario);
    ~SimulationController();
    SimulationController(const SimulationController&) = delete;
    SimulationController& operator=(const SimulationController&) = delete;

    /// Replaces the whole sea by a new scenario, restarting at t = 0. Strong guarantee: throws
    /// std::invalid_argument (and keeps the current sea) when the scenario does not validate.
    void load(const core::Scenario& scenario);
    /// Restarts the scenario as loaded at t = 0, without the edits made since (the viewpoint
    /// returns to its start).
    void reset();

    /// Advances the session by wallDt (s) times the time scale unless paused (the session follows
    /// the schedule, to the step, until the wind is set by hand, and the viewpoint path until the
    /// viewpoint is moved by hand).
    void advance(double wallDt);
    /// Shows time t (s), finite and >= 0 (core::SessionRecord::seek: back by replaying the
    /// session, its edits and record kept). Throws std::invalid_argument for a bad t.
    void seek(double t);
    /// The latest simulated time shown so far (s): how far the timeline reaches.
    double latestTime() const { return m_latestTime; }
    /// Evaluates the surface at the current time into the poly data.
    void updateSurface();

    /// Sets the wind by hand (core::SeaSession::setWind, which checks it): an edit of the session
    /// at the current time (a run of edits is one transition); the schedule is no longer
    /// followed. After a seek back the edits later than the time shown are dropped: the new wind
    /// rewrites the session from now on, and the timeline ends now.
    void setWind(double speed, double direction);
    double windSpeed() const { return model().windSpeed(); }
    double windDirection() const { return model().direction(); }
    bool followingSchedule() const { return m_session->followingSchedule(); }

    /// Moves the viewpoint (m): an edit of the session at the current time, as setWind; the grid
    /// follows, each level snapped to twice its spacing. From then on the viewpoint no longer
    /// follows the scenario's path. Throws std::invalid_argument for a position out of range.
    void moveViewpoint(double dx, double dz);
    void setViewpoint(double x, double z);
    double viewX() const { return m_session->viewX(); }
    double viewZ() const { return m_session->viewZ(); }

    /// Choppiness lambda in [0, 10]; throws std::invalid_argument otherwise.
    void setChoppiness(double lambda);
    double choppiness() const { return m_session->evaluatorParams().choppiness; }
    /// Selects the surface's point arrays (vis::SurfaceArray flags): the evaluator computes only
    /// what they need (the Jacobian costs a fifth of the evaluation, so it is left out unless
    /// shown). Replaces surface(): re-attach its poly data. Throws std::invalid_argument for
    /// unknown bits.
    void setSurfaceArrays(unsigned arrays);
    unsigned surfaceArrays() const { return m_surfaceArrays; }
    /// Evaluator worker threads, in [0, 256] (0 = one per core); throws std::invalid_argument
    /// otherwise.
    void setThreads(int threads);
    /// Simulated seconds per wall-clock second, in [0, 100]; throws std::invalid_argument
    /// otherwise.
    void setTimeScale(double scale);
    double timeScale() const { return m_timeScale; }
    void setPaused(bool paused) { m_paused = paused; }
    bool paused() const { return m_paused; }

    double time() const { return m_session->time(); }
    const core::WindModel& model() const { return m_session->model(); }
    const core::ViewGrid& grid() const { return m_session->grid(); }
    vis::SurfacePolyData& surface() { return *m_surface; }
    /// The session: what an export replays (its scenario and edits) to write what was shown;
    /// its scenario(), edits included, is what "Save session" writes.
    const core::SeaSession& session() const { return *m_session; }
    const core::SessionRecord& record() const { return m_record; }

    /// The scenario as loaded and edited, to start again from now's wind: its wind schedule is
    /// the loaded one while it is followed, otherwise a single point with the current wind; its
    /// viewpoint is the one set by hand, if any; no edits. What "Save scenario" writes.
    core::Scenario scenario() const;

    SeaInfo info() const { return seaInfo(*m_session); }
    vis::SpectrumChartData spectrumChart() const;
    vis::AmplitudeChartData amplitudeChart() const;
    vis::HsHistoryData history() const;
    const FrameTimings& timings() const { return m_timings; }

    /// Adds a wave gauge at (x, z) (m): it records from the time shown on, every
    /// GaugeRecords::kInterval of simulated time. Throws std::invalid_argument (GaugeRecords::add).
    std::size_t addGauge(double x, double z) { return m_record.addGauge(*m_session, x, z); }
    void removeGauge(std::size_t i) { m_record.removeGauge(i); }
    const core::GaugeRecords& gauges() const { return m_record.gauges(); }

    /// Seconds of history kept for the Hs strip chart.
    static constexpr double kHistorySeconds = 120.0;

private:
    void start(const core::Scenario& scenario);
    void followSession();

    std::unique_ptr<core::SeaSession> m_session;
    core::SessionRecord m_record;
    core::Scenario m_loaded; ///< the scenario as loaded, its own edits (a saved session's) kept
    std::unique_ptr<vis::SurfacePolyData> m_surface;
    unsigned long long m_surfaceGrid = 0; ///< the session's grid generation m_surface holds
    unsigned m_surfaceArrays = 0;         ///< vis::SurfaceArray flags; set in the constructor
    double m_timeScale = 1.0;
    double m_latestTime = 0.0;
    bool m_paused = false;
    FrameTimings m_timings;
};

} // namespace seastate::app
