// The main window's wiring: menus, docks, keyboard, frame loop, files, export and settings.
#include "MainWindow.h"

#include "CameraMath.h"
#include "ControlsDock.h"
#include "ExportDialog.h"
#include "ExportRunner.h"
#include "FramePresenter.h"
#include "GuiDialogs.h"
#include "GuiSettings.h"
#include "InfoPanel.h"
#include "SeaInteractorStyle.h"
#include "ViewActions.h"
#include "measured/MeasuredFiles.h"
#include "scenario/ScenarioJson.h"

#include <seastate/core/Angles.h>
#include <seastate/vis/SurfaceArrays.h>
#include <seastate/vis/SurfacePolyData.h>

#include <QAction>
#include <QCloseEvent>
#include <QDir>
#include <QFileInfo>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <exception>
#include <functional>
#include <optional>

namespace seastate::app {
namespace {

constexpr double kWindSpeedStep = 1.0;    // m/s per +/- press
constexpr double kWindTurnStepDeg = 15.0; // deg per [ ] press

} // namespace

vtkStandardNewMacro(SeaInteractorStyle)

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
    m_actions = new ViewActions(this);
    m_presenter = new FramePresenter(*m_controller, *m_scene, m_renderWindow, m_view, this);
    m_export = new ExportRunner(this);

    buildMenus();
    buildStatusBar();
    wireActions();
    wireControls();
    attachSurface();
    resetView();
    restoreSettings();
    m_controls->showSeaSettings(m_controller->scenario());
    m_controls->showChoppiness(m_controller->choppiness());
    m_controls->showTimeScale(m_controller->timeScale());
    showState();
    m_presenter->start();
}

