// What the GUI keeps from one run to the next (QSettings, ~/.config/SeaState/seastate-gui.conf):
// window layout, the last folder, the colour field and colormap, and the overlays.
#pragma once

#include <seastate/vis/scene/SeaScene.h>

#include <QByteArray>
#include <QString>

namespace seastate::app {

struct GuiSettings {
    QByteArray geometry; ///< QMainWindow::saveGeometry
    QByteArray state;    ///< QMainWindow::saveState (docks)
    QString lastFolder;
    vis::ColoringOptions coloring;
    bool spectrumOverlay = true;
    bool amplitudeOverlay = true;
};

/// The stored settings; what is missing comes from `coloring` and the defaults, and a damaged
/// colour entry falls back to the default colouring. Does not throw.
GuiSettings loadGuiSettings(const vis::ColoringOptions& coloring);
void saveGuiSettings(const GuiSettings& settings);

} // namespace seastate::app
