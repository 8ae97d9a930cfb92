// What the tests and benchmarks reach inside the main window: its docks, its 3D view and the
// objects behind them, which the window itself wires and never hands to the application. One
// accessor, MainWindow::parts(), gives them all; the application's own needs (the controller, the
// scene, the actions, the gauges, the Directions dock, the last error) stay on MainWindow.
#pragma once

class QVTKOpenGLNativeWidget;

namespace seastate::app {

class ChartSaving;
class ChartsDock;
class ControlsDock;
class FramePresenter;
class InfoPanel;
class SeaInteractorStyle;
class SectionPresenter;
class Timeline;

/// The window's parts, owned by the window (Qt parents or the VTK interactor): valid while it
/// lives. framedWavelength is read when parts() is called; ask again after a frame.
struct MainWindowParts {
    ControlsDock* controls = nullptr;
    ChartsDock* charts = nullptr;
    InfoPanel* infoPanel = nullptr;
    /// The 3D view.
    QVTKOpenGLNativeWidget* view = nullptr;
    /// Steps the frames: advance, evaluate, update VTK, render.
    FramePresenter* presenter = nullptr;
    /// View > Vertical section.
    SectionPresenter* section = nullptr;
    Timeline* timeline = nullptr;
    /// File > Save chart and the charts' right-click menus.
    ChartSaving* chartSaving = nullptr;
    /// The 3D view's mouse interaction (the turntable camera).
    SeaInteractorStyle* interactorStyle = nullptr;
    /// The peak wavelength the view was last framed for (m).
    double framedWavelength = 0.0;
};

} // namespace seastate::app
