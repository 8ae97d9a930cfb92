// The spectrum chart's x axis: w, f or T, and the density on each.
#include <seastate/vis/charts/SpectrumAxis.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace seastate::vis {
namespace {
constexpr double kTwoPi = 6.28318530717958647692;
} // namespace

double spectrumAxisValue(SpectrumAxis axis, double w) {
    switch (axis) {
    case SpectrumAxis::AngularFrequency:
        return w;
    case SpectrumAxis::Frequency:
        return w / kTwoPi;
    case SpectrumAxis::Period:
        return w > 0.0 ? kTwoPi / w : std::numeric_limits<double>::infinity();
    }
    return w;
}

double spectrumAxisDensity(SpectrumAxis axis, double sw) {
    return axis == SpectrumAxis::AngularFrequency ? sw : kTwoPi * sw;
}

std::string spectrumAxisTitle(SpectrumAxis axis) {
    switch (axis) {
    case SpectrumAxis::AngularFrequency:
        return "w (rad/s)";
    case SpectrumAxis::Frequency:
        return "f (Hz)";
    case SpectrumAxis::Period:
        return "T (s)";
    }
    return "w (rad/s)";
}

std::string spectrumDensityTitle(SpectrumAxis axis) {
    return axis == SpectrumAxis::AngularFrequency ? "S (m^2 s/rad)" : "S (m^2/Hz)";
}

namespace {

/// The outline of the cells on the period axis: its corners in reverse order, each at T = 2 pi / w.
StepOutline outlineOnPeriods(const StepOutline& steps, double scale) {
    StepOutline out;
    for (std::size_t i = steps.x.size(); i-- > 0;) {
        if (steps.x[i] > 0.0) {
            out.x.push_back(kTwoPi / steps.x[i]);
            out.y.push_back(scale * steps.y[i]);
        }
    }
    return out;
}

} // namespace

SpectrumOnAxis spectrumOnAxis(const SpectrumChartData& data, SpectrumAxis axis) {
    SpectrumOnAxis out;
    const bool period = axis == SpectrumAxis::Period;
    const double scale = spectrumAxisDensity(axis, 1.0);
    const auto sample = [&](std::size_t i) {
        out.x.push_back(spectrumAxisValue(axis, data.w[i]));
        out.target.push_back(i < data.target.size() ? scale * data.target[i] : 0.0);
        if (!data.previous.empty()) {
            out.previous.push_back(i < data.previous.size() ? scale * data.previous[i] : 0.0);
        }
        out.live.push_back(scale * cellDensityAt(data.cells, data.w[i]));
    };
    for (std::size_t n = 0; n < data.w.size(); ++n) {
        const std::size_t i = period ? data.w.size() - 1 - n : n;
        if (!period || data.w[i] > 0.0) {
            sample(i);
        }
    }
    const StepOutline steps = spectrumSteps(data.cells);
    if (period) {
        out.steps = outlineOnPeriods(steps, scale);
    } else {
        out.steps = steps;
        for (double& x : out.steps.x) {
            x = spectrumAxisValue(axis, x);
        }
        for (double& y : out.steps.y) {
            y *= scale;
        }
    }
    const double a = spectrumAxisValue(axis, data.bandMin);
    const double b = spectrumAxisValue(axis, data.bandMax);
    out.bandLow = std::min(a, b);
    out.bandHigh = std::max(a, b);
    out.peak = data.peak > 0.0 ? spectrumAxisValue(axis, data.peak) : 0.0;
    if (period) {
        const double longest = data.bandMin > 0.0 ? out.bandHigh
                               : out.x.empty()    ? 0.0
                                                  : out.x.back();
        out.xTop = std::isfinite(longest) && longest > 0.0 ? 1.25 * longest : 1.0;
    } else {
        out.xTop = out.x.empty() || !(out.x.back() > 0.0) ? 1.0 : out.x.back();
    }
    return out;
}

} // namespace seastate::vis
