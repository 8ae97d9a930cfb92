// The docks of charts: on screen or not, and their chart views.
#include <seastate/app/gui/docks/ChartDock.h>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

namespace seastate::app {

ContextChartView makeContextChartView(QWidget* parent) {
    ContextChartView view;
    view.widget = new QVTKOpenGLNativeWidget(parent);
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    view.widget->setRenderWindow(window);
    view.window = window;
    view.window->SetMultiSamples(0);
    view.context = vtkSmartPointer<vtkContextView>::New();
    view.context->SetRenderWindow(view.window);
    view.context->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
    return view;
}

ChartDock::ChartDock(const QString& title, QWidget* parent) : QDockWidget(title, parent) {
    connect(this, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        m_onScreen = visible;
        if (visible) {
            cameOnScreen();
        }
    });
}

} // namespace seastate::app
