// One simulation of a scenario that every view steps the same way: the GUI, `seastate run` and
// the GUI's export. It holds the wind schedule, the user's timed wind edits, the wind model, the
// view grid around the viewpoint, the evaluator and the live diagnostics (DESIGN.md section 8).
#pragma once

#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/core/session/Scenario.h>
#include <seastate/core/session/SessionEdits.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/core/spectra/SeaStateTable.h>
#include <seastate/core/spectra/Spectrum.h>
#include <seastate/core/wind/WindModel.h>
#include <seastate/core/wind/WindSchedule.h>

#include <memory>
#include <optional>
#include <vector>

namespace seastate::core {

/// Edits closer than this in simulated time (s) to the previous edit form one run, and a run is
/// one wind change from the wind before its first edit to the wind of its last (docs/wind-model.md
/// says why 1 s: a keyboard's auto-repeat delay and typing "14" into a spin box both fit).
inline constexpr double kEditRunWindow = 1.0;

/// Default longest wind-model step (s): schedule ramps and the GUI are followed to 50 ms.
inline constexpr double kDefaultSessionStep = 0.05;

struct SessionParams {
    /// Longest wind-model step (s), in (0, 1e9]. Steps end at multiples of maxStep,
    /// at schedule breakpoints and at edit times, whatever times advanceTo is called with.
    double maxStep = kDefaultSessionStep;
    double editRunWindow = kEditRunWindow; ///< (s), in limits::kEditWindow
    EvaluatorParams evaluator;             ///< threads and choppiness of the surface evaluator
    /// With an automatic spacing (grid.spacing 0): whether the spacing follows the sea, re-chosen
    /// as it grows or calms (seaSpacing, with kSpacingHysteresis). False keeps one spacing for
    /// the whole session, fine enough for every wind of the schedule (what a grid whose vertices
    /// must stay in place, `seastate run --fixed-grid`, needs).
    bool gridFollowsSea = true;

    /// Horizon levels of grid() beyond the scenario's levels (ViewGridParams::horizonLevels),
    /// in [0, kMaxHorizonLevels]; fewer when the scenario's levels leave no room (at most 16 in
    /// all). A view's far field: 0 for a run, so an export holds the scenario's grid.
    int horizonLevels = 0;
};

/// The highest band frequency (rad/s) of a scenario's winds (or records): what the automatic grid
/// spacing of a session whose grid does not follow the sea is made for from t = 0.
double highestSimulatedFrequency(const Scenario& scenario);

/// A scenario's sea from t = 0, steady in the schedule's first wind.
///
/// The wind follows the schedule until the first edit; from the first edit on it is the user's
/// (the schedule no longer applies). A run of edits (each within editRunWindow of the previous)
/// is one change: when an edit joins a run, the model is taken back to its state at the run's
/// first edit, the run's latest wind is applied there with the paper's |u2 - u1| of the whole run,
/// and the model is stepped again to now. So once a run is over, the sea is the one a single edit
/// to its final wind at its first edit's time would give (to rounding of the step ends).
///
/// The model is stepped on a fixed grid (multiples of maxStep, schedule breakpoints, edit times);
/// a time between grid points is shown by a copy stepped from the last grid point. So the state
/// at time t is a pure function of (scenario, params, edits), whatever times advanceTo was called
/// with: replay() gives a session that reproduces it bit for bit. Not thread-safe.
///
/// The edits (the scenario's `edits`, then those made by setWind and setViewpoint) are applied as
/// the session reaches their times. An edit made after the session went back in time (a replay
/// advanced to an earlier time) rewrites the session from then on: later edits are dropped.
class SeaSession {
public:
    /// Throws std::invalid_argument (ScenarioValueError) when the scenario, its edits included,
    /// does not validate, std::invalid_argument for params out of range.
    explicit SeaSession(const Scenario& scenario, const SessionParams& params = {});

