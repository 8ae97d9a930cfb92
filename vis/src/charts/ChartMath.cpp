// Round ticks and the step outline of the effective spectrum.
#include <seastate/vis/charts/ChartMath.h>

#include <vtkAxis.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace seastate::vis {

double niceStep(double span, int maxIntervals) {
    if (!(span > 0.0) || !std::isfinite(span) || maxIntervals < 1) {
        return 1.0;
    }
    // vtkAxis::NiceNumber(f, true) takes the step's leading factor f in [1, 10) to the least of
    // 1, 2, 5 or 10 at or above it, as vtkAxis's own ticks do. A relative slack of 1e-9 keeps an
    // exact multiple that division left a hair above it (0.3 / 3 = 0.10000000000000002) from
    // moving up a step.
    const double raw = span / maxIntervals * (1.0 - 1e-9);
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    return vtkAxis::NiceNumber(raw / decade, true) * decade;
}

std::vector<double> niceTicks(double lo, double hi, int maxIntervals, bool inside) {
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) {
        return std::isfinite(lo) ? std::vector<double>{lo} : std::vector<double>{};
    }
    const double step = niceStep(hi - lo, maxIntervals);
    const double slack = 1e-9 * step;
    auto first = static_cast<long long>(std::floor((lo + slack) / step));
    auto last = static_cast<long long>(std::ceil((hi - slack) / step));
    if (inside) {
        first = static_cast<long long>(std::ceil((lo - slack) / step));
        last = static_cast<long long>(std::floor((hi + slack) / step));
    }
    std::vector<double> ticks;
    for (long long k = first; k <= last; ++k) {
        const double value = static_cast<double>(k) * step;
        ticks.push_back(k == 0 ? 0.0 : value); // no -0
    }
    return ticks;
}

std::vector<double> decadeTicks(double lo, double hi) {
    if (!(lo > 0.0) || !std::isfinite(hi) || !(hi > lo)) {
        return {};
    }
    std::vector<double> ticks;
    const auto first = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    const auto last = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
    for (int k = first; k <= last; ++k) {
        ticks.push_back(std::pow(10.0, k));
    }
    return ticks;
}

StepOutline spectrumSteps(const std::vector<SpectrumCell>& cells) {
    // A sweep over the cells' edges: +density where a cell starts, -density where it ends.
    std::vector<std::pair<double, double>> events;
    events.reserve(2 * cells.size());
    for (const SpectrumCell& c : cells) {
        if (c.high > c.low) {
            events.emplace_back(c.low, c.density);
            events.emplace_back(c.high, -c.density);
        }
    }
    std::sort(events.begin(), events.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    StepOutline out;
    double level = 0.0;
    std::size_t i = 0;
    while (i < events.size()) {
        const double x = events[i].first;
        // Edges closer than 1e-9 relative are one edge (cells of one grid meet end to end).
        double next = level;
        while (i < events.size() && events[i].first - x <= 1e-9 * std::max(1.0, std::abs(x))) {
            next += events[i].second;
            ++i;
        }
        if (std::abs(next) < 1e-12 * std::max(1.0, std::abs(level))) {
            next = 0.0; // a cell that ended leaves no rounding residue
        }
        if (next != level || out.x.empty()) {
            out.x.push_back(x);
            out.y.push_back(level);
            out.x.push_back(x);
            out.y.push_back(next);
            level = next;
        }
    }
    return out;
}

double cellDensityAt(const std::vector<SpectrumCell>& cells, double w) {
    double sum = 0.0;
    for (const SpectrumCell& c : cells) {
        if (c.low <= w && w < c.high) {
            sum += c.density;
        }
    }
    return sum;
}

std::string hsSummary(const SpectrumChartData& data) {
    char text[120];
    if (data.tp > 0.0) {
        std::snprintf(text, sizeof text, "Hs %.2f m of %.2f, Tp %.1f s", data.hs, data.hsTarget,
                      data.tp);
    } else {
        std::snprintf(text, sizeof text, "Hs %.2f m of %.2f, calm", data.hs, data.hsTarget);
    }
    return text;
}

} // namespace seastate::vis
