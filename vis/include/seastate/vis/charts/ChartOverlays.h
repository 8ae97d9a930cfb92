// The analysis charts, side by side on an opaque panel in their own render window (the GUI's
// Charts dock): the spectrum, every live component's amplitude against its target, and a strip
// chart of Hs. They take plain data; computing it is the caller's job. Each of the two chart layers
// (spectrum and amplitudes; the Hs strip, which changes at every refresh) is drawn into a texture
// only when its charts change and composited from it otherwise; generation() tells the window's
// owner when anything changed, so it renders the window only then.
#pragma once

#include <seastate/vis/charts/ChartMath.h>
#include <seastate/vis/charts/ChartTable.h>
#include <seastate/vis/charts/ComponentStates.h>
#include <seastate/vis/charts/SpectrumAxis.h>

#include <vtkRect.h>
#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

class vtkBlockItem;
class vtkChartXY;
class vtkContextActor;
class vtkContextScene;
class vtkImageData;
class vtkRenderWindow;
class vtkRenderer;
class vtkTable;

namespace seastate::vis {

namespace detail {
class CachedLayerPass;
}

/// Every live component: its id, frequency, direction (absolute and relative to the wind), wave
/// number, amplitude and target.
struct AmplitudeChartData {
    std::vector<std::uint64_t> id; ///< core::LiveComponent::id
    std::vector<double> w;         ///< (rad/s)
    std::vector<double> theta;     ///< propagation direction, from +x toward +z (rad)
    std::vector<double> k;         ///< wave number (rad/m)
    std::vector<double>
        relative;           ///< direction minus the current wind direction, in (-pi, pi] (rad)
    std::vector<double> dw; ///< bin width (rad/s), spreads the directions of a bin
    std::vector<double> amplitude; ///< a (m)
    std::vector<double> target;    ///< a_target (m)
};

/// The x (rad/s) at which the amplitude chart draws a component of frequency w (rad/s), bin width
/// dw (rad/s) and direction `relative` to the wind (rad): w + 0.8 dw (relative / pi), so that the
/// directions of a bin spread across 80 % of it and each component has its own column.
double amplitudeChartX(double w, double dw, double relative);

/// Hs of the live components and of the target state over recent time.
struct HsHistoryData {
    std::vector<double> t;        ///< simulated time (s)
    std::vector<double> hs;       ///< (m)
    std::vector<double> hsTarget; ///< (m)
};

/// Owns the charts' renderers: an opaque background (layer 0) and two context layers.
class ChartOverlays {
public:
    ChartOverlays();
    ~ChartOverlays();
    ChartOverlays(const ChartOverlays&) = delete;
    ChartOverlays& operator=(const ChartOverlays&) = delete;

    /// Adds the background and the two chart layers to `window` (the charts' own window) and sets
    /// it to three layers. The window must outlive the charts' use of it.
    void attach(vtkRenderWindow* window);
    /// The chart layers: 1 (spectrum and amplitude charts) and 2 (Hs strip chart).
    std::array<vtkRenderer*, 2> renderers() const;

    /// Places the visible charts side by side on a panel of width x height pixels: spectrum,
    /// amplitudes, Hs strip, each with its title above it and its legend right of its data.
    void layout(int width, int height);
    /// The pixel rectangle {x, y, width, height} (origin bottom left) of chart 0 (spectrum),
    /// 1 (amplitudes) or 2 (Hs strip), title included.
    vtkRectf panel(int chart) const { return m_panels.at(static_cast<std::size_t>(chart)); }
    /// Counts every change of what the charts show (data, layout, visibility, scale): the window
    /// needs rendering when it differs from the count at its last rendering.
    unsigned long long generation() const { return m_generation; }

    /// A logarithmic y axis for the spectrum (zeros and values four decades below the top are
    /// drawn at the axis' bottom).
    void setSpectrumLogScale(bool log);
    bool spectrumLogScale() const { return m_logScale; }
    /// The spectrum chart's x axis (and its density's unit, SpectrumAxis.h).
    void setSpectrumAxis(SpectrumAxis axis);
    SpectrumAxis spectrumAxis() const { return m_axis; }

    void setSpectrumVisible(bool visible);
    /// Shows or hides the amplitude chart and the Hs strip chart together.
    void setAmplitudesVisible(bool visible);
    bool spectrumVisible() const { return m_spectrumVisible; }
    bool amplitudesVisible() const { return m_amplitudesVisible; }

    /// Data equal to what is shown changes nothing (the charts are not drawn again).
    void setSpectrum(const SpectrumChartData& data);
    void setAmplitudes(const AmplitudeChartData& data);
    void setHistory(const HsHistoryData& data);

