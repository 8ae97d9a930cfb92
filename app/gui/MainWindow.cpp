// The main window's wiring: menus, docks, keyboard, frame loop, files, export and settings.
#include "MainWindow.h"

#include "ControlsDock.h"
#include "ExportDialog.h"
#include "InfoPanel.h"
#include "measured/MeasuredFiles.h"
#include "scenario/ScenarioJson.h"

#include <seastate/core/Angles.h>
#include <seastate/vis/RenderUtils.h>
#include <seastate/vis/SurfaceArrays.h>
#include <seastate/vis/SurfacePolyData.h>

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSettings>
#include <QStatusBar>
#include <QTextStream>
#include <QThread>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <chrono>
#include <cmath>
#include <exception>

namespace seastate::app {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

constexpr double kWindSpeedStep = 1.0;    // m/s per +/- press
constexpr double kWindTurnStepDeg = 15.0; // deg per [ ] press

// The trackball camera without VTK's one-letter keys (w, s, e, q, r, f, p, 3, ...): the window
// owns the keyboard, and 'e'/'q' would otherwise end the interactor.
class SeaInteractorStyle : public vtkInteractorStyleTrackballCamera {
public:
    static SeaInteractorStyle* New();
    vtkTypeMacro(SeaInteractorStyle, vtkInteractorStyleTrackballCamera)
    void OnChar() override {}
    void OnKeyPress() override {}
};
vtkStandardNewMacro(SeaInteractorStyle)

const char* kKeyboardHelp = R"(<table cellpadding="3">
<tr><td><b>W</b> / <b>Up</b></td><td>move the viewpoint forward (the grid follows, snapped)</td></tr>
<tr><td><b>S</b> / <b>Down</b></td><td>move the viewpoint back</td></tr>
<tr><td><b>A</b> / <b>Left</b>, <b>D</b> / <b>Right</b></td><td>move the viewpoint left / right</td></tr>
<tr><td><b>+</b> / <b>-</b></td><td>wind speed up / down by 1 m/s</td></tr>
<tr><td><b>[</b> / <b>]</b></td><td>turn the wind by -15 / +15 degrees</td></tr>
<tr><td><b>Space</b></td><td>pause / play</td></tr>
<tr><td><b>R</b></td><td>reset the sea to t = 0 and the camera</td></tr>
<tr><td><b>F</b></td><td>show / hide the chart overlays</td></tr>
<tr><td>mouse</td><td>left drag orbits, right drag or wheel zooms, middle drag pans</td></tr>
</table>)";

} // namespace

MainWindow::MainWindow(const core::Scenario& scenario, QWidget* parent)
    : QMainWindow(parent), m_controller(std::make_unique<SimulationController>(scenario)),
      m_scene(std::make_unique<vis::SeaScene>()) {
    setWindowTitle(tr("SeaState"));
    m_view = new QVTKOpenGLNativeWidget(this);
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    m_view->setRenderWindow(window);
    m_renderWindow = window;
    m_renderWindow->SetMultiSamples(0);
    m_scene->attach(m_renderWindow);
    vtkNew<SeaInteractorStyle> style;
    m_renderWindow->GetInteractor()->SetInteractorStyle(style);
    m_view->installEventFilter(this);
    m_view->setFocusPolicy(Qt::StrongFocus);
    setCentralWidget(m_view);

    m_controls = new ControlsDock(this);
    addDockWidget(Qt::LeftDockWidgetArea, m_controls);
    m_info = new InfoPanel(this);
    addDockWidget(Qt::LeftDockWidgetArea, m_info);

    buildMenus();
    buildStatusBar();
    wireControls();
    attachSurface();
    resetView();
    restoreSettings();
    m_controls->showSeaSettings(m_controller->scenario());
    m_controls->showChoppiness(m_controller->choppiness());
    m_controls->showTimeScale(m_controller->timeScale());
    showState();

    connect(&m_timer, &QTimer::timeout, this, &MainWindow::frame);
    m_timer.start(15); // ~60 Hz at most; rendering limits it below that here
    m_clock.start();
    m_statusClock.start();
}

