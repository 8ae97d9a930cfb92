// The main window's savable charts.
#include <seastate/app/gui/docks/ChartsDock.h>
#include <seastate/app/gui/docks/DirectionsDock.h>
#include <seastate/app/gui/docks/GaugeDock.h>
#include <seastate/app/gui/files/ChartSaving.h>
#include <seastate/app/gui/files/SavableCharts.h>
#include <seastate/app/gui/window/SimulationController.h>
#include <seastate/vis/charts/ChartOverlays.h>
#include <seastate/vis/charts/DirectionChart.h>
#include <seastate/vis/charts/GaugeCharts.h>

#include <QImage>
#include <QObject>
#include <QPoint>
#include <QSize>
#include <QString>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkImageData.h>

#include <array>
#include <vector>

namespace seastate::app {
namespace {

/// The Charts dock's chart `chart` brought to the session's data (the frames feed only the charts
/// shown).
void feed(vis::ChartOverlays& overlays, SimulationController& controller, int chart) {
    if (chart == 0) {
        overlays.setSpectrum(controller.spectrumChart());
    } else if (chart == 1) {
        overlays.setAmplitudes(controller.amplitudeChart());
    } else {
        overlays.setHistory(controller.history());
    }
}

} // namespace

void registerSavableCharts(ChartSaving& saving, SimulationController& controller,
                           vis::ChartOverlays& overlays, ChartsDock& charts, GaugeDock& gauges,
                           DirectionsDock& directions) {
    for (int chart = 0; chart < 3; ++chart) {
        SavableChart savable{QString::fromStdString(vis::ChartOverlays::chartTitle(chart)),
                             [&charts, chart] { return charts.chartImage(chart); },
                             [&overlays, chart] { return overlays.shownTable(chart); }};
        savable.render = [&overlays, &controller, chart](const QSize& size) {
            feed(overlays, controller, chart);
            return toQImage(overlays.renderImage(chart, size.width(), size.height()));
        };
        savable.vector = [&overlays, &controller, chart](const QSize& size, const QString& path) {
            feed(overlays, controller, chart);
            overlays.writeVector(chart, size.width(), size.height(), path.toStdString());
        };
        saving.add(std::move(savable));
    }
    saving.offerOnRightClick(charts.view(), [&charts](const QPoint& at) {
        return charts.chartsAt(at); // charts 0 to 2 were added first
    });
    const int firstGaugeChart = static_cast<int>(saving.charts().size());
    const std::array<QString, 2> gaugeTitles{QObject::tr("Gauge elevation"),
                                             QObject::tr("Gauge spectra")};
    for (int chart = 0; chart < 2; ++chart) {
        SavableChart savable{
            gaugeTitles.at(static_cast<std::size_t>(chart)),
            [&gauges, chart] { return gauges.chartImage(chart); },
            [&gauges, chart] { return gauges.charts().shownTable(chart); },
            [&gauges, chart](const QSize& size) { return gauges.renderChart(chart, size); }};
        savable.vector = [&gauges, chart](const QSize& size, const QString& path) {
            gauges.refresh(); // the data shown now, also while the dock is hidden
            gauges.charts().writeVector(chart, size.width(), size.height(), path.toStdString());
        };
        saving.add(std::move(savable));
    }
    saving.offerOnRightClick(gauges.view(), [&gauges, firstGaugeChart](const QPoint& at) {
        std::vector<int> shown = gauges.chartsAt(at);
        for (int& chart : shown) {
            chart += firstGaugeChart;
        }
        return shown;
    });
    const int directionsChart = static_cast<int>(saving.charts().size());
    // Fed only while on screen: behind its tab it is given the current components first.
    const auto fed = [&directions, &controller]() -> const vis::DirectionChart& {
        if (!directions.shown()) {
            directions.setData(controller.amplitudeChart(), controller.windDirection());
        }
        return directions.chart();
    };
    SavableChart savable{QObject::tr("Directions"),
                         [&directions] { return directions.chartImage(); },
                         [&directions] { return directions.chart().shownTable(); }};
    savable.render = [fed](const QSize& size) {
        return toQImage(fed().renderImage(size.width(), size.height()));
    };
    savable.vector = [fed](const QSize& size, const QString& path) {
        fed().writeVector(size.width(), size.height(), path.toStdString());
    };
    saving.add(std::move(savable));
    saving.offerOnRightClick(directions.view(), [directionsChart](const QPoint&) {
        return std::vector<int>{directionsChart};
    });
}

} // namespace seastate::app
