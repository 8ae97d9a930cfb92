// How the main window's docks share its space: the side docks (Controls over Sea) a proportion of
// the width, the bottom docks (Charts, Gauges, Directions) a proportion of the height, each within
// bounds that keep the docks readable and leave the 3D view most of the window from 1024x700 to
// 1920x1080. dockSizes is the rule (no widgets: tested without a display); applyDockLayout puts a
// window's docks at those sizes.
#pragma once

#include <QSize>

class QMainWindow;

namespace seastate::app {

/// The docks' sizes for a window (pixels).
struct DockSizes {
    int sideWidth = 0;      ///< Controls and Sea, on the left
    int controlsHeight = 0; ///< Controls, above Sea
    int infoHeight = 0;     ///< Sea
    int bottomHeight = 0;   ///< Charts and the docks tabbed with it, under the 3D view
};

/// Share of the window's width for the side docks, and its bounds (pixels).
inline constexpr double kSideShare = 0.24;
inline constexpr int kSideMin = 290;
inline constexpr int kSideMax = 420;
/// Share of the window's height for the bottom docks, and its bounds (pixels).
inline constexpr double kBottomShare = 0.32;
inline constexpr int kBottomMin = 200;
inline constexpr int kBottomMax = 380;
/// Share of the side column for Controls (the rest is Sea's).
inline constexpr double kControlsShare = 0.56;

/// The sizes for a window of `window` pixels: each share of the window, clamped to its bounds.
DockSizes dockSizes(const QSize& window);

/// Resizes the docks of `window` (found by their object names: controlsDock, infoDock,
/// chartsDock) to dockSizes(window.size()), and lets the status bar's cost readout give way to
/// the view readout when the bar is too narrow for both.
void applyDockLayout(QMainWindow& window);

} // namespace seastate::app
