// The File menu of the GUI: opening scenarios and buoy spectra, saving scenarios and screenshots,
// and exporting, with the folder last used. The window shows what loads and the errors.
#pragma once

#include <seastate/app/gui/window/SimulationController.h>

#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>

class QMenu;
class QWidget;
class vtkRenderWindow;

namespace seastate::app {

class ExportRunner;

class FileActions : public QObject {
    Q_OBJECT
public:
    /// Acts on `controller` (loads, saves) for `window` (dialog parent, screenshots), whose 3D
    /// view renders into `renderWindow`; starts exports with `exporter`. All outlive it.
    FileActions(SimulationController& controller, ExportRunner& exporter,
                vtkRenderWindow* renderWindow, QWidget* window);

    /// Adds open, save, export, screenshot, `saveChart` (File > Save chart) and quit entries to
    /// `menu`.
    void fillFileMenu(QMenu* menu, QMenu* saveChart);

    /// Loads a scenario file; on any error reports it and leaves the current sea as it was.
    bool loadScenario(const QString& path);
    /// Opens a measured spectrum at one of its records (empty: the first) as the sea.
    bool loadBuoySpectrum(const QString& path, const QString& record);
    /// Writes the current scenario as JSON; reports an error and returns false when it cannot.
    bool saveScenario(const QString& path);
    /// Writes the session as a scenario with its edits (the scenario's `edits` key), so that
    /// opening it, or `seastate run` on it, replays what was watched; false (reported) on error.
    bool saveSession(const QString& path);
    /// Saves the 3D view (view = true) or the whole window as PNG.
    bool saveScreenshot(const QString& path, bool view);

    /// The export dialog set to write the one frame the view shows.
    void exportFrameDialog();
    const QString& lastFolder() const { return m_lastFolder; }
    /// The scenarios opened last, newest first (at most kMaxRecent; kept in the settings).
    static QStringList recentScenarios();
    static constexpr int kMaxRecent = 8;
    void setLastFolder(const QString& folder) { m_lastFolder = folder; }

signals:
    /// A scenario or buoy spectrum from `path` is now the sea.
    void loaded(const QString& path);
    /// Something could not be done; `text` says what.
    void failed(const QString& title, const QString& text);

private:
    /// Runs `work`; reports its exception under `title` and returns false if it throws.
    bool guarded(const QString& title, const std::function<void()>& work);
    bool load(const QString& title, const QString& path,
              const std::function<core::Scenario()>& read);
    void remember(const QString& path);
    /// Puts `path` first in the recent scenarios.
    static void rememberScenario(const QString& path);
    /// Fills the File > Open recent menu from recentScenarios().
    void fillRecentMenu(QMenu* menu);
    void openScenarioDialog();
    void openBuoyDialog();
    void saveScenarioDialog();
    void saveSessionDialog();
    void screenshotDialog(bool view);
    /// The export dialog; `shownFrame` sets it to the frame the view shows.
    void exportDialog(bool shownFrame = false);

    SimulationController& m_controller;
    ExportRunner& m_exporter;
    vtkRenderWindow* m_renderWindow;
    QWidget* m_window;
    QString m_lastFolder;
};

} // namespace seastate::app
