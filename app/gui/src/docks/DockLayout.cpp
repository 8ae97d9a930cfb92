// The docks' share of the main window.
#include <seastate/app/gui/docks/DockLayout.h>

#include <QDockWidget>
#include <QLabel>
#include <QMainWindow>
#include <QStatusBar>

#include <algorithm>
#include <cmath>

namespace seastate::app {

DockSizes dockSizes(const QSize& window) {
    const auto share = [](int length, double fraction, int lo, int hi) {
        return std::clamp(static_cast<int>(std::lround(length * fraction)), lo, hi);
    };
    DockSizes sizes;
    sizes.sideWidth = share(window.width(), kSideShare, kSideMin, kSideMax);
    sizes.bottomHeight = share(window.height(), kBottomShare, kBottomMin, kBottomMax);
    const int column = std::max(window.height(), 2);
    sizes.controlsHeight = static_cast<int>(std::lround(column * kControlsShare));
    sizes.infoHeight = column - sizes.controlsHeight;
    return sizes;
}

void applyDockLayout(QMainWindow& window) {
    const DockSizes sizes = dockSizes(window.size());
    auto* controls = window.findChild<QDockWidget*>(QStringLiteral("controlsDock"));
    auto* info = window.findChild<QDockWidget*>(QStringLiteral("infoDock"));
    auto* charts = window.findChild<QDockWidget*>(QStringLiteral("chartsDock"));
    if (controls != nullptr && info != nullptr) {
        window.resizeDocks({controls, info}, {sizes.sideWidth, sizes.sideWidth}, Qt::Horizontal);
        window.resizeDocks({controls, info}, {sizes.controlsHeight, sizes.infoHeight},
                           Qt::Vertical);
    }
    if (charts != nullptr) {
        window.resizeDocks({charts}, {sizes.bottomHeight}, Qt::Vertical);
    }
    // The view readout says what the sea is; the cost readout repeats the Sea dock's "ms per
    // frame". Where the bar cannot hold both, the cost readout is the one cut.
    if (auto* cost = window.statusBar()->findChild<QLabel*>(QStringLiteral("costReadout"))) {
        cost->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
        cost->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    }
}

} // namespace seastate::app
