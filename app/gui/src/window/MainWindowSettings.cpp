// The main window's settings (geometry, docks, folders) kept between runs, saved on close.
#include <seastate/app/gui/files/ExportRunner.h>
#include <seastate/app/gui/files/FileActions.h>
#include <seastate/app/gui/window/GuiSettings.h>
#include <seastate/app/gui/window/MainWindow.h>

#include <QCloseEvent>
#include <QTimer>

namespace seastate::app {

void MainWindow::restoreSettings() {
    const GuiSettings settings = loadGuiSettings(m_scene->coloring());
    restoreGeometry(settings.geometry);
    if (!restoreState(settings.state)) {
        // No stored layout: the default, sized once the window has its size.
        QTimer::singleShot(0, this, &MainWindow::resetLayout);
    }
    m_files->setLastFolder(settings.lastFolder);
    applyColoring(settings.coloring);
    setSpectrumOverlay(settings.spectrumOverlay);
    setAmplitudeOverlay(settings.amplitudeOverlay);
}

void MainWindow::saveSettings() {
    GuiSettings settings;
    settings.geometry = saveGeometry();
    settings.state = saveState();
    settings.lastFolder = m_files->lastFolder();
    settings.coloring = m_scene->coloring();
    settings.spectrumOverlay = m_scene->overlays().spectrumVisible();
    settings.amplitudeOverlay = m_scene->overlays().amplitudesVisible();
    saveGuiSettings(settings);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    saveSettings();
    m_export->cancel(); // the destructor waits for the frames being written
    event->accept();
}

} // namespace seastate::app
