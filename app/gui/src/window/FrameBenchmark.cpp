// Times frames of the GUI back to back, outside the frame timer.
#include <seastate/app/gui/view/FramePresenter.h>
#include <seastate/app/gui/window/FrameBenchmark.h>
#include <seastate/vis/datasets/SurfacePolyData.h>

#include <QApplication>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <chrono>

namespace seastate::app {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// Marks what a real frame changes as modified, so that rendering re-uploads it: the points and
/// the point arrays.
void touchSurface(vtkPolyData* surface) {
    surface->GetPoints()->Modified();
    for (int a = 0; a < surface->GetPointData()->GetNumberOfArrays(); ++a) {
        surface->GetPointData()->GetArray(a)->Modified();
    }
    surface->Modified();
}

} // namespace

BenchmarkResult benchmarkFrames(FramePresenter& presenter, int frames, bool simulate) {
    presenter.stop();
    SimulationController& controller = presenter.controller();
    vis::SeaScene& scene = presenter.scene();
    vtkRenderWindow* window = presenter.renderWindow();
    BenchmarkResult result;
    const vis::ChartOverlays& overlays = scene.overlays();
    const int drawsBefore = overlays.chartRenders();
    const double drawSecondsBefore = overlays.chartRenderSeconds();
    const auto begin = Clock::now();
    for (int i = 0; i < frames; ++i) {
        if (simulate) {
            // Fixed 1/30 s steps so the work does not depend on the frame rate reached.
            controller.advance(1.0 / 30.0);
            controller.updateSurface();
            const auto update = Clock::now();
            scene.updateColoring();
            presenter.refreshOverlaysIfDue(); // as often as frames do
            result.simulationMs += controller.timings().simulation;
            result.vtkUpdateMs += controller.timings().vtkUpdate + msSince(update);
        } else {
            touchSurface(controller.surface().polyData());
        }
        const auto render = Clock::now();
        window->Render();
        window->WaitForCompletion();
        if (presenter.renderCharts()) { // the Charts dock, when its charts changed
            presenter.chartsWindow()->WaitForCompletion();
        }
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
    presenter.start();
    return result;
}

} // namespace seastate::app
