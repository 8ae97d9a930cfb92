// The analysis charts drawn over the 3D sea (VTK charts in a second renderer layer): the spectrum,
// every live component's amplitude against its target, and a strip chart of Hs. They take plain
// data; computing it is the caller's job. Each of the two overlay layers (spectrum and amplitudes;
// the Hs strip, which changes at every refresh) is drawn into a texture only when its charts change
// and composited from it in every other frame.
#pragma once

#include <vtkRect.h>
#include <vtkSmartPointer.h>

#include <array>
#include <vector>

class vtkBlockItem;
class vtkChartXY;
class vtkContextActor;
class vtkContextScene;
class vtkRenderer;
class vtkTable;

namespace seastate::vis {

namespace detail {
class CachedLayerPass;
}

/// What the spectrum chart shows. Curves share `w`; bars are one per distinct live frequency.
struct SpectrumChartData {
    std::vector<double> w;         ///< sample frequencies of the curves (rad/s)
    std::vector<double> target;    ///< target S(w) of the current wind (m^2 s/rad)
    std::vector<double> previous;  ///< S(w) of the previous wind; empty when no transition runs
    std::vector<double> binW;      ///< live component frequencies (rad/s), one per bar
    std::vector<double> effective; ///< sum_j a^2 / (2 dw) at binW (m^2 s/rad)
    double barWidth = 0.05;        ///< drawn bar width (rad/s), the narrowest live dw
    double bandMin = 0.0;          ///< simulated band of the current wind (rad/s)
    double bandMax = 0.0;          ///< (rad/s)
    double peak = 0.0;             ///< w_p of the current wind (rad/s); 0 for a calm sea
    double hs = 0.0;               ///< Hs of the live components (m)
    double hsTarget = 0.0;         ///< Hs of the target state (m)
    double tp = 0.0;               ///< peak period of the current wind (s); 0 for a calm sea
};

/// What a live component is doing, from its amplitude and target.
enum class ComponentState {
    Steady,      ///< at its target
    Growing,     ///< below its target, rising
    Approaching, ///< above a non-zero target, falling toward it
    Dying,       ///< target 0, decaying until it is removed
};

/// The state of a component of amplitude a and target aTarget (m); `tolerance` (m) is how close
/// counts as arrived.
ComponentState classifyComponent(double amplitude, double target, double tolerance);

/// Every live component: its frequency, its direction relative to the wind, amplitude and target.
struct AmplitudeChartData {
    std::vector<double> w; ///< (rad/s)
    std::vector<double>
        relative;           ///< direction minus the current wind direction, in (-pi, pi] (rad)
    std::vector<double> dw; ///< bin width (rad/s), spreads the directions of a bin
    std::vector<double> amplitude; ///< a (m)
    std::vector<double> target;    ///< a_target (m)
};

/// Hs of the live components and of the target state over recent time.
struct HsHistoryData {
    std::vector<double> t;        ///< simulated time (s)
    std::vector<double> hs;       ///< (m)
    std::vector<double> hsTarget; ///< (m)
};

/// Owns the overlay renderer (layer 1) with one context actor holding the three charts.
class ChartOverlays {
public:
    ChartOverlays();
    ~ChartOverlays();
    ChartOverlays(const ChartOverlays&) = delete;
    ChartOverlays& operator=(const ChartOverlays&) = delete;

    /// The renderers to add to the render window: layers 1 (spectrum and amplitude charts) and 2
    /// (Hs strip chart); the window needs 3 layers.
    std::array<vtkRenderer*, 2> renderers() const;

    /// Places the charts for a view of width x height pixels: spectrum top left, amplitudes top
    /// right, Hs strip below the amplitudes.
    void layout(int width, int height);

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

    vtkChartXY* spectrumChart() const;
    vtkChartXY* amplitudeChart() const;
    vtkChartXY* historyChart() const;

    /// How many times the layers have been drawn (into their textures) so far, and the wall-clock
    /// seconds that took.
    int chartRenders() const;
    double chartRenderSeconds() const;

private:
    void buildSpectrumChart();
    void buildAmplitudeChart();
    void buildHistoryChart();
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
    std::array<vtkSmartPointer<vtkBlockItem>, 3> m_backdrops; // behind the three charts
    std::array<vtkRectf, 3> m_rects;                          // of the three charts (pixels)
    float m_viewWidth = 0.0F;                                 // of the last layout (pixels)
    float m_viewHeight = 0.0F;
    vtkSmartPointer<vtkTable> m_curves;    // w, target, previous
    vtkSmartPointer<vtkTable> m_bars;      // binW, effective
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
};

} // namespace seastate::vis
