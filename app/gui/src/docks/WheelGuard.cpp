// The wheel guard of the docks' value controls.
#include <seastate/app/gui/docks/WheelGuard.h>

#include <QAbstractScrollArea>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QEvent>
#include <QScrollBar>
#include <QWheelEvent>
#include <QWidget>

namespace seastate::app {

void WheelGuard::protect(QWidget* root) {
    auto* guard = new WheelGuard(root);
    for (QWidget* child : root->findChildren<QWidget*>()) {
        // A scroll bar is what the wheel should move: guarding it (it is a slider too) would stop
        // the dock from scrolling at all.
        if (qobject_cast<QScrollBar*>(child) != nullptr) {
            continue;
        }
        if (qobject_cast<QAbstractSpinBox*>(child) != nullptr ||
            qobject_cast<QAbstractSlider*>(child) != nullptr ||
            qobject_cast<QComboBox*>(child) != nullptr) {
            child->installEventFilter(guard);
        }
    }
}

bool WheelGuard::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::Wheel) {
        return false;
    }
    auto* widget = qobject_cast<QWidget*>(watched);
    if (widget == nullptr || widget->hasFocus()) {
        return false;
    }
    // The scroll area around the control scrolls instead. Handed to it here rather than left to
    // propagate: Qt passes only a spontaneous wheel event on to the parents.
    for (QWidget* parent = widget->parentWidget(); parent != nullptr;
         parent = parent->parentWidget()) {
        auto* area = qobject_cast<QAbstractScrollArea*>(parent);
        if (area == nullptr || !area->viewport()->isAncestorOf(widget)) {
            continue;
        }
        const auto* wheel = static_cast<QWheelEvent*>(event);
        const QPointF at = area->viewport()->mapFromGlobal(wheel->globalPosition().toPoint());
        QWheelEvent scroll(at, wheel->globalPosition(), wheel->pixelDelta(), wheel->angleDelta(),
                           wheel->buttons(), wheel->modifiers(), wheel->phase(), wheel->inverted(),
                           wheel->source());
        QCoreApplication::sendEvent(area->viewport(), &scroll);
        return true;
    }
    // Filtered and not accepted: QApplication passes a spontaneous event on to the parents.
    event->ignore();
    return true;
}

} // namespace seastate::app
