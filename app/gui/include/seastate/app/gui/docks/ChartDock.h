// What the docks of charts share: knowing whether they are on screen, and the VTK view 2D charts
// are drawn in.
#pragma once

#include <QDockWidget>
#include <vtkSmartPointer.h>

class QVTKOpenGLNativeWidget;
class vtkContextView;
class vtkGenericOpenGLRenderWindow;

namespace seastate::app {

/// A widget for 2D charts: its render window (owned by the widget, no multisampling) and a
/// context view on a white background drawing into it.
struct ContextChartView {
    QVTKOpenGLNativeWidget* widget = nullptr;
    vtkGenericOpenGLRenderWindow* window = nullptr;
    vtkSmartPointer<vtkContextView> context;
};
ContextChartView makeContextChartView(QWidget* parent);

/// A dock that knows whether it is on screen: shown and, when tabbed, its tab the one in front. A
/// dock behind another's tab stays "visible" as a widget, so isVisible() cannot tell; the docks of
/// charts draw (and are fed) only while on screen.
class ChartDock : public QDockWidget {
    Q_OBJECT
public:
    ChartDock(const QString& title, QWidget* parent);

    bool onScreen() const { return m_onScreen; }

protected:
    /// Called each time the dock comes on screen (its tab raised, or the dock shown).
    virtual void cameOnScreen() {}

private:
    bool m_onScreen = false;
};

} // namespace seastate::app
