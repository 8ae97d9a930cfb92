// The timeline under the 3D view: step back, play or pause, step forward, and a slider over the
// session's time. Moving through time replays the session (SimulationController::seek), so any
// time already simulated, or ahead of it, can be shown and paused on; the charts follow.
#pragma once

#include <seastate/app/gui/docks/TimelineScale.h>

#include <QToolBar>

class QAction;
class QLabel;
class QMenu;
class QSlider;

namespace seastate::app {

class Timeline : public QToolBar {
    Q_OBJECT
public:
    /// `pause` is the window's shared pause action (ViewActions), shown between the steps.
    Timeline(QAction* pause, QWidget* parent);

    /// Adds step back, step forward and "export this frame" to `menu`.
    void fillSimulationMenu(QMenu* menu) const;
    /// Shows time t (s) on a timeline that reaches `end` (s), without emitting.
    void showTime(double t, double end);
    /// The time the slider's position stands for (s).
    double sliderTime() const;

    QAction* stepBack() const { return m_stepBack; }
    QAction* stepForward() const { return m_stepForward; }
    QAction* exportFrame() const { return m_exportFrame; }
    QSlider* slider() const { return m_slider; }

    /// One step (s) back or forward (TimelineScale::kStep).
    static constexpr double kStep = TimelineScale::kStep;

signals:
    /// The user asked to show time t (s): by the slider or a step.
    void seekRequested(double t);
    /// The slider is held (true) or let go (false): frames should not move the time meanwhile.
    void scrubbing(bool held);

private:
    void step(double by);

    QAction* m_stepBack;
    QAction* m_stepForward;
    QAction* m_exportFrame;
    QSlider* m_slider;
    QLabel* m_label;
    double m_shown = 0.0;
    double m_end = 0.0;
};

} // namespace seastate::app
