// The Charts dock: the spectrum, amplitude and Hs charts on an opaque panel beside the 3D view, in
// a render window of their own that is rendered only when the charts changed (the frames refresh
// their data at most FramePresenter::kChartHz times a second), so the sea's frame does not draw
// them.
#pragma once

#include <seastate/app/gui/docks/ChartDock.h>

#include <QImage>

#include <vector>

class QVTKOpenGLNativeWidget;
class vtkGenericOpenGLRenderWindow;
class vtkRenderWindow;

namespace seastate::vis {
class ChartOverlays;
}

namespace seastate::app {

class ChartsDock : public ChartDock {
    Q_OBJECT
public:
    /// Shows `charts` (which outlive the dock) in the dock's own view.
    ChartsDock(vis::ChartOverlays& charts, QWidget* parent = nullptr);

    /// Renders the charts' window when they changed since its last rendering and the dock is
    /// shown; returns whether it rendered.
    bool renderIfChanged();
    /// Shown on screen: the dock is visible and, when tabbed, its tab is the current one (a dock
    /// behind another's tab stays "visible" as a widget).
    bool shown() const;

    /// Chart 0 (spectrum), 1 (amplitudes) or 2 (Hs strip) as shown now, rendered afresh; null
    /// while the dock or the chart is hidden.
    QImage chartImage(int chart);
    /// The charts under `at` (the view's coordinates): the one there, or every shown one when the
    /// point is between charts.
    std::vector<int> chartsAt(const QPoint& at) const;

    QVTKOpenGLNativeWidget* view() const { return m_view; }
    vtkRenderWindow* renderWindow() const;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void layoutCharts();

    vis::ChartOverlays& m_charts;
    QVTKOpenGLNativeWidget* m_view = nullptr;
    vtkGenericOpenGLRenderWindow* m_window = nullptr; // owned by m_view
    unsigned long long m_rendered = ~0ULL;            // charts' generation last rendered
};

} // namespace seastate::app
