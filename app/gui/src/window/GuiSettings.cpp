// Reading and writing the GUI's QSettings.
#include <seastate/app/gui/window/GuiSettings.h>

#include <QDir>
#include <QSettings>

#include <stdexcept>

namespace seastate::app {

GuiSettings loadGuiSettings(const vis::ColoringOptions& coloring) {
    const QSettings settings;
    GuiSettings s;
    s.geometry = settings.value("window/geometry").toByteArray();
    s.state = settings.value("window/state").toByteArray();
    s.lastFolder = settings.value("files/lastFolder", QDir::homePath()).toString();
    s.coloring = coloring;
    try {
        s.coloring.field = vis::parseColorField(
            settings.value("view/field", QString::fromStdString(vis::toString(coloring.field)))
                .toString()
                .toStdString());
        s.coloring.colormap = vis::parseColormap(
            settings
                .value("view/colormap", QString::fromStdString(vis::toString(coloring.colormap)))
                .toString()
                .toStdString());
    } catch (const std::invalid_argument&) {
        s.coloring = vis::ColoringOptions{}; // a damaged settings file falls back to the defaults
    }
    s.spectrumOverlay = settings.value("view/spectrum", true).toBool();
    s.amplitudeOverlay = settings.value("view/amplitudes", true).toBool();
    return s;
}

void saveGuiSettings(const GuiSettings& s) {
    QSettings settings;
    settings.setValue("window/geometry", s.geometry);
    settings.setValue("window/state", s.state);
    settings.setValue("files/lastFolder", s.lastFolder);
    settings.setValue("view/field", QString::fromStdString(vis::toString(s.coloring.field)));
    settings.setValue("view/colormap", QString::fromStdString(vis::toString(s.coloring.colormap)));
    settings.setValue("view/spectrum", s.spectrumOverlay);
    settings.setValue("view/amplitudes", s.amplitudeOverlay);
}

} // namespace seastate::app
