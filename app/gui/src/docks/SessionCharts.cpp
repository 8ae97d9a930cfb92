// Adapting the session's record to the chart overlays.
#include <seastate/app/gui/docks/SessionCharts.h>
#include <seastate/core/common/Angles.h>

namespace seastate::app {

vis::SpectrumChartData spectrumChartOf(const core::SpectrumCurves& curves) {
    vis::SpectrumChartData data;
    data.w = curves.w;
    data.target = curves.target;
    data.previous = curves.previous;
    data.cells.reserve(curves.live.size());
    for (const core::EffectiveSpectrumPoint& p : curves.live) {
        data.cells.push_back({p.w - 0.5 * p.dw, p.w + 0.5 * p.dw, p.density});
    }
    data.bandMin = curves.bandMin;
    data.bandMax = curves.bandMax;
    data.peak = curves.peak;
    data.hs = curves.hs;
    data.hsTarget = curves.hsTarget;
    data.tp = curves.tp;
    return data;
}

vis::AmplitudeChartData amplitudeChartOf(const core::WindModel& model) {
    vis::AmplitudeChartData data;
    const auto& components = model.components();
    data.w.reserve(components.size());
    for (const core::LiveComponent& c : components) {
        data.id.push_back(c.id);
        data.w.push_back(c.wave.w);
        data.theta.push_back(c.wave.theta);
        data.k.push_back(c.wave.k);
        data.relative.push_back(core::wrapAngle(c.wave.theta - model.direction()));
        data.dw.push_back(c.wave.dw);
        data.amplitude.push_back(c.wave.amplitude);
        data.target.push_back(c.target);
    }
    return data;
}

vis::HsHistoryData historyChartOf(const std::deque<core::HsSample>& history, double seconds) {
    vis::HsHistoryData data;
    const double from = history.empty() ? 0.0 : history.back().t - seconds;
    for (const core::HsSample& s : history) {
        if (s.t >= from) {
            data.t.push_back(s.t);
            data.hs.push_back(s.hs);
            data.hsTarget.push_back(s.hsTarget);
        }
    }
    return data;
}

} // namespace seastate::app
