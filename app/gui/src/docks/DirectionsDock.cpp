// The Directions dock and its view.
#include <seastate/app/gui/docks/ComponentTooltip.h>
#include <seastate/app/gui/docks/DirectionsDock.h>
#include <seastate/vis/charts/ChartPicking.h>

#include <QEvent>
#include <QMouseEvent>
#include <QToolTip>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

namespace seastate::app {

DirectionsDock::DirectionsDock(QWidget* parent) : ChartDock(tr("Directions"), parent) {
    setObjectName(QStringLiteral("directionsDock"));
    const ContextChartView view = makeContextChartView(this);
    m_view = view.widget;
    m_view->setObjectName(QStringLiteral("directionsView"));
    m_window = view.window;
    m_context = view.context;
    m_chart.addTo(m_context->GetScene());
    m_view->setMinimumSize(320, 160);
    m_view->setMouseTracking(true);
    m_view->installEventFilter(this);
    setWidget(m_view);
}

DirectionsDock::~DirectionsDock() = default;

bool DirectionsDock::shown() const {
    return onScreen() && m_view->isVisible();
}

void DirectionsDock::setData(const vis::AmplitudeChartData& components, double windDirection) {
    m_chart.setData(components, windDirection);
}

void DirectionsDock::layoutChart() {
    const qreal ratio = m_view->devicePixelRatioF();
    m_chart.layout(static_cast<int>(m_view->width() * ratio),
                   static_cast<int>(m_view->height() * ratio));
}

bool DirectionsDock::renderIfChanged() {
    if (!shown() || m_chart.generation() == m_rendered) {
        return false;
    }
    m_rendered = m_chart.generation();
    m_window->Render();
    return true;
}

QImage DirectionsDock::chartImage() {
    if (!shown()) {
        return {};
    }
    layoutChart();
    m_window->Render();
    m_rendered = m_chart.generation();
    return m_view->grabFramebuffer();
}

bool DirectionsDock::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_view) {
        if (event->type() == QEvent::Resize) {
            layoutChart(); // before the view renders at its new size
        } else if (event->type() == QEvent::MouseMove) {
            showComponentTip(
                m_view, *static_cast<QMouseEvent*>(event), m_chart.data(),
                [this](double x, double y) { return vis::pickDirectionComponent(m_chart, x, y); });
        } else if (event->type() == QEvent::Leave) {
            QToolTip::hideText();
        }
    }
    return ChartDock::eventFilter(watched, event);
}

} // namespace seastate::app