MainWindow::~MainWindow() {
    if (m_exportJob != nullptr) {
        // Stops after the frame being written (the series stays valid), then frees the job.
        m_exportJob->cancel();
        m_exportThread->quit();
        m_exportThread->wait();
        delete m_exportJob;
    }
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open scenario..."), this, &MainWindow::openScenarioDialog,
                    QKeySequence::Open);
    file->addAction(tr("Open &buoy spectrum..."), this, &MainWindow::openBuoyDialog,
                    QKeySequence(tr("Ctrl+B")));
    file->addAction(tr("&Save scenario..."), this, &MainWindow::saveScenarioDialog,
                    QKeySequence::Save);
    file->addSeparator();
    file->addAction(tr("&Export time series..."), this, &MainWindow::exportDialog,
                    QKeySequence(tr("Ctrl+E")));
    file->addAction(
        tr("Save screenshot of the &view..."), this, [this] { screenshotDialog(true); },
        QKeySequence(tr("Ctrl+P")));
    file->addAction(tr("Save screenshot of the &window..."), this,
                    [this] { screenshotDialog(false); });
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    m_spectrumAction = view->addAction(tr("&Spectrum overlay"));
    m_spectrumAction->setCheckable(true);
    m_spectrumAction->setChecked(true);
    connect(m_spectrumAction, &QAction::toggled, this, &MainWindow::setSpectrumOverlay);
    m_amplitudeAction = view->addAction(tr("&Component amplitude overlay"));
    m_amplitudeAction->setCheckable(true);
    m_amplitudeAction->setChecked(true);
    connect(m_amplitudeAction, &QAction::toggled, this, &MainWindow::setAmplitudeOverlay);
    m_scalarBarAction = view->addAction(tr("Scalar &bar"));
    m_scalarBarAction->setCheckable(true);
    m_scalarBarAction->setChecked(true);
    connect(m_scalarBarAction, &QAction::toggled, this, [this](bool visible) {
        vis::ColoringOptions options = m_scene->coloring();
        options.showScalarBar = visible;
        applyColoring(options);
    });
    view->addSeparator();
    QMenu* fields = view->addMenu(tr("Colour &field"));
    for (const vis::ColorField field : vis::allColorFields()) {
        fields->addAction(QString::fromStdString(vis::fieldTitle(field)), this, [this, field] {
            vis::ColoringOptions options = m_scene->coloring();
            options.field = field;
            options.colormap = vis::defaultColormap(field);
            options.automaticRange = true;
            applyColoring(options);
        });
    }
    QMenu* maps = view->addMenu(tr("Colour&map"));
    for (const vis::Colormap colormap : vis::allColormaps()) {
        maps->addAction(QString::fromStdString(vis::toString(colormap)), this, [this, colormap] {
            vis::ColoringOptions options = m_scene->coloring();
            options.colormap = colormap;
            applyColoring(options);
        });
    }
    view->addAction(tr("&Reset camera"), this, &MainWindow::resetView);
    view->addSeparator();
    view->addAction(m_controls->toggleViewAction());
    view->addAction(m_info->toggleViewAction());

    QMenu* simulation = menuBar()->addMenu(tr("&Simulation"));
    m_pauseAction = simulation->addAction(tr("&Pause"));
    m_pauseAction->setCheckable(true);
    connect(m_pauseAction, &QAction::toggled, this, [this](bool paused) {
        m_controller->setPaused(paused);
        showState();
    });
    simulation->addAction(tr("&Reset"), this, [this] { handleKey(Qt::Key_R); });

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Keyboard..."), this, &MainWindow::showKeyboardHelp,
                    QKeySequence::HelpContents);
    help->addAction(tr("&About SeaState"), this, [this] {
        QMessageBox::about(this, tr("About SeaState"),
                           tr("<b>SeaState</b> %1<br>Wind-driven ocean waves as a sum of "
                              "spectrum-based Gerstner waves (Liu, Zou, Zhou and Zhu 2006).")
                               .arg(QStringLiteral(SEASTATE_VERSION)));
    });
}

void MainWindow::buildStatusBar() {
    m_timeLabel = new QLabel;
    m_fpsLabel = new QLabel;
    m_costLabel = new QLabel;
    statusBar()->addWidget(m_timeLabel);
    statusBar()->addWidget(m_fpsLabel);
    statusBar()->addPermanentWidget(m_costLabel);
}

