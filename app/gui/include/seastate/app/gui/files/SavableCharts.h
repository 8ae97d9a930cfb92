// Every chart of the main window registered with File > Save chart and the charts' right-click
// menus: the Charts dock's three, the two gauge charts and the Directions chart, each as its
// on-screen picture, at a chosen size, as an SVG, PDF or EPS drawing, and as its data. A chart on
// a hidden tab or dock is given the session's current data first, so it saves what it would show.
#pragma once

namespace seastate::vis {
class ChartOverlays;
}

namespace seastate::app {

class ChartSaving;
class ChartsDock;
class DirectionsDock;
class GaugeDock;
class SimulationController;

/// Adds the charts to `saving` in the order File > Save chart lists them (0 to 2 the Charts
/// dock's, then Gauge elevation, Gauge spectra and Directions). Everything outlives `saving`.
void registerSavableCharts(ChartSaving& saving, SimulationController& controller,
                           vis::ChartOverlays& overlays, ChartsDock& charts, GaugeDock& gauges,
                           DirectionsDock& directions);

} // namespace seastate::app
