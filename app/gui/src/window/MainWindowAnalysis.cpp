// The main window's analysis tools: the timeline (seeks of the session) and the wave gauges.
#include <seastate/app/gui/docks/GaugeDock.h>
#include <seastate/app/gui/docks/Timeline.h>
#include <seastate/app/gui/files/FileActions.h>
#include <seastate/app/gui/view/FramePresenter.h>
#include <seastate/app/gui/view/ViewActions.h>
#include <seastate/app/gui/window/MainWindow.h>
#include <seastate/vis/datasets/SurfacePolyData.h>
#include <seastate/vis/scene/GaugeMarkers.h>

#include <QAction>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <array>
#include <optional>
#include <vector>

namespace seastate::app {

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

void MainWindow::wireGauges() {
    connect(m_gauges, &GaugeDock::gaugesChanged, this, &MainWindow::showGaugeMarkers);
    connect(m_gauges, &GaugeDock::failed, this, &MainWindow::showError);
    connect(m_gauges->placeByClick(), &QAction::toggled, this, [this](bool placing) {
        m_view->setCursor(placing ? Qt::CrossCursor : Qt::ArrowCursor);
    });
}

void MainWindow::showGaugeMarkers() {
    std::vector<std::array<double, 2>> positions;
    for (const core::GaugeRecord& record : m_controller->gauges().gauges()) {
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

} // namespace seastate::app