void MainWindow::wireControls() {
    connect(m_controls, &ControlsDock::windSpeedEdited, this,
            [this](double speed) { changeWind(speed, m_controller->windDirection()); });
    connect(m_controls, &ControlsDock::windDirectionEdited, this, [this](double degrees) {
        changeWind(m_controller->windSpeed(), core::degToRad(degrees));
    });
    connect(m_controls, &ControlsDock::seaSettingsApplied, this, [this] {
        const core::Scenario edited = m_controls->seaSettings(m_controller->scenario());
        try {
            m_controller->load(edited);
        } catch (const std::exception& error) {
            showError(tr("Sea settings"), QString::fromStdString(error.what()));
            m_controls->showSeaSettings(m_controller->scenario());
            return;
        }
        attachSurface();
        showState();
    });
    connect(m_controls, &ControlsDock::choppinessEdited, this, [this](double lambda) {
        try {
            m_controller->setChoppiness(lambda);
        } catch (const std::exception& error) {
            showError(tr("Choppiness"), QString::fromStdString(error.what()));
        }
    });
    connect(m_controls, &ControlsDock::playToggled, this,
            [this](bool playing) { m_pauseAction->setChecked(!playing); });
    connect(m_controls, &ControlsDock::timeScaleEdited, this, [this](double scale) {
        try {
            m_controller->setTimeScale(scale);
        } catch (const std::exception& error) {
            showError(tr("Time scale"), QString::fromStdString(error.what()));
        }
    });
    connect(m_controls, &ControlsDock::resetClicked, this, [this] { handleKey(Qt::Key_R); });
    connect(m_controls, &ControlsDock::coloringEdited, this, [this] {
        vis::ColoringOptions options = m_controls->coloring();
        options.showScalarBar = m_scalarBarAction->isChecked();
        if (!options.automaticRange && !(options.rangeMin < options.rangeMax)) {
            return; // wait until the user has finished typing a valid range
        }
        applyColoring(options);
    });
}

void MainWindow::attachSurface() {
    m_scene->setSurface(m_controller->surface().polyData());
    m_scene->followViewpoint(m_controller->viewX(), m_controller->viewZ());
}

void MainWindow::resetView() {
    const core::ViewGrid& grid = m_controller->grid();
    // About half the finest level's width: close enough to see the short waves.
    const double distance =
        0.5 * (grid.maxX() - grid.minX()) / std::pow(2.0, grid.params().levels - 1);
    m_scene->resetCamera(m_controller->viewX(), m_controller->viewZ(), std::max(distance, 10.0),
                         m_controller->windDirection());
}

void MainWindow::applyColoring(const vis::ColoringOptions& options) {
    try {
        // Evaluate J only while it is shown; every other array is cheap or needed for shading.
        const unsigned arrays =
            options.field == vis::ColorField::Jacobian
                ? vis::kAllSurfaceArrays
                : (vis::kAllSurfaceArrays & ~static_cast<unsigned>(vis::kArrayJacobian));
        if (arrays != m_controller->surfaceArrays()) {
            m_controller->setSurfaceArrays(arrays);
            attachSurface();
        }
        m_scene->setColoring(options);
    } catch (const std::exception& error) {
        showError(tr("Colour range"), QString::fromStdString(error.what()));
        return;
    }
    m_controls->showColoring(options);
    const QSignalBlocker blocker(m_scalarBarAction);
    m_scalarBarAction->setChecked(options.showScalarBar);
}

void MainWindow::setSpectrumOverlay(bool visible) {
    m_scene->overlays().setSpectrumVisible(visible);
    const QSignalBlocker blocker(m_spectrumAction);
    m_spectrumAction->setChecked(visible);
    refreshOverlays();
}

void MainWindow::setAmplitudeOverlay(bool visible) {
    m_scene->overlays().setAmplitudesVisible(visible);
    const QSignalBlocker blocker(m_amplitudeAction);
    m_amplitudeAction->setChecked(visible);
    refreshOverlays();
}

void MainWindow::changeWind(double speed, double direction) {
    m_controller->setWind(speed, direction);
    refreshOverlays();
    showState();
}

double MainWindow::viewpointStep() const {
    return 8.0 * m_controller->grid().spacing();
}

