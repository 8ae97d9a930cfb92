// The charts of the GUI's wave gauges: each gauge's elevation over the last minute, and each
// gauge's Welch spectrum against the target S(w) of the current wind; and the gauges' colours,
// which their markers on the sea share. They take plain data; computing it is the caller's job.
#pragma once

#include <seastate/vis/charts/ChartTable.h>

#include <vtkSmartPointer.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

class vtkChartXY;
class vtkImageData;
class vtkContextScene;

namespace seastate::vis {

/// The colour of gauge i (RGB, 0..255): eight distinct colours, repeated.
std::array<unsigned char, 3> gaugeColour(std::size_t i);

/// What the gauge charts show.
struct GaugeChartData {
    struct Gauge {
        std::string label;       ///< e.g. "1 (12.5, -3.0) m"
        std::vector<double> t;   ///< sample times (s)
        std::vector<double> eta; ///< elevation (m); NaN where the gauge has no reading
        std::vector<double> w; ///< Welch frequencies (rad/s); empty until the record is long enough
        std::vector<double> density; ///< Welch density (m^2 s/rad), at w
        /// The chi-square confidence band of density (m^2 s/rad), at w (empty: none drawn)
        std::vector<double> densityLow;
        std::vector<double> densityHigh;
        /// Whether the record resolves the spectrum (core::RecordStatistics::tpResolved); an
        /// unresolved spectrum is drawn dotted and labelled so.
        bool resolved = true;
    };
    std::vector<Gauge> gauges;
    std::vector<double> w;      ///< samples of the target spectrum (rad/s)
    std::vector<double> target; ///< target S(w) of the current wind (m^2 s/rad)
    double now = 0.0;           ///< the time shown (s): the elevation chart ends there
};

class GaugeCharts {
public:
    /// Seconds of elevation the first chart shows, up to the time shown.
    static constexpr double kShownSeconds = 60.0;

    GaugeCharts();
    ~GaugeCharts();
    GaugeCharts(const GaugeCharts&) = delete;
    GaugeCharts& operator=(const GaugeCharts&) = delete;

    /// Adds both charts to `scene` (a vtkContextView's).
    void addTo(vtkContextScene* scene);
    /// Places the charts side by side in a view of width x height pixels.
    void layout(int width, int height);
    /// Shows `data`; the plots are rebuilt when the number of gauges changes.
    void setData(const GaugeChartData& data);

    /// What chart 0 (elevation, the shown minute) or 1 (spectra) shows, as its CSV table: the
    /// gauges' curves joined on t or w (joinSeries). Throws std::invalid_argument for another.
    ChartTable shownTable(int chart) const;

    /// Chart 0 or 1 of the data last shown, drawn alone offscreen at width x height pixels (each
    /// in [16, 8192]) on white: a picture at any size, whether or not the charts are on screen.
    /// VTK renders through GLX: needs an X display. Throws std::invalid_argument for another
    /// chart or size.
    vtkSmartPointer<vtkImageData> renderImage(int chart, int width, int height) const;
    /// The same page as an SVG, PDF or EPS file by the path's extension (ChartFiles.h). Throws
    /// std::invalid_argument for another chart, size or extension, std::runtime_error when the
    /// file cannot be written.
    void writeVector(int chart, int width, int height, const std::string& path) const;
    vtkChartXY* elevationChart() const;
    vtkChartXY* spectrumChart() const;

private:
    vtkSmartPointer<vtkChartXY> m_elevation;
    vtkSmartPointer<vtkChartXY> m_spectrum;
    GaugeChartData m_data; // as last shown
};

} // namespace seastate::vis
