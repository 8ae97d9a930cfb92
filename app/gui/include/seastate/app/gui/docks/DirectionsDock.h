// The Directions dock: every live component at radius w and angle theta, coloured by its state
// (vis::DirectionChart), in a view of its own that is rendered only while the dock is shown and
// its chart changed; hovering over a component shows what it is. FramePresenter feeds it, at most
// kChartHz times a second and only while it is shown.
#pragma once

#include <seastate/app/gui/docks/ChartDock.h>
#include <seastate/vis/charts/DirectionChart.h>

#include <QImage>
#include <vtkSmartPointer.h>

class QVTKOpenGLNativeWidget;
class vtkContextView;
class vtkGenericOpenGLRenderWindow;

namespace seastate::app {

class DirectionsDock : public ChartDock {
    Q_OBJECT
public:
    explicit DirectionsDock(QWidget* parent = nullptr);
    ~DirectionsDock() override;

    /// Whether the chart is on screen (the dock shown and its tab raised): only then is it fed.
    bool shown() const;
    /// Shows `components` and the wind direction (rad) in the chart (DirectionChart::setData).
    void setData(const vis::AmplitudeChartData& components, double windDirection);
    /// Renders the view when the chart changed since its last rendering and the dock is shown;
    /// returns whether it rendered.
    bool renderIfChanged();

    /// The chart as shown now (rendered for it, device pixels), title and legend included; a null
    /// image while the dock is not shown (File > Save chart, right click).
    QImage chartImage();

    const vis::DirectionChart& chart() const { return m_chart; }
    QVTKOpenGLNativeWidget* view() const { return m_view; }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void layoutChart();

    vis::DirectionChart m_chart;
    QVTKOpenGLNativeWidget* m_view = nullptr;
    vtkGenericOpenGLRenderWindow* m_window = nullptr; // owned by m_view
    vtkSmartPointer<vtkContextView> m_context;
    unsigned long long m_rendered = ~0ULL; // chart's generation last rendered
};

} // namespace seastate::app
