// The timeline's arithmetic (TimelineScale.h).
#include <seastate/app/gui/docks/TimelineScale.h>

#include <algorithm>
#include <cmath>

namespace seastate::app {

TimelineScale::TimelineScale(double t, double end) {
    const double reach = std::isnan(end) ? 0.0 : end;
    m_end = std::clamp(std::max(reach, t), 0.0, kMaxEnd); // a NaN t leaves max(reach, t) at reach
    m_lastTick = static_cast<int>(std::ceil(m_end / kTick - kTickSnap));
    m_tick = t > 0.0 ? static_cast<int>(std::lround(std::min(t, m_end) / kTick)) : 0;
    m_tick = std::clamp(m_tick, 0, m_lastTick);
}

double TimelineScale::timeOf(int tick) {
    return tick * kTick;
}

double TimelineScale::stepped(double shown, double by) {
    return std::max(0.0, shown + by);
}

} // namespace seastate::app
