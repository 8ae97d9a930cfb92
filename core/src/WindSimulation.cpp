// The scenario loop: wind schedule -> wind model.
#include "Validate.h"

#include <seastate/core/WindSimulation.h>

#include <algorithm>
#include <cmath>

namespace seastate::core {
namespace {

SeaParams initialSea(const Scenario& scenario) {
    scenario.validate();
    const WindState wind = WindSchedule(scenario.wind).at(0.0);
    return scenario.seaParams(wind.speed, wind.direction);
}

} // namespace

WindSimulation::WindSimulation(const Scenario& scenario)
    : m_schedule(scenario.wind), m_model(initialSea(scenario), scenario.transition),
      m_breakpoints(m_schedule.breakpoints()) {
    if (scenario.sea.spectrum == SpectrumModel::Measured) {
        m_measured = scenario.measured;
    }
    while (m_nextBreakpoint < m_breakpoints.size() && m_breakpoints[m_nextBreakpoint] <= 0.0) {
        ++m_nextBreakpoint;
    }
}

void WindSimulation::applyWind() {
    const double t = m_time;
    const WindState wind = m_schedule.at(t);
    if (wind.speed != m_model.windSpeed() || wind.direction != m_model.direction()) {
        m_model.setWind(wind.speed, wind.direction, m_schedule.speedChangeAt(t));
    }
    if (!m_measured.records.empty()) {
        applyRecord();
    }
}

void WindSimulation::applyRecord() {
    // The record of the last schedule point at or before now (a record change is a step).
    const std::vector<WindPoint>& points = m_schedule.points();
    std::size_t last = 0;
    while (last + 1 < points.size() && points[last + 1].time <= m_time) {
        ++last;
    }
    const auto record = m_measured.find(points[last].record);
    if (record && record != m_model.currentSea().measured) {
        m_model.setRecord(record);
    }
}

void WindSimulation::advanceTo(double t, double maxStep) {
    detail::requirePositive("time step (s)", maxStep);
    if (!std::isfinite(t) || t < time()) {
        detail::fail("end time (s)", "finite and >= the current time", t);
    }
    while (time() < t) {
        double end = std::min(t, time() + maxStep);
        if (m_nextBreakpoint < m_breakpoints.size()) {
            end = std::min(end, m_breakpoints[m_nextBreakpoint]);
        }
        // A remainder below a nanosecond would be a rounding artefact of t = n dt: finish there.
        if (t - end < 1e-9 * std::max(1.0, t)) {
            end = std::max(end, t);
        }
        m_model.step(end - m_time);
        m_time = end; // exactly the breakpoint or the end time, not a sum of steps
        while (m_nextBreakpoint < m_breakpoints.size() &&
               m_breakpoints[m_nextBreakpoint] <= m_time) {
            ++m_nextBreakpoint;
        }
        applyWind();
    }
}

} // namespace seastate::core
