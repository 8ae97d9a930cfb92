// The hover readout of a chart's components: a tooltip naming the component under the mouse.
#pragma once

#include <seastate/vis/charts/ChartOverlays.h>

#include <QPoint>

#include <functional>

class QMouseEvent;
class QWidget;

namespace seastate::app {

/// Shows a tooltip describing (vis::describeComponent) the component of `data` that `pick` finds
/// at the mouse position of `event` over `view`, or hides the tooltip when it finds none. `pick`
/// takes the position in the view's render window pixels (origin bottom left) and returns the
/// component's index or -1.
void showComponentTip(QWidget* view, const QMouseEvent& event, const vis::AmplitudeChartData& data,
                      const std::function<int(double, double)>& pick);

} // namespace seastate::app
