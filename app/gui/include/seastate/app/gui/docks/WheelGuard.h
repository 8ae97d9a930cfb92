// Keeps the mouse wheel from changing a control it merely passes over: scrolling a dock to reach a
// section must not edit every spin box, slider, dial or combo box under the pointer.
#pragma once

#include <QObject>

class QWidget;

namespace seastate::app {

/// An event filter that hands a wheel event over an unfocused value control to its parents (the
/// dock's scroll area scrolls instead); a control that has focus (clicked, or reached by Tab)
/// takes the wheel as usual.
class WheelGuard : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

    /// Installs one guard, owned by `root`, on every spin box, slider, dial and combo box inside
    /// `root` (created so far), but not on scroll bars: the wheel scrolls the docks.
    static void protect(QWidget* root);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
};

} // namespace seastate::app