MainWindow::~MainWindow() {
    delete m_export; // waits for the frames being written, while the rest still exists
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
    m_actions->fillViewMenu(view);
    view->addSeparator();
    view->addAction(m_controls->toggleViewAction());
    view->addAction(m_info->toggleViewAction());
    m_actions->fillSimulationMenu(menuBar()->addMenu(tr("&Simulation")));

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(
        tr("&Keyboard..."), this, [this] { showKeyboardHelp(this); }, QKeySequence::HelpContents);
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

void MainWindow::wireActions() {
    connect(m_actions->pause(), &QAction::toggled, this, [this](bool paused) {
        m_controller->setPaused(paused);
        showState();
    });
    connect(m_actions->reset(), &QAction::triggered, this, &MainWindow::reset);
    connect(m_actions->overlays(), &QAction::toggled, this, [this](bool show) {
        setSpectrumOverlay(show);
        setAmplitudeOverlay(show);
    });
    connect(m_actions->spectrumOverlay(), &QAction::toggled, this, &MainWindow::setSpectrumOverlay);
    connect(m_actions->amplitudeOverlay(), &QAction::toggled, this,
            &MainWindow::setAmplitudeOverlay);
    connect(m_actions, &ViewActions::coloringChosen, this, &MainWindow::applyColoring);
    connect(m_actions->resetCamera(), &QAction::triggered, this, &MainWindow::resetView);
    connect(m_presenter, &FramePresenter::statsChanged, this, &MainWindow::showState);
    connect(m_export, &ExportRunner::finished, this, [this](bool ok, const QString& message) {
        if (ok) {
            statusBar()->showMessage(message, 10000);
        } else {
            showError(tr("Export"), message);
        }
    });
    m_controls->usePauseAction(m_actions->pause());
}

void MainWindow::wireControls() {
    connect(m_controls, &ControlsDock::windSpeedEdited, this,
            [this](double speed) { changeWind(speed, m_controller->windDirection()); });
    connect(m_controls, &ControlsDock::windDirectionEdited, this, [this](double degrees) {
        changeWind(m_controller->windSpeed(), core::degToRad(degrees));
    });
    connect(m_controls, &ControlsDock::seaSettingsApplied, this, [this] {
        const core::Scenario edited = m_controls->seaSettings(m_controller->scenario());
        if (!guarded(tr("Sea settings"), [&] { m_controller->load(edited); })) {
            m_controls->showSeaSettings(m_controller->scenario());
            return;
        }
        attachSurface();
        showState();
    });
    connect(m_controls, &ControlsDock::choppinessEdited, this, [this](double lambda) {
        guarded(tr("Choppiness"), [&] { m_controller->setChoppiness(lambda); });
    });
    connect(m_controls, &ControlsDock::timeScaleEdited, this, [this](double scale) {
        guarded(tr("Time scale"), [&] { m_controller->setTimeScale(scale); });
    });
    connect(m_controls, &ControlsDock::resetClicked, m_actions->reset(), &QAction::trigger);
    connect(m_controls, &ControlsDock::coloringEdited, this, [this] {
        vis::ColoringOptions options = m_controls->coloring();
        options.showScalarBar = m_actions->scalarBar()->isChecked();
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
    m_scene->resetCamera(m_controller->viewX(), m_controller->viewZ(),
                         resetDistance(m_controller->grid()), m_controller->windDirection());
}

void MainWindow::reset() {
    m_controller->reset();
    attachSurface();
    resetView();
    refreshOverlays();
    showState();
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
    m_actions->showColoring(options);
}

void MainWindow::setSpectrumOverlay(bool visible) {
    m_scene->overlays().setSpectrumVisible(visible);
    m_actions->showOverlays(visible, m_scene->overlays().amplitudesVisible());
    refreshOverlays();
}

void MainWindow::setAmplitudeOverlay(bool visible) {
    m_scene->overlays().setAmplitudesVisible(visible);
    m_actions->showOverlays(m_scene->overlays().spectrumVisible(), visible);
    refreshOverlays();
}

void MainWindow::refreshOverlays() {
    m_presenter->refreshOverlays();
}

void MainWindow::changeWind(double speed, double direction) {
    m_controller->setWind(speed, direction);
    refreshOverlays();
    showState();
}

double MainWindow::viewpointStep() const {
    return app::viewpointStep(m_controller->grid());
}

void MainWindow::moveViewpoint(double forward, double right) {
    double position[3];
    double focal[3];
    vtkCamera* camera = m_scene->renderer()->GetActiveCamera();
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
    const PlaneStep step = viewpointMove(position, focal, forward, right, viewpointStep());
    m_controller->moveViewpoint(step.dx, step.dz);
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
    case Qt::Key_BracketRight:
        changeWind(m_controller->windSpeed(),
                   m_controller->windDirection() + core::degToRad(key == Qt::Key_BracketLeft
                                                                      ? -kWindTurnStepDeg
                                                                      : kWindTurnStepDeg));
        return true;
    // Space, R and F are the shortcuts of shared actions; a key that reaches here (the window
    // not active, say) triggers the same action.
    case Qt::Key_Space:
        m_actions->pause()->toggle();
        return true;
    case Qt::Key_R:
        m_actions->reset()->trigger();
        return true;
    case Qt::Key_F:
        m_actions->overlays()->toggle();
        return true;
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

void MainWindow::frame() {
    m_presenter->frame();
}

BenchmarkResult MainWindow::benchmark(int frames, bool simulate) {
    return benchmarkFrames(*m_presenter, frames, simulate);
}

void MainWindow::showState() {
    const FrameStats& stats = m_presenter->stats();
    m_timeLabel->setText(tr("t = %1 s%2")
                             .arg(m_controller->time(), 0, 'f', 1)
                             .arg(m_controller->paused() ? tr(" (paused)") : QString()));
    m_fpsLabel->setText(tr("%1 fps").arg(stats.fps, 0, 'f', 1));
    m_costLabel->setText(tr("simulation %1 ms  VTK update %2 ms  render %3 ms")
                             .arg(stats.simulationMs, 0, 'f', 2)
                             .arg(stats.vtkMs, 0, 'f', 2)
                             .arg(stats.renderMs, 0, 'f', 1));
    m_controls->showWind(m_controller->windSpeed(), core::radToDeg(m_controller->windDirection()));
    m_info->showInfo(m_controller->info(), stats.simulationMs + stats.vtkMs, stats.renderMs);
    m_actions->showPaused(m_controller->paused());
}

bool MainWindow::guarded(const QString& title, const std::function<void()>& change) {
    try {
        change();
        return true;
    } catch (const std::exception& error) {
        showError(title, QString::fromStdString(error.what()));
        return false;
    }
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
    return load(tr("Open scenario"), path, [&] { return loadScenarioFile(path.toStdString()); });
}

bool MainWindow::loadBuoySpectrum(const QString& path, const QString& record) {
    return load(tr("Open buoy spectrum"), path,
                [&] { return measuredScenario(path.toStdString(), record.toStdString()); });
}

bool MainWindow::load(const QString& title, const QString& path,
                      const std::function<core::Scenario()>& read) {
    if (!guarded(title, [&] { m_controller->load(read()); })) {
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
    if (!guarded(tr("Save scenario"), [&] { writeScenarioFile(path, m_controller->scenario()); })) {
        return false;
    }
    m_lastFolder = QFileInfo(path).absolutePath();
    return true;
}

bool MainWindow::saveScreenshot(const QString& path, bool view) {
    if (!guarded(tr("Screenshot"), [&] { writeScreenshot(path, view, this, m_renderWindow); })) {
        return false;
    }
    m_lastFolder = QFileInfo(path).absolutePath();
    return true;
}

void MainWindow::openScenarioDialog() {
    const QString path = askOpenPath(this, tr("Open scenario"), m_lastFolder,
                                     tr("Scenarios (*.json);;All files (*)"));
    if (!path.isEmpty()) {
        loadScenario(path);
    }
}

void MainWindow::openBuoyDialog() {
    const QString path = askOpenPath(
        this, tr("Open buoy spectrum"), m_lastFolder,
        tr("NDBC spectra (*.data_spec *.txt *.txt.gz *.gz);;CSV tables (*.csv);;All files (*)"));
    if (path.isEmpty()) {
        return;
    }
    std::optional<QString> record;
    if (guarded(tr("Open buoy spectrum"), [&] { record = askBuoyRecord(this, path); }) && record) {
        loadBuoySpectrum(path, *record);
    }
}

void MainWindow::saveScenarioDialog() {
    const QString path = askSavePath(this, tr("Save scenario"), m_lastFolder,
                                     tr("Scenarios (*.json)"), QStringLiteral("json"));
    if (!path.isEmpty()) {
        saveScenario(path);
    }
}

void MainWindow::screenshotDialog(bool view) {
    const QString path = askSavePath(this, tr("Save screenshot"), m_lastFolder,
                                     tr("PNG images (*.png)"), QStringLiteral("png"));
    if (!path.isEmpty()) {
        saveScreenshot(path, view);
    }
}

void MainWindow::exportDialog() {
    if (exportRunning()) {
        showError(tr("Export"), tr("An export is already running."));
        return;
    }
    ExportDialog dialog(m_controller->scenario(),
                        QDir(m_lastFolder.isEmpty() ? QDir::homePath() : m_lastFolder)
                            .filePath(QStringLiteral("seastate-export")),
                        this);
    if (dialog.exec() == QDialog::Accepted) {
        m_lastFolder = QFileInfo(dialog.request().directory).absolutePath();
        startExport(dialog.request());
    }
}

ExportJob* MainWindow::startExport(const ExportRequest& request) {
    return m_export->start(request);
}

bool MainWindow::exportRunning() const {
    return m_export->running();
}

void MainWindow::restoreSettings() {
    const GuiSettings settings = loadGuiSettings(m_scene->coloring());
    restoreGeometry(settings.geometry);
    restoreState(settings.state);
    m_lastFolder = settings.lastFolder;
    applyColoring(settings.coloring);
    setSpectrumOverlay(settings.spectrumOverlay);
    setAmplitudeOverlay(settings.amplitudeOverlay);
}

void MainWindow::saveSettings() {
    GuiSettings settings;
    settings.geometry = saveGeometry();
    settings.state = saveState();
    settings.lastFolder = m_lastFolder;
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