void MainWindow::moveViewpoint(double forward, double right) {
    // Forward is the camera's view direction projected on the sea plane.
    double position[3];
    double focal[3];
    vtkCamera* camera = m_scene->renderer()->GetActiveCamera();
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
    double fx = focal[0] - position[0];
    double fz = focal[2] - position[2];
    const double length = std::hypot(fx, fz);
    if (length < 1e-9) {
        fx = 1.0;
        fz = 0.0;
    } else {
        fx /= length;
        fz /= length;
    }
    // right = forward x up = (-fz, fx) on the xz plane (y up).
    const double step = viewpointStep();
    m_controller->moveViewpoint(step * (forward * fx - right * fz),
                                step * (forward * fz + right * fx));
    m_scene->followViewpoint(m_controller->viewX(), m_controller->viewZ());
}

bool MainWindow::handleKey(int key) {
    switch (key) {
    case Qt::Key_W:
    case Qt::Key_Up:
        moveViewpoint(1.0, 0.0);
        return true;
    case Qt::Key_S:
    case Qt::Key_Down:
        moveViewpoint(-1.0, 0.0);
        return true;
    case Qt::Key_A:
    case Qt::Key_Left:
        moveViewpoint(0.0, -1.0);
        return true;
    case Qt::Key_D:
    case Qt::Key_Right:
        moveViewpoint(0.0, 1.0);
        return true;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        changeWind(m_controller->windSpeed() + kWindSpeedStep, m_controller->windDirection());
        return true;
    case Qt::Key_Minus:
    case Qt::Key_Underscore:
        changeWind(std::max(0.0, m_controller->windSpeed() - kWindSpeedStep),
                   m_controller->windDirection());
        return true;
    case Qt::Key_BracketLeft:
        changeWind(m_controller->windSpeed(),
                   m_controller->windDirection() - core::degToRad(kWindTurnStepDeg));
        return true;
    case Qt::Key_BracketRight:
        changeWind(m_controller->windSpeed(),
                   m_controller->windDirection() + core::degToRad(kWindTurnStepDeg));
        return true;
    case Qt::Key_Space:
        m_pauseAction->toggle();
        return true;
    case Qt::Key_R:
        m_controller->reset();
        attachSurface();
        resetView();
        refreshOverlays();
        showState();
        return true;
    case Qt::Key_F: {
        const bool show =
            !(m_scene->overlays().spectrumVisible() || m_scene->overlays().amplitudesVisible());
        setSpectrumOverlay(show);
        setAmplitudeOverlay(show);
        return true;
    }
    default:
        return false;
    }
}