    /// Advances to time t (s), finite and >= time(). Throws std::invalid_argument otherwise.
    void advanceTo(double t);

    /// Records an edit at time(): the wind from now on. The one check of a wind set by hand:
    /// speed (m/s) clamped to limits::kWindSpeed, direction (rad) wrapped. Throws
    /// std::invalid_argument for a non-finite value. Drops the edits later than now.
    void setWind(double speed, double direction);
    /// Every wind edit, applied or not yet reached, in time order.
    const std::vector<WindEdit>& edits() const { return m_scenario.edits.wind; }
    /// Every viewpoint edit, applied or not yet reached, in time order.
    const std::vector<ViewpointEdit>& viewpointEdits() const { return m_scenario.edits.viewpoint; }
    /// Whether an edit (wind or viewpoint) lies later than now: what an edit now would drop.
    bool hasEditsAfterNow() const;
    /// The model just before the first edit of the latest run of edits (null before any edit):
    /// the sea, and the wind, that the change by hand started from.
    const WindModel* runStart() const { return m_runStart ? &*m_runStart : nullptr; }
    /// Whether the wind still follows the schedule (no edit applied yet).
    bool followingSchedule() const { return m_appliedEdits == 0; }

    /// A new session of the same scenario, params and edits at t = 0: advanced to any t it equals
    /// this one at t bit for bit (amplitudes, components, viewpoint, surface).
    SeaSession replay() const;

    /// Records a viewpoint edit at time() (m, in limits::kViewpoint; throws std::invalid_argument
    /// otherwise): from now on the viewpoint stays where the user puts it instead of following
    /// the scenario's path. A second move at the same time replaces the first. Drops the edits
    /// later than now.
    void setViewpoint(double x, double z);
    bool viewpointSetByUser() const { return m_userView; }
    /// Holds the viewpoint at (x, m; z, m; in limits::kViewpoint, std::invalid_argument
    /// otherwise) at every time, whatever the scenario's path and the viewpoint edits say: an
    /// export's fixed grid. Not an edit (no edit is dropped); replay() keeps it.
    void holdViewpoint(double x, double z);
    double viewX() const { return m_viewX; }
    double viewZ() const { return m_viewZ; }

    /// Replaces the evaluator (threads, choppiness); throws std::invalid_argument like
    /// SurfaceEvaluator's constructor, keeping the current one.
    void setEvaluator(const EvaluatorParams& params);
    const EvaluatorParams& evaluatorParams() const { return m_params.evaluator; }

    /// Evaluates the surface at time() on grid() into `out` (see SurfaceEvaluator::evaluateGrid).
    void evaluate(unsigned fields, const SurfaceOutput& out);

    double time() const { return m_time; }
    /// The scenario with every edit so far (scenario().edits): what a saved session holds.
    const Scenario& scenario() const { return m_scenario; }
    const SessionParams& params() const { return m_params; }
    /// The wind model at time().
    const WindModel& model() const { return m_shown ? *m_shown : m_model; }
    /// The live components of model() as plain waves, as evaluate() uses them.
    const std::vector<WaveComponent>& waves() const { return m_waves; }
    /// The grid around the viewpoint; rebuilt only when the viewpoint moves to another snapped
    /// position or the automatic spacing is re-chosen (gridSpacing()). gridGeneration() counts
    /// the builds.
    /// Built on first use, so that a run can check its memory before the grid takes its share.
    /// Throws std::invalid_argument when the grid settings give no valid grid.
    const ViewGrid& grid() const;
    unsigned long long gridGeneration() const;
    /// The finest spacing of grid() at time() (m): the scenario's when it sets one; otherwise the
    /// automatic spacing, which follows the sea when params().gridFollowsSea. It is re-chosen
    /// only on the step grid (with the model), so a replay has the same spacing at every time.
    double gridSpacing() const;
    /// The time (s) the current automatic spacing was chosen (0 when it never changed).
    double gridSpacingTime() const { return m_spacingTime; }
    /// How many times the automatic spacing has been re-chosen since t = 0.
    int gridSpacingChanges() const { return m_spacingChanges; }
    /// The peak wavelength (m) the automatic spacing follows at time(): the longer of the current
    /// wind's (or record's) steady sea and the live components' sea (livePeakFrequency), with
    /// the sea's depth; 0 for a calm sea.
    double peakWavelength() const;
    /// Side of the grid's outer square (m), M d 2^(L-1).
    double gridSide() const;

