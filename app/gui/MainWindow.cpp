// The main window's wiring: menus, docks, keyboard, frame loop, files, export and settings.
#include "MainWindow.h"

#include "CameraMath.h"
#include "ChartSaving.h"
#include "ChartsDock.h"
#include "ControlsDock.h"
#include "DirectionsDock.h"
#include "DockLayout.h"
#include "ExportRunner.h"
#include "FileActions.h"
#include "FramePresenter.h"
#include "GaugeDock.h"
#include "GuiDialogs.h"
#include "GuiSettings.h"
#include "InfoPanel.h"
#include "KeyTable.h"
#include "OrientationTriad.h"
#include "SavableCharts.h"
#include "SeaInteractorStyle.h"
#include "Timeline.h"
#include "ViewActions.h"
#include "WheelGuard.h"

#include <seastate/core/Angles.h>
#include <seastate/core/Compass.h>
#include <seastate/vis/SurfaceArrays.h>
#include <seastate/vis/SurfacePolyData.h>

#include <QAction>
#include <QCloseEvent>
#include <QFileInfo>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMouseEvent>
#include <QScrollArea>
#include <QStatusBar>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkVersion.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>

namespace seastate::app {
namespace {

/// "159 deg true (SSE)": the bearing things travelling toward theta (rad) come from.
std::string compassText(double theta) {
    const double from = core::bearingFrom(theta);
    return std::to_string(static_cast<int>(std::lround(from)) % 360) + " deg true (" +
           core::compassPoint(from) + ")";
}

// `content` in a frameless scroll area that scrolls when it is narrower or lower than the
// content's minimum size, so that a dock never sets the window's minimum width.
QScrollArea* scrolledSideways(QWidget* content) {
    auto* scroll = new QScrollArea;
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidgetResizable(true);
    scroll->setWidget(content);
    return scroll;
}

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
    m_style = style;
    m_style->setLimits([this] { return cameraLimits(); });
    m_triad = makeOrientationTriad(m_renderWindow->GetInteractor());
    m_view->installEventFilter(this);
    m_view->setFocusPolicy(Qt::StrongFocus);
    setCentralWidget(m_view);

    m_actions = new ViewActions(this);
    m_timeline = new Timeline(m_actions->pause(), this);
    addToolBar(Qt::BottomToolBarArea, m_timeline);
    m_controls = new ControlsDock(this);
    addDockWidget(Qt::LeftDockWidgetArea, m_controls);
    m_info = new InfoPanel(this);
    addDockWidget(Qt::LeftDockWidgetArea, m_info);
    m_charts = new ChartsDock(m_scene->overlays(), this);
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea); // the charts span the 3D view only
    addDockWidget(Qt::BottomDockWidgetArea, m_charts);
    m_gauges = new GaugeDock(*m_controller, this);
    // Its row of buttons and boxes would otherwise make the window wider than asked (1178 px
    // for 1024 at three gauges): narrower, it scrolls sideways.
    m_gauges->setWidget(scrolledSideways(m_gauges->widget()));
    addDockWidget(Qt::BottomDockWidgetArea, m_gauges);
    tabifyDockWidget(m_charts, m_gauges); // a tab beside the charts, raised when a gauge is placed
    m_gauges->hide();
    m_directions = new DirectionsDock(this);
    addDockWidget(Qt::BottomDockWidgetArea, m_directions);
    tabifyDockWidget(m_charts, m_directions); // a tab behind the charts: fed only when raised
    m_charts->raise();
    m_gaugeMarkers = std::make_unique<vis::GaugeMarkers>();
    m_gaugeMarkers->attach(m_scene->renderer());
    WheelGuard::protect(m_controls);
    WheelGuard::protect(m_info);
    WheelGuard::protect(m_timeline);
    WheelGuard::protect(m_gauges);
    m_presenter = new FramePresenter(*m_controller, *m_scene, m_renderWindow, m_charts, this);
    m_presenter->setDirections(m_directions);
    // A tab raised shows the current components at once, not at the next refresh.
    connect(m_directions, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible) {
            refreshOverlays();
            // Raised: tall enough for its square polar chart; a timer, as the tab's geometry is
            // settled only once the event that raised it is done.
            QTimer::singleShot(0, this, &MainWindow::fitDirections);
        }
    });
    connect(m_charts, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible && m_directionsEnlarged) {
            m_directionsEnlarged = false;
            resizeDocks({m_charts}, {dockSizes(size()).bottomHeight}, Qt::Vertical);
        }
    });
    m_export = new ExportRunner(this);
    m_files = new FileActions(*m_controller, *m_export, m_renderWindow, this);
    m_chartSaving = new ChartSaving(this);
    addSavableCharts();

    buildMenus();
    buildStatusBar();
    wireActions();
    wireControls();
    wireTimeline();
    wireGauges();
    attachSurface();
    resetView();
    resetLayout();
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

