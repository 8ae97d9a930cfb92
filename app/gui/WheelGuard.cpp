#include "WheelGuard.h"

#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QEvent>
#include <QWidget>

namespace seastate::app {

void WheelGuard::protect(QWidget* root) {
    auto* guard = new WheelGuard(root);
    for (QWidget* child : root->findChildren<QWidget*>()) {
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
    // Filtered and not accepted: QApplication passes the event on to the parents.
    event->ignore();
    return true;
}

} // namespace seastate::app
