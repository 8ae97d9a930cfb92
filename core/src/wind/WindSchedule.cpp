// Wind schedules: steps and ramps between schedule points.
#include <seastate/core/common/Angles.h>
#include <seastate/core/wind/WindSchedule.h>

#include <algorithm>
#include <cmath>

namespace seastate::core {

WindSchedule::WindSchedule(std::vector<WindPoint> points) : m_points(std::move(points)) {
    validateWind(m_points);
}

std::size_t WindSchedule::segmentAt(double t) const {
    // The last point with time <= t (the first if none), by bisection: times increase strictly.
    // A NaN t compares false everywhere and gives the first point, as a linear scan would.
    const auto after = std::partition_point(m_points.begin() + 1, m_points.end(),
                                            [t](const WindPoint& p) { return p.time <= t; });
    const auto last = static_cast<std::size_t>(after - m_points.begin()) - 1;
    if (last + 1 < m_points.size() && m_points[last + 1].change == WindChange::Ramp &&
        t > m_points[last].time) {
        return last + 1; // inside a ramp toward the next point
    }
    return last;
}

WindState WindSchedule::at(double t) const {
    const std::size_t i = segmentAt(t);
    const WindPoint& p = m_points[i];
    if (p.change == WindChange::Ramp && t < p.time) {
        const WindPoint& q = m_points[i - 1];
        const double f = (t - q.time) / (p.time - q.time);
        return {q.speed + f * (p.speed - q.speed),
                wrapAngle(degToRad(q.directionDeg + f * (p.directionDeg - q.directionDeg)))};
    }
    return {p.speed, wrapAngle(degToRad(p.directionDeg))};
}

double WindSchedule::speedChangeAt(double t) const {
    const std::size_t i = segmentAt(t);
    return i == 0 ? 0.0 : std::abs(m_points[i].speed - m_points[i - 1].speed);
}

std::vector<double> WindSchedule::breakpoints() const {
    std::vector<double> times;
    for (std::size_t i = 1; i < m_points.size(); ++i) {
        if (m_points[i].change == WindChange::Ramp &&
            (times.empty() || times.back() != m_points[i - 1].time)) {
            times.push_back(m_points[i - 1].time);
        }
        times.push_back(m_points[i].time);
    }
    return times;
}

} // namespace seastate::core
