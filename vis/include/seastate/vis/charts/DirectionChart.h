// The directional chart of the live components (the GUI's Directions dock): every component as a
// marker at radius w and angle theta, its propagation direction (x = w cos theta, z = w sin
// theta) as seen from above with +x (east) to the right and +z (south) down, so that theta turns
// clockwise like the 3D view's top preset and the dial (docs/directions.md); coloured by its state,
// sized by its amplitude, with a "+" where its target is non-zero; rings of constant w, spokes
// every 45 degrees and a line along the wind. It takes plain data; computing it is the caller's
// job. generation() tells the view's owner when anything changed, so it renders the view only then.
#pragma once

#include <seastate/vis/charts/ChartOverlays.h>
#include <seastate/vis/charts/ChartTable.h>
#include <seastate/vis/charts/ComponentStates.h>

#include <vtkSmartPointer.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

class vtkBlockItem;
class vtkChartXY;
class vtkContextScene;
class vtkImageData;
class vtkPlot;
class vtkTable;

namespace seastate::vis {

class DirectionChart {
public:
    /// Marker size classes: amplitudes up to a third of the largest shown, up to two thirds, above.
    static constexpr int kSizeClasses = 3;
    /// The marker size (pixels) of each size class.
    static constexpr std::array<float, kSizeClasses> kMarkerSizes{4.0F, 6.0F, 9.0F};

    DirectionChart();
    ~DirectionChart();
    DirectionChart(const DirectionChart&) = delete;
    DirectionChart& operator=(const DirectionChart&) = delete;

    /// Adds the title and the chart to `scene` (a vtkContextView's).
    void addTo(vtkContextScene* scene);
    /// Places the title above and the chart in a view of width x height pixels: the plot square
    /// (equal scales on both axes), its legend right of it.
    void layout(int width, int height);
    /// Shows the components of `data` (w, theta, amplitude and target; id and k for the table) and
    /// the wind blowing toward `windDirection` (rad, from +x toward +z). Data equal to what is
    /// shown changes nothing (the chart is not drawn again).
    void setData(const AmplitudeChartData& data, double windDirection);

    /// The data last shown and its wind direction (rad).
    const AmplitudeChartData& data() const { return m_data; }
    double windDirection() const { return m_wind; }
    /// Counts every change of what the chart shows (data, layout).
    unsigned long long generation() const { return m_generation; }

    /// Where component c of `data` is drawn (rad/s), in the chart's data coordinates (y up):
    /// (w cos theta, -w sin theta), +z being down the screen.
    static std::array<double, 2> position(const AmplitudeChartData& data, std::size_t c);
    /// The size class (0 .. kSizeClasses - 1) of amplitude a (m) when the largest shown is
    /// `largest` (m).
    static int sizeClass(double amplitude, double largest);

    vtkChartXY* chart() const;
    /// The chart of the data last shown, title and legend included, drawn alone offscreen on a
    /// white page of width x height pixels (each in [kChartPageMin, kChartPageMax], ChartFiles.h):
    /// as pixels, or as an SVG, PDF or EPS file by the path's extension. Needs an X display (GLX).
    /// Throw std::invalid_argument for another size or extension, writeVector std::runtime_error
    /// when the file cannot be written.
    vtkSmartPointer<vtkImageData> renderImage(int width, int height) const;
    void writeVector(int width, int height, const std::string& path) const;
    /// The plot of the components in `state` and size class `size`, and that of the "+" marks of
    /// the non-zero targets of size class `size`.
    vtkPlot* statePlot(ComponentState state, int size) const;
    vtkPlot* targetPlot(int size) const;
    /// The radius (rad/s) of the outer ring: both axes span [-radius, radius].
    double radius() const { return m_radius; }
    /// The title's text (two lines).
    const char* title() const;

    /// One row per component shown: id, w (rad/s), theta (deg, in [0, 360)), kx and kz (rad/m),
    /// a and target (m), state (0 .. 3, named in a note).
    ChartTable shownTable() const;

private:
    void fillGrid(double radius);
    void fillComponents();

    vtkSmartPointer<vtkChartXY> m_chart;
    vtkSmartPointer<vtkBlockItem> m_title;
    vtkSmartPointer<vtkTable> m_grid;    // x, y: rings and spokes as segments
    vtkSmartPointer<vtkTable> m_windRay; // x, y: centre to the outer ring along the wind
    // Per size class: x, y of the components whose target > 0.
    std::array<vtkSmartPointer<vtkTable>, kSizeClasses> m_targets;
    // Per state and size class: x, y.
    std::array<std::array<vtkSmartPointer<vtkTable>, kSizeClasses>, kComponentStates> m_tables;
    std::array<std::array<vtkPlot*, kSizeClasses>, kComponentStates> m_plots{};
    std::array<vtkPlot*, kSizeClasses> m_targetPlots{};
    AmplitudeChartData m_data;
    double m_wind = 0.0;
    double m_radius = 1.0;
    bool m_hasData = false;
    unsigned long long m_generation = 0;
};

} // namespace seastate::vis
