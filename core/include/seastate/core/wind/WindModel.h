// The wind model of seed paper section 3.2: a pool of wave components whose amplitudes move toward
// the amplitudes a new wind asks for, with new components growing from zero and unneeded ones
// decaying and being removed.
#pragma once

#include <seastate/core/session/Scenario.h>
#include <seastate/core/spectra/SeaParams.h>
#include <seastate/core/spectra/WaveComponent.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace seastate::core {

/// One live component: its identity, its wave (wave.amplitude is the current a) and where it goes.
struct LiveComponent {
    std::uint64_t id = 0; ///< unique within a model, increasing in order of creation
    WaveComponent wave;   ///< w, theta, k, phase, dw, dtheta and the current amplitude a (m)
    double target = 0.0;  ///< a', the amplitude the current wind asks for (m)
    double rate = 0.0;    ///< paper, synchronized: |da/dt| while a differs from the target (m/s)
    double relaxationRate = 0.0; ///< relaxation: 1 / tau, a - a' decays as exp(-t / tau) (1/s)
    bool dying = false; ///< outside the current wind's band or directions: removed once a = 0
    /// The direction interval it represents, relative to theta (rad): its cell
    /// [-dtheta/2, dtheta/2), or less for a cell created next to kept cells that overlap it.
    double ownedLow = 0.0;
    double ownedHigh = 0.0;
};

/// Integral state of the pool at one moment.
struct WindModelDiagnostics {
    double time = 0.0;           ///< (s)
    double windSpeed = 0.0;      ///< current wind (m/s)
    double direction = 0.0;      ///< current wind direction (rad)
    double variance = 0.0;       ///< sum a^2 / 2 (m^2)
    double targetVariance = 0.0; ///< sum a'^2 / 2 (m^2)
    double hs = 0.0;             ///< 4 sqrt(variance) (m)
    double hsTarget = 0.0;       ///< 4 sqrt(targetVariance) (m)
    double energy = 0.0;         ///< rho g variance (J/m^2), rho = kSeaWaterDensity
    double targetEnergy = 0.0;   ///< rho g targetVariance (J/m^2)
    int componentCount = 0;      ///< live components, dying ones included
    int dyingCount = 0;          ///< components decaying toward removal
    bool settled = false;        ///< every amplitude equals its target and none is dying
};

/// Distance from the target (m) below which a relaxing amplitude takes its target.
inline constexpr double kSettleTolerance = 1e-10;

/// Energy growth rate of a wave component under wind (1/s), Plant (1982), J. Geophys. Res. 87(C3)
/// 1961-1967: gamma = beta (u* / c)^2 w with beta = 0.04, c = w / k the phase speed, and the
/// friction velocity u* = sqrt(C_D) U from the drag coefficient of Large and Pond (1981),
/// C_D = 1.2e-3 for U < 11 m/s and (0.49 + 0.065 U) 1e-3 above (fitted for U up to 25 m/s; SeaState
/// extrapolates). windSpeed U (m/s) >= 0, w (rad/s) > 0, k (rad/m) > 0.
double windInputRate(double windSpeed, double w, double k);

/// The component pool. Starts in the steady state of a sea (buildComponents); setWind() retargets
/// (paper section 3.2, cases 1 to 3, extended to direction changes), step() advances amplitudes.
///
/// On setWind(u2, W2): a component whose w lies in u2's band [w_min, w_max) and whose direction is
/// within +-pi/2 of W2 keeps its identity and phase and gets the target of eq. 6 under u2 at its
/// own (w, theta, dw) over the direction interval it represents; every other one gets target 0 and
/// is removed once it reaches 0; each cell of u2's own grid (table band, eq. 7 directions) whose
/// centre lies inside no kept component's cell (the part it represents) is created with a = 0 and
/// a phase drawn from the seed, representing the directions of its cell that kept cells leave
/// uncovered (so that no direction counts twice after a turn). A retarget never slows a component
/// that keeps moving the same way: its rate becomes the larger of the old and the new. Rates:
///  - Paper (eqs. 8, 9, with magnitudes): kept and new components move at
///    max(|u2 - u1|, 1 m/s) da0, dying ones decay at da0 (1 m/s of wind change per unit).
///    The floor of 1 m/s gives a pure direction change (|u2 - u1| = 0) a finite duration.
///  - Synchronized: the same duration as the paper's slowest component, but every component moves
///    at |a' - a| / duration, so all arrive together.
///  - Relaxation: a - a' decays as exp(-t / tau) with 1 / tau = speedup gamma / 2, gamma the wind
///    input rate of windInputRate() for the new wind (at least 1 m/s) at the component's
///    frequency: high frequencies respond in minutes, the peak in hours (at speedup 1). Within
///    kSettleTolerance of the target an amplitude takes the target.
/// Amplitudes never overshoot the target and never go below 0 (linearly in the first two modes).
class WindModel {
public:
    /// Starts steady in `sea` (its wind, band, directions, seed). Throws std::invalid_argument for
    /// invalid sea or transition parameters (rate must be finite and > 0).
    WindModel(const SeaParams& sea, const TransitionParams& transition);

    /// Retargets to the wind (speed (m/s) in [0, 100], direction (rad)) from the current state.
    /// speedChange (m/s) is the |u2 - u1| the paper's rates use; by default the difference from the
    /// current speed. Throws std::invalid_argument for an out-of-range speed. Costs
    /// O(N log N) in the pool size N (the kept cells are indexed by direction and frequency). A
    /// measured sea only records the speed (for relaxation rates): its record, not the wind, sets
    /// its components.
    void setWind(double speed, double direction);
    void setWind(double speed, double direction, double speedChange);

    /// Measured seas (SeaParams::measured): retargets to another record, the same rule as a wind
    /// change. The sea's cells (the record's frequencies x 2m directions around the sea's
    /// direction) are matched by frequency and direction: matched components approach the new
    /// record's amplitude, unmatched ones decay and are removed, cells the new record has and the
    /// pool lacks are created at a = 0 with the phase the record's steady set gives them, so a
    /// finished change is the new record's steady sea. Paper rates with |u2 - u1| taken as the
    /// 1 m/s floor (records carry no wind): approach and decay at da0; synchronized and
    /// relaxation as for a wind change (relaxation with the current wind speed).
    /// Throws std::invalid_argument when the sea is not measured or the record is invalid.
    void setRecord(std::shared_ptr<const MeasuredSpectrum> record);

    /// Advances every amplitude by dt (s), dt >= 0 and finite, and removes dead components.
    void step(double dt);

    double time() const { return m_time; }
    double windSpeed() const { return m_speed; }
    double direction() const { return m_direction; }
    const TransitionParams& transition() const { return m_transition; }
    /// The sea parameters of the current wind (the steady state the pool tends to).
    SeaParams currentSea() const;

    const std::vector<LiveComponent>& components() const { return m_components; }
    /// The live components as plain waves (for evaluators and the effective spectrum).
    std::vector<WaveComponent> waves() const;
    WindModelDiagnostics diagnostics() const;

private:
    /// Relaxation and synchronized rates after a retarget (rates hold the paper's meanwhile).
    void applyModeRates(double speed);

    SeaParams m_sea; ///< everything but the wind stays fixed (and, measured, the record)
    TransitionParams m_transition;
    PhaseSource m_phases;
    PhaseSource m_frequencies; ///< in-bin frequency draws (FrequencySampling::Random)
    std::uint64_t m_nextId = 0;
    double m_time = 0.0;
    double m_speed = 0.0;
    double m_direction = 0.0;
    std::vector<LiveComponent> m_components;
};

} // namespace seastate::core