    /// The live state of the pool (Hs now and target, energy, counts) at time().
    WindModelDiagnostics diagnostics() const { return model().diagnostics(); }
    /// The current wind's sea against its spectrum: Hs of the full spectrum and of the band,
    /// peak and mean periods, with the live components' variance, energy and steepness.
    SeaDiagnostics seaDiagnostics() const;
    /// S(w) of the current wind (or record).
    const Spectrum& spectrum() const { return *m_spectrum; }
    /// The simulated band of the current wind, or the edges of the current record's bins (dw 0:
    /// the bins are uneven; count is the number of bins).
    const FrequencyBand& band() const { return m_band; }

private:
    void commitTo(double t);
    double nextCommitPoint() const;
    void stepModel(WindModel& model, double& time, double to) const;
    void applySchedule();
    void applyEdit(std::size_t n);
    void refreshShown();
    void refreshWind();
    void refreshViewpoint();
    void dropEditsAfterNow();
    void refreshGrid() const;
    bool followsSea() const;
    void followSea();
    double wantedSpacing(const WindModel& model);

    Scenario m_scenario;
    SessionParams m_params;
    WindSchedule m_schedule;
    std::vector<double> m_breakpoints;
    std::size_t m_nextBreakpoint = 0;
    std::size_t m_appliedEdits = 0; ///< of m_scenario.edits.wind
    WindModel m_model;              ///< on the step grid, at m_modelTime
    double m_modelTime = 0.0;
    std::optional<WindModel> m_shown;    ///< m_model stepped to m_time when that is off the grid
    std::optional<WindModel> m_runStart; ///< the model just before the current run's first edit
    double m_runTime = 0.0;              ///< its time (s)
    double m_time = 0.0;
    std::vector<WaveComponent> m_waves;
    // The current wind's spectrum and band, remade when the wind or record changes.
    std::unique_ptr<Spectrum> m_spectrum;
    FrequencyBand m_band;
    double m_spectrumSpeed = -1.0;
    const void* m_spectrumRecord = nullptr;
    // Viewpoint and grid.
    bool m_userView = false;
    std::optional<ViewpointSettings::Position> m_held; ///< holdViewpoint's position
    double m_viewX = 0.0;
    double m_viewZ = 0.0;
    double m_gridWMax = 0.0;    ///< highest band frequency of the winds so far (rad/s)
    double m_spacing = 0.0;     ///< automatic spacing (m) that follows the sea
    double m_spacingTime = 0.0; ///< when m_spacing was chosen (s)
    int m_spacingChanges = 0;
    // The spacing state before the last followSea() and the model time it ran at: a second call
    // at the same time (an edit applied at a step end) starts again from it, as a replay would.
    double m_followedAt = -1.0;
    double m_spacingBefore = 0.0;
    double m_spacingTimeBefore = 0.0;
    int m_spacingChangesBefore = 0;
    // The steady sea of the committed model's wind (or record): its highest band frequency
    // (rad/s) and peak wavelength (m), for the wind speed and record they were made for.
    double m_steadySpeed = -1.0;
    const void* m_steadyRecord = nullptr;
    double m_steadyWMax = 0.0;
    double m_steadyWavelength = 0.0;
    mutable std::optional<ViewGrid> m_grid; // a cache of (viewpoint, spacing)
    mutable unsigned long long m_gridGeneration = 0;
    std::unique_ptr<SurfaceEvaluator> m_evaluator;
};

} // namespace seastate::core
