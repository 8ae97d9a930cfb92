// Which component a pixel of a chart shows, and the text that describes it: the hover readouts
// of the amplitude and directional charts. The hit test maps data to pixels with the chart's own
// axes (as placed by its last rendering), so it works on charts drawn from cached layers too.
#pragma once

#include <seastate/vis/charts/ChartOverlays.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

class vtkChartXY;

namespace seastate::vis {

class DirectionChart;

/// The pixel (scene coordinates, origin bottom left) at which `chart` draws the data point
/// (x, y), from its bottom and left axes' end points and ranges after its last rendering.
std::array<double, 2> chartPixel(vtkChartXY* chart, double x, double y);

/// The index of the data point of `points` that `chart` draws nearest pixel (px, py), if within
/// `radius` pixels of it; -1 when none is.
int nearestPoint(vtkChartXY* chart, const std::vector<std::array<double, 2>>& points, double px,
                 double py, double radius);

/// How near the pointer must be to a marker's centre to pick it (pixels).
inline constexpr double kPickRadius = 6.0;

/// The component of the amplitude chart's data (ChartOverlays::amplitudes) whose marker is
/// nearest pixel (px, py) within kPickRadius; -1 when none is or the chart is hidden.
int pickAmplitudeComponent(const ChartOverlays& charts, double px, double py);
/// The same for the directional chart (DirectionChart::data).
int pickDirectionComponent(const DirectionChart& chart, double px, double py);

/// Component c of `data`, one item a line: its id, w (rad/s), theta (deg), amplitude and target
/// (m) and state.
std::string describeComponent(const AmplitudeChartData& data, std::size_t c);

} // namespace seastate::vis