void MainWindow::addSavableCharts() {
    registerSavableCharts(*m_chartSaving, *m_controller, m_scene->overlays(), *m_charts, *m_gauges,
                          *m_directions);
    connect(m_chartSaving, &ChartSaving::failed, this, &MainWindow::showError);
    connect(m_chartSaving, &ChartSaving::saved, this,
            [this](const QString& message) { statusBar()->showMessage(message, 10000); });
}

void MainWindow::buildMenus() {
    m_files->fillFileMenu(menuBar()->addMenu(tr("&File")), m_chartSaving->menu());

    QMenu* view = menuBar()->addMenu(tr("&View"));
    m_actions->fillViewMenu(view);
    view->addSeparator();
    view->addAction(m_controls->toggleViewAction());
    view->addAction(m_info->toggleViewAction());
    view->addAction(m_gauges->toggleViewAction());
    view->addAction(m_directions->toggleViewAction());
    QMenu* simulation = menuBar()->addMenu(tr("&Simulation"));
    m_actions->fillSimulationMenu(simulation);
    simulation->addSeparator();
    m_timeline->fillSimulationMenu(simulation);
    simulation->addSeparator();
    simulation->addAction(m_gauges->placeByClick());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(
        tr("&Keyboard..."), this, [this] { showKeyboardHelp(this); }, QKeySequence::HelpContents);
    help->addAction(tr("&About SeaState"), this,
                    [this] { QMessageBox::about(this, tr("About SeaState"), aboutText()); });
}

QString MainWindow::aboutText() const {
    // The OpenGL version as the driver reports it, e.g. "4.5 (Core Profile) Mesa 22.3.6".
    QString openGl = tr("unknown");
    const QStringList report = QString::fromUtf8(m_renderWindow->ReportCapabilities()).split('\n');
    for (const QString& line : report) {
        if (line.contains("OpenGL version string:")) {
            openGl = line.section(':', 1).trimmed();
        }
    }
    return tr("<b>SeaState</b> %1<br>Wind-driven ocean waves as a sum of spectrum-based Gerstner "
              "waves (Liu, Zou, Zhou and Zhu 2006).<br><br>Qt %2, VTK %3, OpenGL %4<br>Licence: "
              "%5")
        .arg(QStringLiteral(SEASTATE_VERSION), QString::fromLatin1(qVersion()),
             QString::fromLatin1(vtkVersion::GetVTKVersion()), openGl.toHtmlEscaped(),
             tr("not stated in this source tree"));
}

