// The wind of a scenario as a function of time: steps and linear ramps between schedule points.
#pragma once

#include <seastate/core/session/Scenario.h>

#include <vector>

namespace seastate::core {

/// The wind at one moment.
struct WindState {
    double speed = 0.0;     ///< at 19.5 m (m/s)
    double direction = 0.0; ///< direction the wind blows toward, from +x toward +z (rad)
};

/// A wind schedule. Before the first point the wind is the first point's; a step point holds its
/// values from its time on; a ramp point is reached linearly from the previous point (speed and
/// direction in the numbers given, so 350 -> 370 deg turns through 0). Immutable.
class WindSchedule {
public:
    /// Throws std::invalid_argument (ScenarioValueError) for an empty schedule, more than
    /// kMaxWindPoints points, times not increasing, speeds outside [0, 100] m/s or a ramp as
    /// first point (validateWind).
    explicit WindSchedule(std::vector<WindPoint> points);

    /// The wind at time t (s); O(log n) in the number of points, as is speedChangeAt.
    WindState at(double t) const;
    /// The magnitude of the speed change |u2 - u1| (m/s) of the schedule segment that sets the wind
    /// at t: the step into the last point at or before t, or the ramp t lies in; 0 before the
    /// second point. The paper's rates (eqs. 8, 9) scale with it.
    double speedChangeAt(double t) const;
    /// Times (s) where the wind jumps or a ramp starts or ends, in increasing order: a simulation
    /// splits its steps there so that changes happen at their exact time.
    std::vector<double> breakpoints() const;
    const std::vector<WindPoint>& points() const { return m_points; }

private:
    /// Index of the point whose segment sets the wind at t (see speedChangeAt).
    std::size_t segmentAt(double t) const;
    std::vector<WindPoint> m_points;
};

} // namespace seastate::core