    /// The data last shown (for checks and tests).
    const SpectrumChartData& spectrum() const { return m_spectrum; }
    const AmplitudeChartData& amplitudes() const { return m_amplitudes; }
    /// The amplitude chart's plotted live amplitudes (m), in the order of the last setAmplitudes,
    /// read back from the chart's tables.
    std::vector<double> plottedAmplitudes() const;

    /// What chart 0 (spectrum), 1 (amplitudes) or 2 (Hs strip) shows, as its CSV table, in the
    /// units its axes show; and its title ("Spectrum"). Throws std::invalid_argument for another
    /// chart.
    ChartTable shownTable(int chart) const;
    static std::string chartTitle(int chart);

    vtkChartXY* spectrumChart() const;
    vtkChartXY* amplitudeChart() const;
    vtkChartXY* historyChart() const;

    /// Chart 0 (spectrum), 1 (amplitudes) or 2 (Hs strip) of the data last shown, with its title
    /// and legend and the same axis options, drawn alone offscreen on a white page of width x
    /// height pixels (each in [kChartPageMin, kChartPageMax], ChartFiles.h), whether or not the
    /// charts are on screen: as pixels (renderImage) or as an SVG, PDF or EPS file by the path's
    /// extension (writeVector). VTK renders through GLX: needs an X display. Throw
    /// std::invalid_argument for another chart, size or extension, writeVector
    /// std::runtime_error when the file cannot be written.
    vtkSmartPointer<vtkImageData> renderImage(int chart, int width, int height) const;
    void writeVector(int chart, int width, int height, const std::string& path) const;

    /// How many times the layers have been drawn (into their textures) so far, and the wall-clock
    /// seconds that took.
    int chartRenders() const;
    double chartRenderSeconds() const;

private:
    /// Draws `chart` alone on a page (renderImage) and hands `use` the rendered window.
    void onPage(int chart, int width, int height,
                const std::function<void(vtkRenderWindow*)>& use) const;
    void buildSpectrumChart();
    void buildAmplitudeChart();
    void buildHistoryChart();
    void fillSpectrum();
    /// Tells the layers which rectangles to composite (those of the visible charts) and that their
    /// charts must be drawn again.
    void chartsChanged();

    // Layer 0 holds the spectrum and amplitude charts, layer 1 the Hs strip.
    static constexpr std::size_t kChartLayer = 0;
    static constexpr std::size_t kStripLayer = 1;
    std::array<vtkSmartPointer<vtkRenderer>, 2> m_renderers;
    std::array<vtkSmartPointer<detail::CachedLayerPass>, 2> m_passes;
    std::array<vtkSmartPointer<vtkContextActor>, 2> m_actors;
    vtkSmartPointer<vtkChartXY> m_spectrumChart;
    vtkSmartPointer<vtkChartXY> m_amplitudeChart;
    vtkSmartPointer<vtkChartXY> m_historyChart;
    vtkSmartPointer<vtkRenderer> m_background;                // layer 0, opaque
    std::array<vtkSmartPointer<vtkBlockItem>, 3> m_backdrops; // behind the three charts
    std::array<vtkSmartPointer<vtkBlockItem>, 3> m_titles;    // above the three charts
    std::array<vtkRectf, 3> m_panels;                         // of the three charts (pixels)
    float m_viewWidth = 0.0F;                                 // of the last layout (pixels)
    float m_viewHeight = 0.0F;
    vtkSmartPointer<vtkTable> m_curves;    // w, target, previous
    vtkSmartPointer<vtkTable> m_steps;     // x, base, effective (the outline of the cells)
    vtkSmartPointer<vtkTable> m_bandMarks; // x, y (two vertical lines drawn as one polyline)
    vtkSmartPointer<vtkTable> m_peakMark;  // x, y
    std::vector<vtkSmartPointer<vtkTable>> m_stateTables; // x, a per ComponentState
    vtkSmartPointer<vtkTable> m_targets;                  // x, target
    vtkSmartPointer<vtkTable> m_history;                  // t, hs, hsTarget
    std::vector<int> m_plotOrder; // for each component: state, row within its table
    std::vector<int> m_plotRow;
    SpectrumChartData m_spectrum;
    AmplitudeChartData m_amplitudes;
    HsHistoryData m_historyData;
    bool m_hasSpectrum = false; // m_spectrum, m_amplitudes and m_historyData hold data shown
    bool m_hasAmplitudes = false;
    bool m_hasHistory = false;
    bool m_spectrumVisible = true;
    bool m_amplitudesVisible = true;
    int m_alone = -1; // a page of one chart (onPage): the only chart laid out and shown
    bool m_logScale = false;
    SpectrumAxis m_axis = SpectrumAxis::AngularFrequency;
    unsigned long long m_generation = 0;
};

} // namespace seastate::vis
