// The charts drawn alone on a page of their own (ChartOverlays, GaugeCharts, DirectionChart): an
// offscreen window of the page's size holding a fresh copy of the chart with the data last shown,
// so that the chart on screen is left untouched, read back as pixels or exported through GL2PS.
#include <seastate/vis/charts/ChartFiles.h>
#include <seastate/vis/charts/ChartOverlays.h>
#include <seastate/vis/charts/DirectionChart.h>
#include <seastate/vis/charts/GaugeCharts.h>
#include <seastate/vis/scene/RenderUtils.h>

#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <functional>
#include <stdexcept>
#include <string>

namespace seastate::vis {
namespace {

/// A white context view on an offscreen window of width x height pixels; `fill` adds the items.
void onContextPage(int width, int height, const std::function<void(vtkContextScene*)>& fill,
                   const std::function<void(vtkRenderWindow*)>& use) {
    checkChartPage(width, height);
    const vtkSmartPointer<vtkRenderWindow> window = makeOffscreenWindow(width, height);
    vtkNew<vtkContextView> view;
    view->SetRenderWindow(window);
    view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
    fill(view->GetScene());
    window->Render();
    use(window);
}

vtkSmartPointer<vtkImageData>
captured(const std::function<void(const std::function<void(vtkRenderWindow*)>&)>& page) {
    vtkSmartPointer<vtkImageData> image;
    page([&image](vtkRenderWindow* window) { image = captureImage(window); });
    return image;
}

} // namespace

void ChartOverlays::onPage(int chart, int width, int height,
                           const std::function<void(vtkRenderWindow*)>& use) const {
    if (chart < 0 || chart > 2) {
        throw std::invalid_argument("chart " + std::to_string(chart) + ": not 0, 1 or 2");
    }
    checkChartPage(width, height);
    ChartOverlays copy;
    copy.setSpectrumAxis(m_axis);
    copy.setSpectrumLogScale(m_logScale);
    if (m_hasSpectrum) {
        copy.setSpectrum(m_spectrum);
    }
    if (m_hasAmplitudes) {
        copy.setAmplitudes(m_amplitudes);
    }
    if (m_hasHistory) {
        copy.setHistory(m_historyData);
    }
    copy.m_alone = chart;
    // Drawn straight into the window, not through the layers' cached textures: a picture is
    // drawn once, and GL2PS records only what is drawn directly.
    for (const auto& renderer : copy.m_renderers) {
        renderer->SetPass(nullptr);
    }
    copy.m_background->SetBackground(1.0, 1.0, 1.0);
    const vtkSmartPointer<vtkRenderWindow> window = makeOffscreenWindow(width, height);
    copy.attach(window);
    copy.layout(width, height);
    window->Render();
    use(window);
}

vtkSmartPointer<vtkImageData> ChartOverlays::renderImage(int chart, int width, int height) const {
    return captured([&](const auto& use) { onPage(chart, width, height, use); });
}

void ChartOverlays::writeVector(int chart, int width, int height, const std::string& path) const {
    onPage(chart, width, height,
           [&path](vtkRenderWindow* window) { writeVectorFile(window, path); });
}

namespace {

/// Gauge chart 0 or 1 of `data` on a page.
void onGaugePage(const GaugeChartData& data, int chart, int width, int height,
                 const std::function<void(vtkRenderWindow*)>& use) {
    if (chart != 0 && chart != 1) {
        throw std::invalid_argument("gauge chart " + std::to_string(chart) + ": not 0 or 1");
    }
    GaugeCharts copy;
    copy.setData(data);
    vtkChartXY* drawn = chart == 0 ? copy.elevationChart() : copy.spectrumChart();
    drawn->SetSize(vtkRectf(0.0F, 0.0F, static_cast<float>(width), static_cast<float>(height)));
    onContextPage(
        width, height, [drawn](vtkContextScene* scene) { scene->AddItem(drawn); }, use);
}

/// The Directions chart of `data` on a page.
void onDirectionPage(const AmplitudeChartData& data, double wind, int width, int height,
                     const std::function<void(vtkRenderWindow*)>& use) {
    DirectionChart copy;
    copy.setData(data, wind);
    onContextPage(
        width, height,
        [&copy, width, height](vtkContextScene* scene) {
            copy.addTo(scene);
            copy.layout(width, height);
        },
        use);
}

} // namespace

vtkSmartPointer<vtkImageData> GaugeCharts::renderImage(int chart, int width, int height) const {
    return captured([&](const auto& use) { onGaugePage(m_data, chart, width, height, use); });
}

void GaugeCharts::writeVector(int chart, int width, int height, const std::string& path) const {
    onGaugePage(m_data, chart, width, height,
                [&path](vtkRenderWindow* window) { writeVectorFile(window, path); });
}

vtkSmartPointer<vtkImageData> DirectionChart::renderImage(int width, int height) const {
    return captured([&](const auto& use) { onDirectionPage(m_data, m_wind, width, height, use); });
}

void DirectionChart::writeVector(int width, int height, const std::string& path) const {
    onDirectionPage(m_data, m_wind, width, height,
                    [&path](vtkRenderWindow* window) { writeVectorFile(window, path); });
}

} // namespace seastate::vis