void MainWindow::keyPressEvent(QKeyEvent* event) {
    if (event->modifiers() & (Qt::ControlModifier | Qt::AltModifier)) {
        QMainWindow::keyPressEvent(event);
        return;
    }
    if (!handleKey(event->key())) {
        QMainWindow::keyPressEvent(event);
    }
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    // The 3D view would hand keys to VTK; the window's keyboard table comes first.
    if (watched == m_view && event->type() == QEvent::KeyPress) {
        auto* key = static_cast<QKeyEvent*>(event);
        if (!(key->modifiers() & (Qt::ControlModifier | Qt::AltModifier)) &&
            handleKey(key->key())) {
            return true;
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

void MainWindow::refreshOverlays() {
    vis::ChartOverlays& overlays = m_scene->overlays();
    if (overlays.spectrumVisible()) {
        overlays.setSpectrum(m_controller->spectrumChart());
    }
    if (overlays.amplitudesVisible()) {
        overlays.setAmplitudes(m_controller->amplitudeChart());
        overlays.setHistory(m_controller->history());
    }
}

void MainWindow::frame() {
    const double wallDt = static_cast<double>(m_clock.nsecsElapsed()) * 1e-9;
    m_clock.restart();
    m_controller->advance(wallDt);
    m_controller->updateSurface();
    const auto update = Clock::now();
    m_scene->updateColoring();
    const int width = m_view->width() * m_view->devicePixelRatio();
    const int height = m_view->height() * m_view->devicePixelRatio();
    if (width != m_overlayWidth || height != m_overlayHeight) {
        m_scene->overlays().layout(width, height);
        m_overlayWidth = width;
        m_overlayHeight = height;
    }
    if (!m_chartClock.isValid() ||
        static_cast<double>(m_chartClock.elapsed()) >= 1000.0 / kChartHz) {
        refreshOverlays();
        m_chartClock.restart();
    }
    m_scene->followViewpoint(m_controller->viewX(), m_controller->viewZ());
    m_simulationMs = m_controller->timings().simulation;
    m_vtkMs = m_controller->timings().vtkUpdate + msSince(update);
    const auto render = Clock::now();
    m_renderWindow->Render();
    m_renderMs = msSince(render);
    ++m_framesSinceStatus;
    if (m_statusClock.elapsed() >= 500) {
        m_fps = 1000.0 * m_framesSinceStatus / static_cast<double>(m_statusClock.elapsed());
        m_framesSinceStatus = 0;
        m_statusClock.restart();
        showState();
    }
}

BenchmarkResult MainWindow::benchmark(int frames, bool simulate) {
    m_timer.stop();
    BenchmarkResult result;
    const vis::ChartOverlays& overlays = m_scene->overlays();
    const int drawsBefore = overlays.chartRenders();
    const double drawSecondsBefore = overlays.chartRenderSeconds();
    const auto begin = Clock::now();
    for (int i = 0; i < frames; ++i) {
        if (simulate) {
            // Fixed 1/30 s steps so the work does not depend on the frame rate reached.
            m_controller->advance(1.0 / 30.0);
            m_controller->updateSurface();
            const auto update = Clock::now();
            m_scene->updateColoring();
            if (!m_chartClock.isValid() ||
                static_cast<double>(m_chartClock.elapsed()) >= 1000.0 / kChartHz) {
                refreshOverlays(); // as often as frame() does
                m_chartClock.restart();
            }
            result.simulationMs += m_controller->timings().simulation;
            result.vtkUpdateMs += m_controller->timings().vtkUpdate + msSince(update);
        } else {
            // Re-upload what a real frame changes: the points and the point arrays.
            vtkPolyData* surface = m_controller->surface().polyData();
            surface->GetPoints()->Modified();
            for (int a = 0; a < surface->GetPointData()->GetNumberOfArrays(); ++a) {
                surface->GetPointData()->GetArray(a)->Modified();
            }
            surface->Modified();
        }
        const auto render = Clock::now();
        m_renderWindow->Render();
        m_renderWindow->WaitForCompletion();
        result.renderMs += msSince(render);
        QApplication::processEvents(); // let the widget show the frame
    }
    const double totalMs = msSince(begin);
    const double n = std::max(frames, 1);
    result.simulationMs /= n;
    result.vtkUpdateMs /= n;
    result.renderMs /= n;
    result.fps = 1000.0 * n / totalMs;
    result.chartDraws = overlays.chartRenders() - drawsBefore;
    if (result.chartDraws > 0) {
        result.chartDrawMs =
            1000.0 * (overlays.chartRenderSeconds() - drawSecondsBefore) / result.chartDraws;
    }
    m_clock.restart();
    m_timer.start();
    return result;
}

void MainWindow::showState() {
    const double t = m_controller->time();
    m_timeLabel->setText(tr("t = %1 s%2")
                             .arg(t, 0, 'f', 1)
                             .arg(m_controller->paused() ? tr(" (paused)") : QString()));
    m_fpsLabel->setText(tr("%1 fps").arg(m_fps, 0, 'f', 1));
    m_costLabel->setText(tr("simulation %1 ms  VTK update %2 ms  render %3 ms")
                             .arg(m_simulationMs, 0, 'f', 2)
                             .arg(m_vtkMs, 0, 'f', 2)
                             .arg(m_renderMs, 0, 'f', 1));
    // Wind edits go from the dock to the session only: the dock is shown the wind when it
    // changed elsewhere (schedule, keys), never given back the value it sent.
    const double speed = m_controller->windSpeed();
    const double degrees = core::radToDeg(m_controller->windDirection());
    const double dialDegrees = std::fmod(std::round(std::fmod(degrees, 360.0) + 360.0), 360.0);
    if (speed != m_controls->windSpeed() || dialDegrees != m_controls->windDirectionDeg()) {
        m_controls->showWind(speed, degrees);
    }
    m_controls->showPaused(m_controller->paused());
    m_info->showInfo(m_controller->info(), m_simulationMs + m_vtkMs, m_renderMs);
    const QSignalBlocker blocker(m_pauseAction);
    m_pauseAction->setChecked(m_controller->paused());
}

void MainWindow::showError(const QString& title, const QString& text) {
    m_lastError = text;
    // Window-modal and non-blocking: the sea keeps moving behind the message.
    auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
    box->setObjectName("errorMessage");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

bool MainWindow::loadScenario(const QString& path) {
    try {
        m_controller->load(loadScenarioFile(path.toStdString()));
    } catch (const std::exception& error) {
        showError(tr("Open scenario"), QString::fromStdString(error.what()));
        return false;
    }
    showLoaded(path);
    return true;
}

bool MainWindow::loadBuoySpectrum(const QString& path, const QString& record) {
    try {
        m_controller->load(measuredScenario(path.toStdString(), record.toStdString()));
    } catch (const std::exception& error) {
        showError(tr("Open buoy spectrum"), QString::fromStdString(error.what()));
        return false;
    }
    showLoaded(path);
    return true;
}

void MainWindow::showLoaded(const QString& path) {
    m_lastFolder = QFileInfo(path).absolutePath();
    m_controls->showSeaSettings(m_controller->scenario());
    attachSurface();
    resetView();
    refreshOverlays();
    showState();
    setWindowTitle(tr("SeaState - %1").arg(QFileInfo(path).fileName()));
}

bool MainWindow::saveScenario(const QString& path) {
    try {
        const std::string json = scenarioToJson(m_controller->scenario());
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text) ||
            file.write(json.data(), static_cast<qint64>(json.size())) !=
                static_cast<qint64>(json.size())) {
            throw std::runtime_error("cannot write " + path.toStdString());
        }
    } catch (const std::exception& error) {
        showError(tr("Save scenario"), QString::fromStdString(error.what()));
        return false;
    }
    m_lastFolder = QFileInfo(path).absolutePath();
    return true;
}

bool MainWindow::saveScreenshot(const QString& path, bool view) {
    try {
        if (view) {
            vis::writePng(vis::captureImage(m_renderWindow), path.toStdString());
        } else {
            m_renderWindow->Render();
            if (!grab().save(path, "PNG")) {
                throw std::runtime_error("cannot write " + path.toStdString());
            }
        }
    } catch (const std::exception& error) {
        showError(tr("Screenshot"), QString::fromStdString(error.what()));
        return false;
    }
    m_lastFolder = QFileInfo(path).absolutePath();
    return true;
}

void MainWindow::openScenarioDialog() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open scenario"), m_lastFolder,
                                                      tr("Scenarios (*.json);;All files (*)"));
    if (!path.isEmpty()) {
        loadScenario(path);
    }
}

