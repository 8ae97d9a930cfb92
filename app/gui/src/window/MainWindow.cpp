// The main window's wiring: menus, docks, keyboard, frame loop, files, export and settings.
#include <seastate/app/gui/docks/ChartsDock.h>
#include <seastate/app/gui/docks/ControlsDock.h>
#include <seastate/app/gui/docks/DirectionsDock.h>
#include <seastate/app/gui/docks/DockLayout.h>
#include <seastate/app/gui/docks/GaugeDock.h>
#include <seastate/app/gui/docks/InfoPanel.h>
#include <seastate/app/gui/docks/Timeline.h>
#include <seastate/app/gui/docks/WheelGuard.h>
#include <seastate/app/gui/files/ChartSaving.h>
#include <seastate/app/gui/files/ExportRunner.h>
#include <seastate/app/gui/files/FileActions.h>
#include <seastate/app/gui/view/CameraMath.h>
#include <seastate/app/gui/view/FramePresenter.h>
#include <seastate/app/gui/view/KeyTable.h>
#include <seastate/app/gui/view/OrientationTriad.h>
#include <seastate/app/gui/view/SeaInteractorStyle.h>
#include <seastate/app/gui/view/SectionPresenter.h>
#include <seastate/app/gui/view/ViewActions.h>
#include <seastate/app/gui/window/GuiDialogs.h>
#include <seastate/app/gui/window/GuiSettings.h>
#include <seastate/app/gui/window/MainWindow.h>
#include <seastate/app/gui/window/MainWindowParts.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Compass.h>
#include <seastate/vis/datasets/SurfaceArrays.h>
#include <seastate/vis/datasets/SurfacePolyData.h>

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
    m_section = new SectionPresenter(*m_controller, m_renderWindow, m_scene->renderer(), this);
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

MainWindowParts MainWindow::parts() const {
    MainWindowParts parts;
    parts.controls = m_controls;
    parts.charts = m_charts;
    parts.infoPanel = m_info;
    parts.view = m_view;
    parts.presenter = m_presenter;
    parts.section = m_section;
    parts.timeline = m_timeline;
    parts.chartSaving = m_chartSaving;
    parts.interactorStyle = m_style;
    parts.framedWavelength = m_framedWavelength;
    return parts;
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

void MainWindow::attachSurface() {
    m_scene->setSurface(m_controller->surface().polyData());
    m_surfaceSpacing = m_controller->grid().spacing();
    m_scene->followViewpoint(m_controller->viewX(), m_controller->viewZ());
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

bool MainWindow::saveSession(const QString& path) {
    return m_files->saveSession(path);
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

} // namespace seastate::app
