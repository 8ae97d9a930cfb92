// The charts' hit tests and the components' readouts.
#include <seastate/core/common/Angles.h>
#include <seastate/vis/charts/ChartPicking.h>
#include <seastate/vis/charts/DirectionChart.h>

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkVector.h>

#include <cmath>
#include <cstdio>
#include <limits>

namespace seastate::vis {
namespace {

using core::kPi;

// The pixel of `value` along `axis` (component `dim` of its end points), linear between them.
double axisPixel(vtkAxis* axis, int dim, double value) {
    const double p1 = axis->GetPoint1()[dim];
    const double p2 = axis->GetPoint2()[dim];
    const double lo = axis->GetMinimum();
    const double hi = axis->GetMaximum();
    if (!(hi > lo)) {
        return p1;
    }
    return p1 + (value - lo) / (hi - lo) * (p2 - p1);
}

double degrees(double radians) {
    return std::fmod(std::fmod(radians * 180.0 / kPi, 360.0) + 360.0, 360.0);
}

} // namespace

std::array<double, 2> chartPixel(vtkChartXY* chart, double x, double y) {
    return {axisPixel(chart->GetAxis(vtkAxis::BOTTOM), 0, x),
            axisPixel(chart->GetAxis(vtkAxis::LEFT), 1, y)};
}

int nearestPoint(vtkChartXY* chart, const std::vector<std::array<double, 2>>& points, double px,
                 double py, double radius) {
    int best = -1;
    double bestDistance = radius * radius;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const std::array<double, 2> p = chartPixel(chart, points[i][0], points[i][1]);
        const double d = (p[0] - px) * (p[0] - px) + (p[1] - py) * (p[1] - py);
        if (d <= bestDistance) {
            bestDistance = d;
            best = static_cast<int>(i);
        }
    }
    return best;
}

int pickAmplitudeComponent(const ChartOverlays& charts, double px, double py) {
    if (!charts.amplitudesVisible()) {
        return -1;
    }
    const AmplitudeChartData& data = charts.amplitudes();
    std::vector<std::array<double, 2>> points(data.w.size());
    for (std::size_t c = 0; c < points.size(); ++c) {
        points[c] = {amplitudeChartX(data.w[c], data.dw[c], data.relative[c]), data.amplitude[c]};
    }
    return nearestPoint(charts.amplitudeChart(), points, px, py, kPickRadius);
}

int pickDirectionComponent(const DirectionChart& chart, double px, double py) {
    const AmplitudeChartData& data = chart.data();
    std::vector<std::array<double, 2>> points(data.w.size());
    for (std::size_t c = 0; c < points.size(); ++c) {
        points[c] = DirectionChart::position(data, c);
    }
    return nearestPoint(chart.chart(), points, px, py, kPickRadius);
}

std::string describeComponent(const AmplitudeChartData& data, std::size_t c) {
    const ComponentState state = componentState(data.amplitude[c], data.target[c]);
    char text[256];
    std::snprintf(text, sizeof text,
                  "component id %llu\nw %.3f rad/s\ntheta %.1f deg\namplitude %.4g m\ntarget %.4g "
                  "m\n%s",
                  c < data.id.size() ? static_cast<unsigned long long>(data.id[c]) : 0ULL,
                  data.w[c], c < data.theta.size() ? degrees(data.theta[c]) : std::nan(""),
                  data.amplitude[c], data.target[c], kStateLabels[static_cast<std::size_t>(state)]);
    return text;
}

} // namespace seastate::vis
