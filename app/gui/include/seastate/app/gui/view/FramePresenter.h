// The GUI's frame loop: advances the sea with the wall clock, updates VTK, refreshes the charts a
// few times a second and renders (the sea every frame, the Charts dock when its charts changed),
// and keeps the frame timings the status bar shows.
#pragma once

#include <seastate/app/gui/window/SimulationController.h>
#include <seastate/vis/scene/SeaScene.h>

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

class vtkRenderWindow;

namespace seastate::app {

class ChartsDock;
class DirectionsDock;

/// What the last frames cost (ms per frame) and how fast they came (frames per second).
struct FrameStats {
    double simulationMs = 0.0; ///< wind model step and surface evaluation
    double vtkMs = 0.0;        ///< poly data, colouring and chart data
    double renderMs = 0.0;     ///< rendering the 3D view and, when they changed, the charts
    double fps = 0.0;          ///< frames per second over the last half second or more
};

/// Drives frames of a controller into a scene. It does not own them; they outlive it.
class FramePresenter : public QObject {
    Q_OBJECT
public:
    /// `renderWindow` is the 3D view's; `charts` (may be null) the dock the scene's charts are
    /// drawn in.
    FramePresenter(SimulationController& controller, vis::SeaScene& scene,
                   vtkRenderWindow* renderWindow, ChartsDock* charts, QObject* parent = nullptr);

    /// Also feeds and renders `directions` (may be null; it outlives the presenter) while it is
    /// shown.
    void setDirections(DirectionsDock* directions) { m_directions = directions; }

    /// Starts the frame timer (about 60 Hz at most; rendering limits it below that here).
    void start();
    void stop();

    /// One frame: advance by the wall-clock time since the last, evaluate, update VTK, refresh
    /// the charts when due, render.
    void frame();
    /// Feeds the visible charts the current data now.
    void refreshOverlays();
    /// refreshOverlays() if 1 / kChartHz has passed since the last refresh.
    void refreshOverlaysIfDue();
    /// Renders the Charts dock (and the Directions dock) if its charts changed since it was last
    /// rendered; returns whether it did.
    bool renderCharts();
    /// Forgets the time since the last frame (after a pause of the loop, e.g. a benchmark).
    void restartClock() { m_clock.restart(); }

    /// How often frames refresh the charts' data (1/s): each refresh that changes them costs a
    /// drawing of the changed charts.
    static constexpr double kChartHz = 4.0;

    const FrameStats& stats() const { return m_stats; }
    SimulationController& controller() { return m_controller; }
    vis::SeaScene& scene() { return m_scene; }
    vtkRenderWindow* renderWindow() const { return m_renderWindow; }
    /// The Charts dock's window (null without the dock).
    vtkRenderWindow* chartsWindow() const;

signals:
    /// Emitted about twice a second with new frame statistics.
    void statsChanged();
    /// Emitted after every frame is rendered.
    void frameShown();

private:
    SimulationController& m_controller;
    vis::SeaScene& m_scene;
    vtkRenderWindow* m_renderWindow;
    ChartsDock* m_charts;
    DirectionsDock* m_directions = nullptr;
    QTimer m_timer;
    QElapsedTimer m_clock;
    QElapsedTimer m_statsClock;
    QElapsedTimer m_chartClock;
    int m_framesSinceStats = 0;
    FrameStats m_stats;
};

} // namespace seastate::app