void MainWindow::openBuoyDialog() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open buoy spectrum"), m_lastFolder,
        tr("NDBC spectra (*.data_spec *.txt *.txt.gz *.gz);;CSV tables (*.csv);;All files (*)"));
    if (path.isEmpty()) {
        return;
    }
    QStringList times;
    try {
        for (const std::string& time : MeasuredSource(path.toStdString()).times()) {
            times << QString::fromStdString(time);
        }
    } catch (const std::exception& error) {
        showError(tr("Open buoy spectrum"), QString::fromStdString(error.what()));
        return;
    }
    QString record;
    if (times.size() > 1) {
        bool chosen = false;
        record = QInputDialog::getItem(this, tr("Open buoy spectrum"),
                                       tr("Record (%1 in the file):").arg(times.size()), times, 0,
                                       false, &chosen);
        if (!chosen) {
            return;
        }
    }
    loadBuoySpectrum(path, record);
}

void MainWindow::saveScenarioDialog() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save scenario"), m_lastFolder,
                                                tr("Scenarios (*.json)"));
    if (!path.isEmpty()) {
        if (QFileInfo(path).suffix().isEmpty()) {
            path += QStringLiteral(".json");
        }
        saveScenario(path);
    }
}

void MainWindow::screenshotDialog(bool view) {
    QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), m_lastFolder,
                                                tr("PNG images (*.png)"));
    if (!path.isEmpty()) {
        if (QFileInfo(path).suffix().isEmpty()) {
            path += QStringLiteral(".png");
        }
        saveScreenshot(path, view);
    }
}

