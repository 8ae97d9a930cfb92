// The frame loop of the GUI and its timings.
#include <seastate/app/gui/docks/ChartsDock.h>
#include <seastate/app/gui/docks/DirectionsDock.h>
#include <seastate/app/gui/view/FramePresenter.h>

#include <vtkRenderWindow.h>

#include <chrono>

namespace seastate::app {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

constexpr int kTimerMs = 15;     // ~60 Hz at most
constexpr qint64 kStatsMs = 500; // how often the frame rate is measured and shown

} // namespace

FramePresenter::FramePresenter(SimulationController& controller, vis::SeaScene& scene,
                               vtkRenderWindow* renderWindow, ChartsDock* charts, QObject* parent)
    : QObject(parent), m_controller(controller), m_scene(scene), m_renderWindow(renderWindow),
      m_charts(charts) {
    connect(&m_timer, &QTimer::timeout, this, &FramePresenter::frame);
}

void FramePresenter::start() {
    m_clock.restart();
    m_statsClock.restart();
    m_framesSinceStats = 0;
    m_timer.start(kTimerMs);
}

void FramePresenter::stop() {
    m_timer.stop();
}

void FramePresenter::refreshOverlays() {
    vis::ChartOverlays& overlays = m_scene.overlays();
    if (overlays.spectrumVisible()) {
        overlays.setSpectrum(m_controller.spectrumChart());
    }
    const bool directions = m_directions != nullptr && m_directions->shown();
    if (overlays.amplitudesVisible() || directions) {
        const vis::AmplitudeChartData amplitudes = m_controller.amplitudeChart();
        if (overlays.amplitudesVisible()) {
            overlays.setAmplitudes(amplitudes);
            overlays.setHistory(m_controller.history());
        }
        if (directions) {
            m_directions->setData(amplitudes, m_controller.windDirection());
        }
    }
    m_chartClock.restart();
}

void FramePresenter::refreshOverlaysIfDue() {
    if (!m_chartClock.isValid() ||
        static_cast<double>(m_chartClock.elapsed()) >= 1000.0 / kChartHz) {
        refreshOverlays();
    }
}

vtkRenderWindow* FramePresenter::chartsWindow() const {
    return m_charts != nullptr ? m_charts->renderWindow() : nullptr;
}

bool FramePresenter::renderCharts() {
    const bool directions = m_directions != nullptr && m_directions->renderIfChanged();
    return (m_charts != nullptr && m_charts->renderIfChanged()) || directions;
}

void FramePresenter::frame() {
    const double wallDt =
        m_clock.isValid() ? static_cast<double>(m_clock.nsecsElapsed()) * 1e-9 : 0.0;
    m_clock.restart();
    m_controller.advance(wallDt);
    m_controller.updateSurface();
    const auto update = Clock::now();
    m_scene.updateColoring();
    refreshOverlaysIfDue();
    m_scene.followViewpoint(m_controller.viewX(), m_controller.viewZ());
    m_stats.simulationMs = m_controller.timings().simulation;
    m_stats.vtkMs = m_controller.timings().vtkUpdate + msSince(update);
    const auto render = Clock::now();
    m_renderWindow->Render();
    renderCharts();
    m_stats.renderMs = msSince(render);
    ++m_framesSinceStats;
    if (!m_statsClock.isValid()) {
        m_statsClock.start();
    } else if (m_statsClock.elapsed() >= kStatsMs) {
        m_stats.fps = 1000.0 * m_framesSinceStats / static_cast<double>(m_statsClock.elapsed());
        m_framesSinceStats = 0;
        m_statsClock.restart();
        emit statsChanged();
    }
    emit frameShown();
}

} // namespace seastate::app
