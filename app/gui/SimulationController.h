// The GUI's simulation, without widgets: the wind model, the view grid around the viewpoint, the
// fast evaluator and the surface poly data, advanced once per frame, plus the data the charts and
// the info panel show.
#pragma once

#include <seastate/core/Scenario.h>
#include <seastate/core/ViewGrid.h>
#include <seastate/core/WindModel.h>
#include <seastate/core/WindSchedule.h>
#include <seastate/vis/ChartOverlays.h>

#include <deque>
#include <memory>
#include <optional>
#include <string>

namespace seastate::core {
class SurfaceEvaluator;
}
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
    double spacing = 0.0; ///< finest grid spacing (m)
    bool settled = true;  ///< no transition running
};

/// Per-frame cost of the last frame (ms).
struct FrameTimings {
    double simulation = 0.0; ///< wind model step and surface evaluation
    double vtkUpdate = 0.0;  ///< poly data, colouring and chart data
};

/// Owns and advances the sea. Not thread-safe; the GUI thread owns it.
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

    /// Advances simulated time by wallDt (s) times the time scale unless paused; follows the
    /// scenario's wind schedule until the wind is set by hand.
    void advance(double wallDt);
    /// Evaluates the surface at the current time into the poly data.
    void updateSurface();

    /// Sets the wind by hand (speed (m/s) clamped to [0, 100], direction (rad)); starts a
    /// transition from the current state and stops following the schedule.
    void setWind(double speed, double direction);
    double windSpeed() const { return m_model->windSpeed(); }
    double windDirection() const { return m_model->direction(); }
    bool followingSchedule() const { return m_followSchedule; }

    /// Moves the viewpoint (m); the grid follows, each level snapped to twice its spacing.
    void moveViewpoint(double dx, double dz);
    void setViewpoint(double x, double z);
    double viewX() const { return m_viewX; }
    double viewZ() const { return m_viewZ; }

    /// Choppiness lambda in [0, 10]; throws std::invalid_argument otherwise.
    void setChoppiness(double lambda);
    double choppiness() const { return m_choppiness; }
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

    double time() const { return m_model->time(); }
    const core::WindModel& model() const { return *m_model; }
    const core::ViewGrid& grid() const { return *m_grid; }
    vis::SurfacePolyData& surface() { return *m_surface; }

    /// The scenario as loaded and edited; its wind schedule is the loaded one while it is followed,
    /// otherwise a single point with the current wind. What "Save scenario" writes.
    core::Scenario scenario() const;

    SeaInfo info() const;
    vis::SpectrumChartData spectrumChart() const;
    vis::AmplitudeChartData amplitudeChart() const;
    vis::HsHistoryData history() const;
    const FrameTimings& timings() const { return m_timings; }

    /// Seconds of history kept for the Hs strip chart.
    static constexpr double kHistorySeconds = 120.0;

private:
    void start(const core::Scenario& scenario);
    void applyWind(double speed, double direction, std::optional<double> speedChange);
    void rebuildGrid();
    void refreshSpectrumCurves();
    void recordHistory();

    core::Scenario m_scenario;
    std::unique_ptr<core::WindModel> m_model;
    std::unique_ptr<core::WindSchedule> m_schedule;
    std::unique_ptr<core::ViewGrid> m_grid;
    std::unique_ptr<core::SurfaceEvaluator> m_evaluator;
    std::unique_ptr<vis::SurfacePolyData> m_surface;
    bool m_followSchedule = true;
    double m_viewX = 0.0;
    double m_viewZ = 0.0;
    double m_gridWMax = 0.0; ///< band top the grid's automatic spacing was made for (rad/s)
    double m_choppiness = 1.0;
    int m_threads = 0;
    unsigned m_surfaceArrays = 0; ///< vis::SurfaceArray flags; set in the constructor
    double m_timeScale = 1.0;
    bool m_paused = false;
    double m_previousSpeed = -1.0;   ///< wind before the last change; < 0 when none
    vis::SpectrumChartData m_curves; ///< w, target, previous, band and peak of the current wind
    std::deque<double> m_historyT, m_historyHs, m_historyTarget;
    FrameTimings m_timings;
};

} // namespace seastate::app
