// The components' hover readout.
#include <seastate/app/gui/docks/ComponentTooltip.h>
#include <seastate/vis/charts/ChartPicking.h>

#include <QMouseEvent>
#include <QToolTip>
#include <QWidget>

namespace seastate::app {

void showComponentTip(QWidget* view, const QMouseEvent& event, const vis::AmplitudeChartData& data,
                      const std::function<int(double, double)>& pick) {
    const qreal ratio = view->devicePixelRatioF();
    const int c = pick(event.pos().x() * ratio, (view->height() - 1 - event.pos().y()) * ratio);
    if (c < 0) {
        QToolTip::hideText();
        return;
    }
    QToolTip::showText(
        event.globalPos(),
        QString::fromStdString(vis::describeComponent(data, static_cast<std::size_t>(c))), view);
}

} // namespace seastate::app
