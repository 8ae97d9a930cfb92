// Saving the GUI's charts: each chart as a PNG picture of what it shows (at its on-screen pixels or
// at a chosen size or scale), an SVG, PDF or EPS vector drawing, or a CSV table of its data
// (vis::ChartTable), from File > Save chart and from a right click on the chart.
#pragma once

#include <seastate/vis/charts/ChartTable.h>

#include <QObject>
#include <QSize>
#include <QString>

#include <functional>
#include <vector>

class QImage;
class vtkImageData;
class QMenu;
class QPoint;
class QWidget;

namespace seastate::app {

/// A chart that can be saved.
struct SavableChart {
    QString title;                          ///< "Spectrum": menu entries and file names
    std::function<QImage()> picture;        ///< as shown now; a null image while it is hidden
    std::function<vis::ChartTable()> table; ///< what it shows
    /// The chart drawn alone at a chosen size (pixels), whether shown or not; empty when the
    /// chart can only be grabbed from the screen (picture).
    std::function<QImage(const QSize&)> render = nullptr;
    /// Writes the chart drawn alone on a page of the size given (pixels) to the path given, as
    /// SVG, PDF or EPS by its extension (vis/ChartFiles.h), whether shown or not; throws
    /// std::exception with the reason on failure. Empty: no vector format.
    std::function<void(const QSize&, const QString&)> vector = nullptr;
};

/// The page of a vector file saved without a size (pixels).
inline const QSize kDefaultChartPage(900, 600);

/// A size typed in the save dialog: "1200x800" (pixels, each 16 to 8192), or a scale of the
/// on-screen size, "2x" (0.25 to 16; `onScreen` must then be valid). An invalid QSize when the
/// text is neither or out of range.
QSize parseChartSize(const QString& text, const QSize& onScreen);

/// QImage of a VTK image (RGB or RGBA, bottom row first); null for a null or empty image.
QImage toQImage(vtkImageData* image);

/// The part of a view's `framebuffer` (device pixels, top row first) inside a chart's rectangle
/// x, y, width, height in VTK's pixels (origin bottom left); null when it is empty.
QImage cropChart(const QImage& framebuffer, float x, float y, float width, float height);

/// Writes `chart` to `path` by its extension (any case): .png a picture, .csv a table, .svg, .pdf
/// or .eps a vector drawing (SavableChart::vector, on a page of `size`, kDefaultChartPage when
/// size is invalid). A PNG is `size` pixels when the chart can render itself
/// (SavableChart::render) and size is valid, else the on-screen picture, or, on a hidden tab or
/// dock, the chart rendered at kDefaultChartPage. The file appears whole or not at all. Returns
/// "" or why it failed.
QString saveChart(const SavableChart& chart, const QString& path, const QSize& size = QSize());

class ChartSaving : public QObject {
    Q_OBJECT
public:
    /// `window` parents the dialogs.
    explicit ChartSaving(QWidget* window);

    /// Registers a chart; it gets an entry in menu().
    void add(SavableChart chart);
    /// File > Save chart: one entry per chart, each asking for a .png or .csv file.
    QMenu* menu() const { return m_menu; }
    /// A right click on `view` offers to save the charts whose indices (in the order they were
    /// added) `chartsAt` returns for the clicked point (widget coordinates).
    void offerOnRightClick(QWidget* view, std::function<std::vector<int>(const QPoint&)> chartsAt);

    /// Saves chart `index` to `path` (saveChart, at `size` where it can render itself); emits
    /// saved with a one-line confirmation, or failed on error.
    bool save(int index, const QString& path, const QSize& size = QSize());
    /// Whether chart `index` can be saved as a picture now: it renders itself, or it is shown.
    bool pictureAvailable(int index) const;
    const std::vector<SavableChart>& charts() const { return m_charts; }

signals:
    void failed(const QString& title, const QString& text);
    /// A chart was written: "Saved the Gauge spectra chart to ... (1200 x 800 pixels)".
    void saved(const QString& message);

private:
    void saveDialog(int index);

    QWidget* m_window;
    QMenu* m_menu;
    std::vector<SavableChart> m_charts;
};

} // namespace seastate::app
