// The GUI's simulation, without widgets: the Qt timing of one core::SeaSession (the session
// `seastate run` and the export step too), the surface poly data it is evaluated into, and the data
// the charts and the info panel show.
#pragma once

#include "GaugeRecords.h"

#include <seastate/core/Scenario.h>
#include <seastate/core/SeaSession.h>
#include <seastate/core/ViewGrid.h>
#include <seastate/core/WindModel.h>
#include <seastate/vis/ChartOverlays.h>

#include <deque>
#include <memory>
#include <string>

namespace seastate::vis {
class SurfacePolyData;
}

namespace seastate::app {

/// What the info panel shows about the current sea.
struct SeaInfo {
    int seaStateClass = 0; ///< 0 for a measured sea (className then names its record)
    std::string className;
    double bandMin = 0.0;      ///< (rad/s)
    double bandMax = 0.0;      ///< (rad/s)
    double dw = 0.0;           ///< (rad/s); 0 when the bins are uneven (a measured sea)
    int frequencies = 0;       ///< n
    int directions = 0;        ///< m
    int components = 0;        ///< K, live components (dying ones included)
    double hsFull = 0.0;       ///< 4 sqrt(m0) of the current wind's full spectrum (m)
    double hsBand = 0.0;       ///< 4 sqrt(band integral of S) of the current wind (m)
    double hsTarget = 0.0;     ///< Hs of the components' targets (m)
    double hsComponents = 0.0; ///< Hs of the live components (m)
    double tp = 0.0;           ///< peak period (s); 0 for a calm sea
    double wPeak = 0.0;        ///< peak frequency (rad/s); 0 for a calm sea
    std::size_t vertices = 0;
    double spacing = 0.0;        ///< finest grid spacing (m)
    bool settled = true;         ///< no transition running
    double gridSide = 0.0;       ///< side of the grid's outer square (m)
    double peakWavelength = 0.0; ///< the peak wavelength the grid follows (m); 0 calm
    /// A measured sea: the record, not the wind, makes it. recordFacts is "Hs .. Tp .. from ..",
    /// meanDirection the direction its waves travel toward (rad, NaN without directional data;
    /// assumedDirections then says what was assumed) and arrowDirection what the arrow shows.
    bool measured = false;
    std::string recordTime;
    std::string recordFacts;
    double meanDirection = 0.0;
    std::string assumedDirections;
    double arrowDirection = 0.0; ///< (rad, toward)
};

/// Per-frame cost of the last frame (ms).
struct FrameTimings {
    double simulation = 0.0; ///< session step and surface evaluation
    double vtkUpdate = 0.0;  ///< poly data, colouring and chart data
};

/// Owns the session and advances it with the wall clock. Not thread-safe; the GUI thread owns it.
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
    /// Restarts the current scenario at t = 0 (the viewpoint returns to its start).
    void reset();

    /// Advances the session by wallDt (s) times the time scale unless paused (the session follows
    /// the schedule, to the step, until the wind is set by hand, and the viewpoint path until the
    /// viewpoint is moved by hand).
    void advance(double wallDt);
    /// Shows time t (s), finite and >= 0: forward by stepping the session, back by replaying it
    /// from t = 0 (core::SeaSession::replay, the same sea bit for bit), the user's viewpoint kept.
    /// The Hs history is made again for the time shown. Throws std::invalid_argument for a bad t.
    void seek(double t);
    /// The latest simulated time shown so far (s): how far the timeline reaches.
    double latestTime() const { return m_latestTime; }
    /// Evaluates the surface at the current time into the poly data.
    void updateSurface();

    /// Sets the wind by hand (speed (m/s) clamped to [0, 100], direction (rad)): an edit of the
    /// session at the current time (a run of edits is one transition, see core::SeaSession); the
    /// schedule is no longer followed. After a seek back, the edits later than the time shown are
    /// dropped first: the new wind rewrites the session from now on.
    void setWind(double speed, double direction);
    double windSpeed() const { return model().windSpeed(); }
    double windDirection() const { return model().direction(); }
    bool followingSchedule() const { return m_session->followingSchedule(); }

    /// Moves the viewpoint (m); the grid follows, each level snapped to twice its spacing. From
    /// then on the viewpoint no longer follows the scenario's path. Throws std::invalid_argument
    /// for a position out of range.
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
    /// The session: what an export replays (its scenario and edits) to write what was shown.
    const core::SeaSession& session() const { return *m_session; }

    /// The scenario as loaded and edited; its wind schedule is the loaded one while it is followed,
    /// otherwise a single point with the current wind; its viewpoint is the one set by hand, if
    /// any. What "Save scenario" writes.
    core::Scenario scenario() const;

    SeaInfo info() const;
    vis::SpectrumChartData spectrumChart() const;
    vis::AmplitudeChartData amplitudeChart() const;
    vis::HsHistoryData history() const;
    const FrameTimings& timings() const { return m_timings; }

    /// Adds a wave gauge at (x, z) (m): it records from the time shown on, every
    /// GaugeRecords::kInterval of simulated time. Throws std::invalid_argument (GaugeRecords::add).
    std::size_t addGauge(double x, double z);
    void removeGauge(std::size_t i) { m_gauges.remove(i); }
    const GaugeRecords& gauges() const { return m_gauges; }

    /// Seconds of history kept for the Hs strip chart.
    static constexpr double kHistorySeconds = 120.0;

private:
    void start(const core::Scenario& scenario);
    void followSession();
    void refreshSpectrumCurves();
    void recordHistory();
    /// Advances the session to t (s), reading the gauges at every sample time on the way.
    void stepTo(double t);
    /// Advances to t (s) in steps of the history's interval, recording each.
    void advanceRecording(double t);
    void dropEditsAfterNow();

    std::unique_ptr<core::SeaSession> m_session;
    std::unique_ptr<vis::SurfacePolyData> m_surface;
    unsigned long long m_surfaceGrid = 0; ///< the session's grid generation m_surface holds
    unsigned m_surfaceArrays = 0;         ///< vis::SurfaceArray flags; set in the constructor
    double m_timeScale = 1.0;
    double m_latestTime = 0.0;
    bool m_paused = false;
    /// The wind (and record) the spectrum curves were made for, and the wind of the last settled
    /// sea: the wind a scheduled change comes from (< 0: none; a change by hand comes from the
    /// wind at its run's first edit, core::SeaSession::runStart).
    double m_fromSpeed = -1.0;
    double m_curveSpeed = -1.0;
    double m_curveDirection = 0.0;
    const void* m_curveRecord = nullptr;
    vis::SpectrumChartData m_curves; ///< w, target, previous, band and peak of the current wind
    std::deque<double> m_historyT, m_historyHs, m_historyTarget;
    GaugeRecords m_gauges;
    FrameTimings m_timings;
};

} // namespace seastate::app
