// The main window: the 3D sea with its chart overlays in the centre, the controls and info docks,
// menus, keyboard, status bar and settings. It wires the controller, the scene and the widgets;
// the sea is computed by SimulationController and drawn by vis::SeaScene.
#pragma once

#include "ExportJob.h"
#include "SimulationController.h"

#include <seastate/vis/SeaScene.h>

#include <QElapsedTimer>
#include <QMainWindow>
#include <QPointer>
#include <QTimer>

#include <memory>

class QAction;
class QLabel;
class QProgressDialog;
class QThread;
class QVTKOpenGLNativeWidget;
class vtkGenericOpenGLRenderWindow;

namespace seastate::app {

class ControlsDock;
class InfoPanel;

/// Figures of a --benchmark-frames run (ms per frame, frames per second).
struct BenchmarkResult {
    double simulationMs = 0.0; ///< wind model and surface evaluation
    double vtkUpdateMs = 0.0;  ///< poly data, colouring and chart data
    double renderMs = 0.0;     ///< rendering the window (to completion)
    double fps = 0.0;          ///< whole frames per second
    int chartDraws = 0;        ///< times the charts were drawn into the overlay layer's texture
    double chartDrawMs = 0.0;  ///< mean time of one such drawing (part of renderMs)
};

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// Opens on a scenario. Throws std::invalid_argument when it does not validate.
    explicit MainWindow(const core::Scenario& scenario, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Loads a scenario file; on any error shows a message and leaves the current sea as it was.
    /// Returns whether it loaded.
    bool loadScenario(const QString& path);
    /// Opens a measured spectrum (NDBC buoy file or CSV table) at one of its records ("YYYY-MM-DD
    /// hh:mm"; empty: the first) as the sea, like a scenario; false (and a message) on error.
    bool loadBuoySpectrum(const QString& path, const QString& record);
    /// Writes the current scenario as JSON; shows a message and returns false on error.
    bool saveScenario(const QString& path);
    /// Saves the 3D view (view = true) or the whole window as PNG; false (and a message) on error.
    bool saveScreenshot(const QString& path, bool view);

    /// Handles a key of the keyboard table (Help > Keyboard); returns false for other keys.
    bool handleKey(int key);
    /// One frame: advance, evaluate, update VTK, render.
    void frame();
    /// Runs `frames` frames with the overlays as they are (or only re-renders with
    /// simulate = false) and measures them.
    BenchmarkResult benchmark(int frames, bool simulate);

    /// Starts exporting on a worker thread with a progress dialog; returns the job (owned by the
    /// window until it finishes) or null when an export is already running.
    ExportJob* startExport(const ExportRequest& request);
    bool exportRunning() const { return m_exportJob != nullptr; }

    /// Shows or hides the overlays (View menu).
    void setSpectrumOverlay(bool visible);
    void setAmplitudeOverlay(bool visible);
    void applyColoring(const vis::ColoringOptions& options);
    /// Feeds the visible charts the current data now (frames do it at most kChartHz times a
    /// second).
    void refreshOverlays();
    /// How often frames refresh the charts' data (1/s): each refresh re-lays out the charts, which
    /// costs about as much rendering time as drawing them.
    static constexpr double kChartHz = 4.0;

    SimulationController& controller() { return *m_controller; }
    vis::SeaScene& scene() { return *m_scene; }
    ControlsDock* controls() const { return m_controls; }
    InfoPanel* infoPanel() const { return m_info; }
    QVTKOpenGLNativeWidget* view() const { return m_view; }
    /// The text of the last error message shown (empty if none).
    const QString& lastError() const { return m_lastError; }
    /// Step of one viewpoint key press (m).
    double viewpointStep() const;

protected:
    void keyPressEvent(QKeyEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;
    void closeEvent(QCloseEvent* event) override;

private:
    void buildMenus();
    void buildStatusBar();
    void wireControls();
    void attachSurface();
    void resetView();
    void showError(const QString& title, const QString& text);
    void showState();
    /// After a scenario or buoy file is loaded: controls, surface, camera, overlays and title.
    void showLoaded(const QString& path);
    void changeWind(double speed, double direction);
    void moveViewpoint(double forward, double right);
    void openScenarioDialog();
    void openBuoyDialog();
    void saveScenarioDialog();
    void exportDialog();
    void screenshotDialog(bool view);
    void showKeyboardHelp();
    void restoreSettings();
    void saveSettings();

    std::unique_ptr<SimulationController> m_controller;
    std::unique_ptr<vis::SeaScene> m_scene;
    QVTKOpenGLNativeWidget* m_view = nullptr;
    vtkGenericOpenGLRenderWindow* m_renderWindow = nullptr; // owned by m_view
    ControlsDock* m_controls = nullptr;
    InfoPanel* m_info = nullptr;
    QAction* m_spectrumAction = nullptr;
    QAction* m_amplitudeAction = nullptr;
    QAction* m_scalarBarAction = nullptr;
    QAction* m_pauseAction = nullptr;
    QLabel* m_timeLabel = nullptr;
    QLabel* m_fpsLabel = nullptr;
    QLabel* m_costLabel = nullptr;
    QTimer m_timer;
    QElapsedTimer m_clock;
    QElapsedTimer m_statusClock;
    QElapsedTimer m_chartClock;
    int m_framesSinceStatus = 0;
    double m_fps = 0.0;
    double m_simulationMs = 0.0;
    double m_vtkMs = 0.0;
    double m_renderMs = 0.0;
    int m_overlayWidth = 0;
    int m_overlayHeight = 0;
    QString m_lastFolder;
    QString m_lastError;
    ExportJob* m_exportJob = nullptr;
    QThread* m_exportThread = nullptr;
    QPointer<QProgressDialog> m_progress;
};

} // namespace seastate::app