void MainWindow::exportDialog() {
    if (exportRunning()) {
        showError(tr("Export"), tr("An export is already running."));
        return;
    }
    // The export replays the session from t = 0 with the user's edits: it writes what was shown.
    ExportDialog dialog(m_controller->session().scenario(),
                        QDir(m_lastFolder.isEmpty() ? QDir::homePath() : m_lastFolder)
                            .filePath(QStringLiteral("seastate-export")),
                        this);
    if (dialog.exec() == QDialog::Accepted) {
        m_lastFolder = QFileInfo(dialog.request().directory).absolutePath();
        ExportRequest request = dialog.request();
        request.edits = m_controller->session().edits();
        startExport(request);
    }
}

ExportJob* MainWindow::startExport(const ExportRequest& request) {
    if (exportRunning()) {
        return nullptr;
    }
    m_exportThread = new QThread(this);
    m_exportJob = new ExportJob(request);
    m_exportJob->moveToThread(m_exportThread);
    const int total = exportFrameCount(request.duration, request.fps);
    m_progress = new QProgressDialog(tr("Exporting to %1").arg(request.directory), tr("Cancel"), 0,
                                     total, this);
    m_progress->setWindowTitle(tr("Export"));
    m_progress->setWindowModality(Qt::NonModal); // the view stays live
    m_progress->setMinimumDuration(0);
    m_progress->setAutoClose(false);
    m_progress->setAutoReset(false);
    m_progress->setValue(0);
    ExportJob* job = m_exportJob;
    connect(m_progress, &QProgressDialog::canceled, this, [job] { job->cancel(); });
    connect(m_exportThread, &QThread::started, job, &ExportJob::run);
    connect(job, &ExportJob::progress, this, [this](int written, int) {
        if (m_progress) {
            m_progress->setValue(written);
        }
    });
    connect(job, &ExportJob::finished, this, [this](bool ok, const QString& message) {
        if (m_progress) {
            m_progress->close();
            m_progress->deleteLater();
        }
        m_exportThread->quit();
        m_exportThread->wait();
        m_exportThread->deleteLater();
        m_exportJob->deleteLater();
        m_exportThread = nullptr;
        m_exportJob = nullptr;
        if (ok) {
            statusBar()->showMessage(message, 10000);
        } else {
            showError(tr("Export"), message);
        }
    });
    m_exportThread->start();
    return job;
}

void MainWindow::showKeyboardHelp() {
    QMessageBox box(QMessageBox::Information, tr("Keyboard"), QString::fromUtf8(kKeyboardHelp),
                    QMessageBox::Ok, this);
    box.setTextFormat(Qt::RichText);
    box.exec();
}

void MainWindow::restoreSettings() {
    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
    m_lastFolder = settings.value("files/lastFolder", QDir::homePath()).toString();
    vis::ColoringOptions options = m_scene->coloring();
    try {
        options.field = vis::parseColorField(
            settings.value("view/field", QString::fromStdString(vis::toString(options.field)))
                .toString()
                .toStdString());
        options.colormap = vis::parseColormap(
            settings.value("view/colormap", QString::fromStdString(vis::toString(options.colormap)))
                .toString()
                .toStdString());
    } catch (const std::invalid_argument&) {
        options = vis::ColoringOptions{}; // a damaged settings file falls back to the defaults
    }
    applyColoring(options);
    setSpectrumOverlay(settings.value("view/spectrum", true).toBool());
    setAmplitudeOverlay(settings.value("view/amplitudes", true).toBool());
}

void MainWindow::saveSettings() {
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    settings.setValue("files/lastFolder", m_lastFolder);
    settings.setValue("view/field",
                      QString::fromStdString(vis::toString(m_scene->coloring().field)));
    settings.setValue("view/colormap",
                      QString::fromStdString(vis::toString(m_scene->coloring().colormap)));
    settings.setValue("view/spectrum", m_scene->overlays().spectrumVisible());
    settings.setValue("view/amplitudes", m_scene->overlays().amplitudesVisible());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    saveSettings();
    if (m_exportJob != nullptr) {
        m_exportJob->cancel(); // the destructor waits for the frame being written
    }
    event->accept();
}

} // namespace seastate::app
