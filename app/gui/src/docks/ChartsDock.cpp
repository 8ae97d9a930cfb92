// The Charts dock and its render window.
#include <seastate/app/gui/docks/ChartsDock.h>
#include <seastate/app/gui/docks/ComponentTooltip.h>
#include <seastate/app/gui/files/ChartSaving.h>
#include <seastate/vis/charts/ChartOverlays.h>
#include <seastate/vis/charts/ChartPicking.h>

#include <QEvent>
#include <QMouseEvent>
#include <QPoint>
#include <QToolTip>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>

namespace seastate::app {

ChartsDock::ChartsDock(vis::ChartOverlays& charts, QWidget* parent)
    : ChartDock(tr("Charts"), parent), m_charts(charts) {
    setObjectName("chartsDock");
    // Shown and hidden by View > Charts (F), so the action's tick and the dock agree.
    setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    m_view = new QVTKOpenGLNativeWidget(this);
    m_view->setObjectName("chartsView");
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    m_view->setRenderWindow(window);
    m_window = window;
    m_window->SetMultiSamples(0);
    m_charts.attach(m_window);
    m_view->setMinimumSize(320, 160);
    m_view->setMouseTracking(true); // hovering over a component shows what it is
    m_view->installEventFilter(this);
    setWidget(m_view);
}

vtkRenderWindow* ChartsDock::renderWindow() const {
    return m_window;
}

void ChartsDock::layoutCharts() {
    const qreal ratio = m_view->devicePixelRatioF();
    m_charts.layout(static_cast<int>(m_view->width() * ratio),
                    static_cast<int>(m_view->height() * ratio));
}

bool ChartsDock::eventFilter(QObject* watched, QEvent* event) {
    // Before the view renders at its new size, the charts are laid out for it.
    if (watched == m_view && event->type() == QEvent::Resize) {
        layoutCharts();
    }
    if (watched == m_view && event->type() == QEvent::MouseMove) {
        showComponentTip(
            m_view, *static_cast<QMouseEvent*>(event), m_charts.amplitudes(),
            [this](double x, double y) { return vis::pickAmplitudeComponent(m_charts, x, y); });
    } else if (watched == m_view && event->type() == QEvent::Leave) {
        QToolTip::hideText();
    }
    return ChartDock::eventFilter(watched, event);
}

bool ChartsDock::shown() const {
    return onScreen() && m_view->isVisible();
}

bool ChartsDock::renderIfChanged() {
    if (!shown() || m_charts.generation() == m_rendered) {
        return false;
    }
    m_rendered = m_charts.generation();
    m_window->Render();
    return true;
}

namespace {
bool chartShown(const vis::ChartOverlays& charts, int chart) {
    return chart == 0 ? charts.spectrumVisible() : charts.amplitudesVisible();
}
} // namespace

QImage ChartsDock::chartImage(int chart) {
    if (!shown() || !chartShown(m_charts, chart)) {
        return {};
    }
    m_window->Render();
    m_rendered = m_charts.generation();
    const vtkRectf panel = m_charts.panel(chart);
    return cropChart(m_view->grabFramebuffer(), panel.GetX(), panel.GetY(), panel.GetWidth(),
                     panel.GetHeight());
}

std::vector<int> ChartsDock::chartsAt(const QPoint& at) const {
    const qreal ratio = m_view->devicePixelRatioF();
    const double x = at.x() * ratio;
    const double y = (m_view->height() - at.y()) * ratio; // VTK's origin is bottom left
    std::vector<int> shown;
    for (int chart = 0; chart < 3; ++chart) {
        if (!chartShown(m_charts, chart)) {
            continue;
        }
        const vtkRectf panel = m_charts.panel(chart);
        if (x >= panel.GetX() && x < panel.GetX() + panel.GetWidth() && y >= panel.GetY() &&
            y < panel.GetY() + panel.GetHeight()) {
            return {chart};
        }
        shown.push_back(chart);
    }
    return shown;
}

} // namespace seastate::app