void MainWindow::buildStatusBar() {
    m_timeLabel = new QLabel;
    m_fpsLabel = new QLabel;
    m_costLabel = new QLabel;
    m_costLabel->setObjectName("costReadout");
    statusBar()->addWidget(m_timeLabel);
    statusBar()->addWidget(m_fpsLabel);
    m_viewLabel = new QLabel;
    m_viewLabel->setObjectName("viewReadout");
    statusBar()->addWidget(m_viewLabel);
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
    connect(m_actions->resetLayout(), &QAction::triggered, this, &MainWindow::resetLayout);
    connect(m_actions->spectrumLogScale(), &QAction::toggled, this,
            [this](bool log) { m_scene->overlays().setSpectrumLogScale(log); });
    connect(m_actions, &ViewActions::spectrumAxisChosen, this,
            [this](vis::SpectrumAxis axis) { m_scene->overlays().setSpectrumAxis(axis); });
    connect(m_actions->fixedColourRange(), &QAction::toggled, this,
            &MainWindow::setFixedColourRange);
    connect(m_actions, &ViewActions::viewPresetChosen, this, &MainWindow::applyViewPreset);
    connect(m_presenter, &FramePresenter::statsChanged, this, &MainWindow::showState);
    connect(m_files, &FileActions::loaded, this, &MainWindow::showLoaded);
    connect(m_files, &FileActions::failed, this, &MainWindow::showError);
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

void MainWindow::wireTimeline() {
    connect(m_timeline, &Timeline::seekRequested, this, &MainWindow::seek);
    for (QAction* step : {m_timeline->stepBack(), m_timeline->stepForward()}) {
        connect(step, &QAction::triggered, m_actions->pause(), [this] {
            m_actions->pause()->setChecked(true); // a step shows one frame and stays there
        });
    }
    // While the slider is held the frames do not move the time away from it.
    connect(m_timeline, &Timeline::scrubbing, this, [this](bool held) {
        m_controller->setPaused(held || m_actions->pause()->isChecked());
    });
    connect(m_presenter, &FramePresenter::frameShown, this,
            [this] { m_timeline->showTime(m_controller->time(), timelineEnd()); });
    connect(m_timeline->exportFrame(), &QAction::triggered, m_files,
            &FileActions::exportFrameDialog);
}

void MainWindow::wireGauges() {
    connect(m_gauges, &GaugeDock::gaugesChanged, this, &MainWindow::showGaugeMarkers);
    connect(m_gauges, &GaugeDock::failed, this, &MainWindow::showError);
    connect(m_gauges->placeByClick(), &QAction::toggled, this, [this](bool placing) {
        m_view->setCursor(placing ? Qt::CrossCursor : Qt::ArrowCursor);
    });
}

void MainWindow::showGaugeMarkers() {
    std::vector<std::array<double, 2>> positions;
    for (const GaugeRecord& record : m_controller->gauges().gauges()) {
        positions.push_back({record.x, record.z});
    }
    // Staffs a little taller than the highest waves of the current sea.
    m_gaugeMarkers->setGauges(positions, std::max(1.0, m_controller->info().hsTarget));
}

bool MainWindow::placeGaugeAt(const QPoint& at) {
    const qreal ratio = m_view->devicePixelRatioF();
    const std::optional<std::array<double, 3>> point =
        vis::pickSurface(m_scene->renderer(), m_scene->surfaceActor(), at.x() * ratio,
                         (m_view->height() - 1 - at.y()) * ratio);
    return point && m_gauges->addGauge((*point)[0], (*point)[2]);
}

void MainWindow::seek(double t) {
    if (guarded(tr("Timeline"), [&] { m_controller->seek(t); })) {
        m_timeline->showTime(m_controller->time(), timelineEnd());
        refreshOverlays();
        showState();
    }
}

double MainWindow::timelineEnd() const {
    const core::Scenario& scenario = m_controller->session().scenario();
    double end = std::max(scenario.output.duration, m_controller->latestTime());
    end = std::max(end, scenario.wind.back().time);
    if (!scenario.viewpoint.path.empty()) {
        end = std::max(end, scenario.viewpoint.path.back().time);
    }
    return end;
}

void MainWindow::attachSurface() {
    m_scene->setSurface(m_controller->surface().polyData());
    m_surfaceSpacing = m_controller->grid().spacing();
    m_scene->followViewpoint(m_controller->viewX(), m_controller->viewZ());
}

void MainWindow::resetView() {
    applyViewPreset(ViewPreset::Oblique);
}

void MainWindow::applyViewPreset(ViewPreset preset) {
    m_framedWavelength = peakWavelength();
    const CameraLimits limits = cameraLimits();
    const double distance = framingDistance(m_framedWavelength, m_controller->grid(), limits);
    const CameraPose pose =
        clampPose(presetPose(preset, m_controller->viewX(), m_controller->viewZ(), distance,
                             m_controller->windDirection()),
                  limits);
    m_scene->setCamera(pose.position.data(), pose.focal.data(), pose.viewUp.data(),
                       m_controller->viewX(), m_controller->viewZ(), kViewAngleDeg);
    showViewState();
}

void MainWindow::reframeIfSeaChanged() {
    const double wavelength = peakWavelength();
    if (!needsReframe(m_framedWavelength, wavelength) || m_style->dragging()) {
        return;
    }
    m_framedWavelength = wavelength;
    const CameraLimits limits = cameraLimits();
    vtkCamera* camera = m_scene->renderer()->GetActiveCamera();
    CameraPose pose;
    camera->GetPosition(pose.position.data());
    camera->GetFocalPoint(pose.focal.data());
    camera->GetViewUp(pose.viewUp.data());
    const double scale =
        framingDistance(wavelength, m_controller->grid(), limits) / camera->GetDistance();
    for (int i = 0; i < 3; ++i) {
        pose.position.at(i) = pose.focal.at(i) + scale * (pose.position.at(i) - pose.focal.at(i));
    }
    pose = clampPose(pose, limits);
    m_scene->setCamera(pose.position.data(), pose.focal.data(), pose.viewUp.data(),
                       m_controller->viewX(), m_controller->viewZ(), kViewAngleDeg);
}

double MainWindow::peakWavelength() const {
    return app::peakWavelength(m_controller->info().wPeak,
                               m_controller->model().currentSea().gravity);
}

CameraLimits MainWindow::cameraLimits() const {
    return app::cameraLimits(m_controller->grid(), m_controller->info().hsTarget);
}

QString MainWindow::viewReadout() const {
    const SeaInfo info = m_controller->info();
    const QString where =
        tr("viewpoint (%1, %2) m  camera %3 m")
            .arg(m_controller->viewX(), 0, 'f', 0)
            .arg(m_controller->viewZ(), 0, 'f', 0)
            .arg(m_scene->renderer()->GetActiveCamera()->GetDistance(), 0, 'f', 0);
    if (info.measured) {
        // A measured sea has no wind: the record says what the sea is.
        return tr("%1  measured record %2: %3")
            .arg(where,
                 QString::fromStdString(info.recordTime.empty() ? "of a table" : info.recordTime),
                 QString::fromStdString(info.recordFacts));
    }
    const double direction = m_controller->windDirection();
    return tr("%1  wind %2 m/s toward %3 deg, from %4")
        .arg(where)
        .arg(m_controller->windSpeed(), 0, 'f', 1)
        .arg(core::wrapDegrees(core::radToDeg(direction)), 0, 'f', 0)
        .arg(QString::fromStdString(compassText(direction)));
}

void MainWindow::showViewState() {
    const SeaInfo info = m_controller->info();
    if (info.measured) {
        // The arrow shows where the record's waves go, at the length of a 10 m/s wind's.
        constexpr double kMeasuredArrowSpeed = 10.0;
        m_scene->setWind(kMeasuredArrowSpeed, info.arrowDirection);
        m_scene->setArrowLabel(
            (std::isnan(info.meanDirection) ? "waves (assumed) from " : "mean waves from ") +
            compassText(info.arrowDirection));
    } else {
        m_scene->setWind(m_controller->windSpeed(), m_controller->windDirection());
        m_scene->setArrowLabel("wind from " + compassText(m_controller->windDirection()));
    }
    m_viewLabel->setText(viewReadout());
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

void MainWindow::setFixedColourRange(bool fixed) {
    vis::ColoringOptions options = m_scene->coloring();
    options.automaticRange = !fixed;
    if (fixed) {
        m_scene->currentRange(options.rangeMin, options.rangeMax);
    }
    applyColoring(options);
}

void MainWindow::resetLayout() {
    // Hidden while the charts are placed again, so it never stands beside them (which would widen
    // the window's minimum for good); shown again as a tab behind them.
    m_directions->hide();
    for (QDockWidget* dock : std::initializer_list<QDockWidget*>{m_controls, m_info, m_charts}) {
        dock->setFloating(false);
    }
    addDockWidget(Qt::LeftDockWidgetArea, m_controls);
    splitDockWidget(m_controls, m_info, Qt::Vertical);
    addDockWidget(Qt::BottomDockWidgetArea, m_charts);
    m_gauges->setFloating(false);
    tabifyDockWidget(m_charts, m_gauges);
    m_gauges->setVisible(!m_controller->gauges().empty());
    m_directions->setFloating(false);
    tabifyDockWidget(m_charts, m_directions);
    m_directions->show();
    m_controls->show();
    m_info->show();
    const vis::ChartOverlays& charts = m_scene->overlays();
    m_charts->setVisible(charts.spectrumVisible() || charts.amplitudesVisible());
    m_charts->raise();
    applyDockLayout(*this);
}

void MainWindow::fitDirections() {
    if (m_directions->isFloating() || m_directions->widget() == nullptr) {
        return;
    }
    // The square's side, plus the chart's title and axis labels (DirectionChart::layout, 80 px)
    // and what the dock has around its view (title, margins: 30 px measured under Xvfb), but never
    // more than 55 % of the window.
    constexpr int kSide = 250;
    constexpr int kChartRoom = 80 + 30;
    const int overhead = m_directions->height() - m_directions->widget()->height();
    const int wanted = std::min(kSide + kChartRoom + overhead, height() * 55 / 100);
    if (m_directions->height() < wanted) {
        resizeDocks({m_directions}, {wanted}, Qt::Vertical);
        m_directionsEnlarged = true;
    }
}

void MainWindow::setSpectrumOverlay(bool visible) {
    m_scene->overlays().setSpectrumVisible(visible);
    m_actions->showOverlays(visible, m_scene->overlays().amplitudesVisible());
    m_charts->setVisible(visible || m_scene->overlays().amplitudesVisible());
    refreshOverlays();
}

void MainWindow::setAmplitudeOverlay(bool visible) {
    m_scene->overlays().setAmplitudesVisible(visible);
    m_actions->showOverlays(m_scene->overlays().spectrumVisible(), visible);
    m_charts->setVisible(visible || m_scene->overlays().spectrumVisible());
    refreshOverlays();
}

void MainWindow::refreshOverlays() {
    m_presenter->refreshOverlays();
}

void MainWindow::changeWind(double speed, double direction) {
    if (m_controller->info().measured) {
        statusBar()->showMessage(
            tr("The wind does nothing here: this sea comes from a measured record, not from a "
               "wind (choose a spectrum under Sea model and Apply for a wind sea)"),
            8000);
        return;
    }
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
    showViewState();
}

bool MainWindow::handleKey(int key) {
    // Space, R, F and the timeline's steps are the shortcuts of shared actions; a key that
    // reaches here (the window not active, say) triggers the same action.
    for (QAction* action : {m_actions->pause(), m_actions->reset(), m_actions->overlays(),
                            m_timeline->stepBack(), m_timeline->stepForward()}) {
        if (action->shortcut() == QKeySequence(key)) {
            action->trigger();
            return true;
        }
    }
    for (QAction* action : m_actions->viewPresets()) {
        if (action->shortcut() == QKeySequence(key)) {
            action->trigger();
            return true;
        }
    }
    const std::optional<KeyCommand> command = keyCommand(key);
    if (!command) {
        return false;
    }
    if (command->movesViewpoint()) {
        moveViewpoint(command->forward, command->right);
    } else {
        changeWind(std::max(0.0, m_controller->windSpeed() + command->windSpeedStep),
                   m_controller->windDirection() + core::degToRad(command->windTurnDeg));
    }
    return true;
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
    if (watched == m_view && event->type() == QEvent::MouseButtonPress &&
        m_gauges->placeByClick()->isChecked()) {
        auto* mouse = static_cast<QMouseEvent*>(event);
        if (mouse->button() == Qt::LeftButton) {
            placeGaugeAt(mouse->pos());
            return true; // the click places a gauge; it does not turn the camera
        }
    }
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
    // Wind edits go from the dock to the session only: the dock is shown the wind when it
    // changed elsewhere (schedule, keys), never given back the value it sent.
    const double speed = m_controller->windSpeed();
    const double degrees = core::radToDeg(m_controller->windDirection());
    const double dialDegrees = std::fmod(std::round(std::fmod(degrees, 360.0) + 360.0), 360.0);
    const SeaInfo info = m_controller->info();
    if (info.measured) {
        m_controls->showMeasured(QString::fromStdString(info.recordTime),
                                 QString::fromStdString(info.recordFacts),
                                 core::radToDeg(info.arrowDirection));
    } else if (m_controls->showingMeasured() || speed != m_controls->windSpeed() ||
               dialDegrees != m_controls->windDirectionDeg()) {
        m_controls->showWind(speed, degrees);
    }
    m_info->showInfo(info, stats.simulationMs + stats.vtkMs, stats.renderMs);
    if (m_controller->grid().spacing() != m_surfaceSpacing) {
        attachSurface(); // the grid followed the sea: the scene measures its new size
    }
    m_actions->showPaused(m_controller->paused());
    reframeIfSeaChanged();
    showViewState();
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
    return m_files->loadScenario(path);
}

bool MainWindow::loadBuoySpectrum(const QString& path, const QString& record) {
    return m_files->loadBuoySpectrum(path, record);
}

bool MainWindow::saveScenario(const QString& path) {
    return m_files->saveScenario(path);
}

bool MainWindow::saveScreenshot(const QString& path, bool view) {
    return m_files->saveScreenshot(path, view);
}

void MainWindow::showLoaded(const QString& path) {
    m_controls->showSeaSettings(m_controller->scenario());
    attachSurface();
    resetView();
    refreshOverlays();
    showState();
    setWindowTitle(tr("SeaState - %1").arg(QFileInfo(path).fileName()));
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
