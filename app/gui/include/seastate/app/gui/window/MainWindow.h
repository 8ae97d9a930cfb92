// The main window: the 3D sea in the centre, the charts dock under it, the controls and info docks,
// menus, keyboard, status bar and settings. It wires the controller, the scene and the widgets;
// the sea is computed by SimulationController, drawn by vis::SeaScene and stepped by
// FramePresenter; the menus, buttons and keys share the actions of ViewActions.
#pragma once

#include <seastate/app/gui/files/ExportJob.h>
#include <seastate/app/gui/view/CameraMath.h>
#include <seastate/app/gui/window/FrameBenchmark.h>
#include <seastate/app/gui/window/SimulationController.h>
#include <seastate/vis/scene/GaugeMarkers.h>
#include <seastate/vis/scene/SeaScene.h>

#include <QMainWindow>
#include <vtkSmartPointer.h>

#include <functional>
#include <memory>

class QLabel;
class QVTKOpenGLNativeWidget;
class vtkGenericOpenGLRenderWindow;
class vtkOrientationMarkerWidget;

namespace seastate::app {

class ChartSaving;
class ChartsDock;
class ControlsDock;
class DirectionsDock;
class ExportRunner;
class FileActions;
class FramePresenter;
class GaugeDock;
class InfoPanel;
struct MainWindowParts;
class SeaInteractorStyle;
class SectionPresenter;
class Timeline;
class ViewActions;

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
    /// Writes the session, edits included (File > Save session); false (and a message) on error.
    bool saveSession(const QString& path);
    /// Saves the 3D view (view = true) or the whole window as PNG; false (and a message) on error.
    bool saveScreenshot(const QString& path, bool view);

    /// Handles a key of the keyboard table (Help > Keyboard); returns false for other keys.
    bool handleKey(int key);
    /// One frame: advance, evaluate, update VTK, render (FramePresenter::frame).
    void frame();
    /// benchmarkFrames on this window's sea.
    BenchmarkResult benchmark(int frames, bool simulate);

    /// Starts exporting on a worker thread with a progress dialog; returns the job (owned by the
    /// window until it finishes) or null when an export is already running.
    ExportJob* startExport(const ExportRequest& request);

    /// Shows or hides the overlays (View menu).
    void setSpectrumOverlay(bool visible);
    void setAmplitudeOverlay(bool visible);
    void applyColoring(const vis::ColoringOptions& options);
    /// Feeds the visible charts the current data now (frames do it at most
    /// FramePresenter::kChartHz times a second).
    void refreshOverlays();

    /// The docks where and how large they are by default (View > Reset layout): Controls and Sea
    /// on the left, Charts under the 3D view, a third of the window high.
    void resetLayout();
    /// Shows time t (s) of the session (SimulationController::seek); a message on a bad t.
    void seek(double t);
    /// How far the timeline reaches (s): the scenario's end or the latest time shown.
    double timelineEnd() const;
    /// Step of one viewpoint key press (m).
    double viewpointStep() const;

    /// The About box's text: SeaState's version, Qt's, VTK's and OpenGL's, and the licence.
    QString aboutText() const;
    /// Puts the camera at a view preset, framing the current sea (CameraMath's framingDistance).
    void applyViewPreset(ViewPreset preset);
    /// Where the camera may be for the current grid and sea.
    CameraLimits cameraLimits() const;
    /// The peak wavelength of the current sea (m; 0 when calm).
    double peakWavelength() const;
    /// The status bar's view readout: viewpoint, camera distance and wind.
    QString viewReadout() const;

    /// What the command line drives (main.cpp): the sea, its scene, the shared actions, the
    /// gauges and the Directions dock; and the text of the last error message shown (empty if
    /// none).
    SimulationController& controller() { return *m_controller; }
    vis::SeaScene& scene() { return *m_scene; }
    ViewActions* actions() const { return m_actions; }
    GaugeDock* gauges() const { return m_gauges; }
    DirectionsDock* directions() const { return m_directions; }
    const QString& lastError() const { return m_lastError; }
    /// Everything else the tests and benchmarks reach inside the window (MainWindowParts.h).
    MainWindowParts parts() const;

protected:
    void keyPressEvent(QKeyEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;
    void closeEvent(QCloseEvent* event) override;

private:
    /// Freezes the colour range at the current one (true) or lets it follow each frame.
    void setFixedColourRange(bool fixed);
    /// Places a gauge where the 3D view shows the sea at widget position `at` (pixels); false
    /// when no sea is under it.
    bool placeGaugeAt(const QPoint& at);
    /// Makes the bottom docks tall enough for the Directions chart's square to be 250 px (at most
    /// half the window's height), while the Directions tab is in front.
    void fitDirections();
    /// Registers every chart with File > Save chart and the charts' right-click menus.
    void addSavableCharts();
    void buildMenus();
    void buildStatusBar();
    void wireActions();
    void wireControls();
    void wireTimeline();
    void wireGauges();
    void showGaugeMarkers();
    void attachSurface();
    void resetView();
    /// Frames the sea again, keeping the camera's direction, when its peak wavelength changed by
    /// more than kReframeRatio since the last framing and no drag is in progress.
    void reframeIfSeaChanged();
    /// Feeds the scene the wind (arrow) and the status bar the view readout.
    void showViewState();
    void reset();
    void showError(const QString& title, const QString& text);
    /// Runs `change`; shows its exception's message under `title` and returns false if it throws.
    bool guarded(const QString& title, const std::function<void()>& change);
    void showState();
    /// After a scenario or buoy file is loaded: controls, surface, camera, overlays and title.
    void showLoaded(const QString& path);
    void changeWind(double speed, double direction);
    void moveViewpoint(double forward, double right);
    void restoreSettings();
    void saveSettings();

    std::unique_ptr<SimulationController> m_controller;
    std::unique_ptr<vis::SeaScene> m_scene;
    QVTKOpenGLNativeWidget* m_view = nullptr;
    vtkGenericOpenGLRenderWindow* m_renderWindow = nullptr; // owned by m_view
    bool m_directionsEnlarged = false; ///< fitDirections made the bottom docks taller
    ControlsDock* m_controls = nullptr;
    ChartsDock* m_charts = nullptr;
    InfoPanel* m_info = nullptr;
    ViewActions* m_actions = nullptr;
    Timeline* m_timeline = nullptr;
    GaugeDock* m_gauges = nullptr;
    DirectionsDock* m_directions = nullptr;
    std::unique_ptr<vis::GaugeMarkers> m_gaugeMarkers;
    FramePresenter* m_presenter = nullptr;
    SectionPresenter* m_section = nullptr; ///< View > Vertical section
    ExportRunner* m_export = nullptr;
    FileActions* m_files = nullptr;
    ChartSaving* m_chartSaving = nullptr;
    QLabel* m_timeLabel = nullptr;
    QLabel* m_fpsLabel = nullptr;
    QLabel* m_costLabel = nullptr;
    QLabel* m_viewLabel = nullptr;
    SeaInteractorStyle* m_style = nullptr; // owned by the interactor
    vtkSmartPointer<vtkOrientationMarkerWidget> m_triad;
    double m_surfaceSpacing = 0.0; ///< the grid spacing the scene's surface was attached with (m)
    double m_framedWavelength = 0.0;
    QString m_lastError;
};

} // namespace seastate::app
