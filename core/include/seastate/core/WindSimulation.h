// A scenario's wind schedule driving a wind model through time: the one loop the CLI, the export
// and the GUI share, so that they all see the same transition.
#pragma once

#include <seastate/core/Scenario.h>
#include <seastate/core/WindModel.h>
#include <seastate/core/WindSchedule.h>

#include <vector>

namespace seastate::core {

/// Runs a scenario's wind model from t = 0, where the sea is steady in the schedule's first wind.
class WindSimulation {
public:
    /// Throws std::invalid_argument (ScenarioValueError) when the scenario does not validate.
    explicit WindSimulation(const Scenario& scenario);

    /// Advances to time t (s) >= time() in steps of at most maxStep (s) > 0. Steps end exactly at
    /// the schedule's breakpoints, so a wind change happens at its time whatever the step; after
    /// each step the wind of the schedule at the step's end is applied (during a ramp, every step).
    /// Throws std::invalid_argument for t < time() or maxStep <= 0.
    void advanceTo(double t, double maxStep);

    /// Simulated time (s); exact at breakpoints and at the times passed to advanceTo.
    double time() const { return m_time; }
    const WindModel& model() const { return m_model; }
    const WindSchedule& schedule() const { return m_schedule; }

private:
    /// Applies the schedule's wind at the current time when it differs from the model's (and,
    /// for a measured scenario, its record).
    void applyWind();
    /// Measured scenarios: sets the record of the schedule point in effect if it changed.
    void applyRecord();

    WindSchedule m_schedule;
    WindModel m_model;
    std::vector<double> m_breakpoints;
    MeasuredSource m_measured; ///< the records of a measured scenario (empty otherwise)
    std::size_t m_nextBreakpoint = 0;
    double m_time = 0.0;
};

} // namespace seastate::core
