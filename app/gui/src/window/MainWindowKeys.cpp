// The main window's keyboard: the key table's commands, wind changes by key, and the 3D view's
// key and mouse events.
#include <seastate/app/gui/docks/GaugeDock.h>
#include <seastate/app/gui/docks/Timeline.h>
#include <seastate/app/gui/view/CameraMath.h>
#include <seastate/app/gui/view/KeyTable.h>
#include <seastate/app/gui/view/ViewActions.h>
#include <seastate/app/gui/window/MainWindow.h>
#include <seastate/core/common/Angles.h>

#include <QAction>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QStatusBar>
#include <QVTKOpenGLNativeWidget.h>

#include <algorithm>
#include <optional>

namespace seastate::app {

void MainWindow::changeWind(double speed, double direction) {
    if (m_controller->info().measured) {
        statusBar()->showMessage(
            tr("The wind does nothing here: this sea comes from a measured record, not from a "
               "wind (choose a spectrum under Sea model and Apply for a wind sea)"),
            8000);
        return;
    }
    m_controller->setWind(speed, direction);
    refreshOverlays();
    showState();
}

bool MainWindow::handleKey(int key) {
    // Space, R, F and the timeline's steps are the shortcuts of shared actions; a key that
    // reaches here (the window not active, say) triggers the same action.
    for (QAction* action : {m_actions->pause(), m_actions->reset(), m_actions->overlays(),
                            m_timeline->stepBack(), m_timeline->stepForward()}) {
        if (action->shortcut() == QKeySequence(key)) {
            action->trigger();
            return true;
        }
    }
    for (QAction* action : m_actions->viewPresets()) {
        if (action->shortcut() == QKeySequence(key)) {
            action->trigger();
            return true;
        }
    }
    const std::optional<KeyCommand> command = keyCommand(key);
    if (!command) {
        return false;
    }
    if (command->movesViewpoint()) {
        moveViewpoint(command->forward, command->right);
    } else {
        changeWind(std::max(0.0, m_controller->windSpeed() + command->windSpeedStep),
                   m_controller->windDirection() + core::degToRad(command->windTurnDeg));
    }
    return true;
}

void MainWindow::keyPressEvent(QKeyEvent* event) {
    if (event->modifiers() & (Qt::ControlModifier | Qt::AltModifier)) {
        QMainWindow::keyPressEvent(event);
        return;
    }
    if (!handleKey(event->key())) {
        QMainWindow::keyPressEvent(event);
    }
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    // The 3D view would hand keys to VTK; the window's keyboard table comes first.
    if (watched == m_view && event->type() == QEvent::MouseButtonPress &&
        m_gauges->placeByClick()->isChecked()) {
        auto* mouse = static_cast<QMouseEvent*>(event);
        if (mouse->button() == Qt::LeftButton) {
            placeGaugeAt(mouse->pos());
            return true; // the click places a gauge; it does not turn the camera
        }
    }
    if (watched == m_view && event->type() == QEvent::KeyPress) {
        auto* key = static_cast<QKeyEvent*>(event);
        if (!(key->modifiers() & (Qt::ControlModifier | Qt::AltModifier)) &&
            handleKey(key->key())) {
            return true;
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

} // namespace seastate::app
