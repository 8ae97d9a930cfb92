// The Gauges dock: wave gauges placed by a click on the sea or by typing x and z, their elevation
// over time and their Welch spectra against the target S(w) (vis::GaugeCharts, in a view of their
// own), a line of statistics per gauge, and saving the records as CSV. The gauges themselves live
// in SimulationController, which samples them as the session steps.
#pragma once

#include <seastate/app/gui/docks/ChartDock.h>
#include <seastate/vis/charts/GaugeCharts.h>

#include <QImage>
#include <QTimer>
#include <vtkSmartPointer.h>

#include <vector>

class QAction;
class QDoubleSpinBox;
class QLabel;
class QVTKOpenGLNativeWidget;
class vtkContextView;
class vtkGenericOpenGLRenderWindow;

namespace seastate::app {

class SimulationController;

class GaugeDock : public ChartDock {
    Q_OBJECT
public:
    /// Shows the gauges of `controller` (which outlives the dock).
    explicit GaugeDock(SimulationController& controller, QWidget* parent = nullptr);
    ~GaugeDock() override;

    /// Adds a gauge at (x, z) (m); false (and `failed`) when the controller refuses it.
    bool addGauge(double x, double z);
    /// Removes the last gauge placed.
    void removeLastGauge();
    /// Writes the records as CSV (GaugeRecords::csv) to `path`, atomically; false (and
    /// `failed`) on error.
    bool saveRecords(const QString& path);
    /// Brings the charts and statistics up to date with the controller and renders them.
    void refresh();

    /// Chart 0 (elevation) or 1 (spectra) as shown now; null while the dock is hidden.
    QImage chartImage(int chart);
    /// Chart 0 (elevation) or 1 (spectra) drawn alone at `size` pixels from the data shown,
    /// whether the dock is on screen or not (vis::GaugeCharts::renderImage); null for a bad size.
    QImage renderChart(int chart, const QSize& size);
    /// The chart under `at` (the view's coordinates), or both between them.
    std::vector<int> chartsAt(const QPoint& at) const;
    QVTKOpenGLNativeWidget* view() const { return m_view; }

    /// Checkable: while checked, a left click on the 3D view places a gauge there.
    QAction* placeByClick() const { return m_place; }
    const vis::GaugeCharts& charts() const { return m_charts; }
    QLabel* statistics() const { return m_statistics; }

signals:
    /// The set of gauges changed (the window moves their markers).
    void gaugesChanged();
    void failed(const QString& title, const QString& text);

protected:
    /// Brought up to date at once (refresh).
    void cameOnScreen() override;

private:
    void saveDialog();

    SimulationController& m_controller;
    vis::GaugeCharts m_charts;
    QAction* m_place = nullptr;
    QDoubleSpinBox* m_x = nullptr;
    QDoubleSpinBox* m_z = nullptr;
    QLabel* m_statistics = nullptr;
    QVTKOpenGLNativeWidget* m_view = nullptr;
    vtkGenericOpenGLRenderWindow* m_window = nullptr; // owned by m_view
    vtkSmartPointer<vtkContextView> m_context;
    QTimer m_timer;
};

} // namespace seastate::app
