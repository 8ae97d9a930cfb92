// What each of the Charts dock's charts shows, as a table (its "Save as CSV").
#include <seastate/vis/charts/ChartOverlays.h>

#include <cstdio>
#include <stdexcept>
#include <string>

namespace seastate::vis {
namespace {

constexpr double kDegreesPerRadian = 57.295779513082320876;

} // namespace

std::string ChartOverlays::chartTitle(int chart) {
    switch (chart) {
    case 0:
        return "Spectrum";
    case 1:
        return "Component amplitudes";
    case 2:
        return "Hs history";
    default:
        throw std::invalid_argument("chart " + std::to_string(chart) + ": not one of 0, 1, 2");
    }
}

ChartTable ChartOverlays::shownTable(int chart) const {
    ChartTable table;
    table.title = chartTitle(chart);
    if (chart == 0) {
        const SpectrumOnAxis shown = spectrumOnAxis(m_spectrum, m_axis);
        const std::string density = spectrumDensityTitle(m_axis);
        table.notes.emplace_back(hsSummary(m_spectrum) + " (Hs of the components of a target Hs)");
        table.notes.emplace_back(
            "live: the live components' cells (a^2 / (2 dw) each) summed at x");
        if (m_axis == SpectrumAxis::Period) {
            table.notes.emplace_back("density per Hz at f = 1/T, as buoy spectra are plotted; its "
                                     "area over T is not m0");
        }
        table.columns = {spectrumAxisTitle(m_axis), "target " + density};
        if (!shown.previous.empty()) {
            table.columns.emplace_back("before " + density);
        }
        table.columns.emplace_back("live " + density);
        for (std::size_t i = 0; i < shown.x.size(); ++i) {
            std::vector<double> row{shown.x[i], shown.target[i]};
            if (!shown.previous.empty()) {
                row.push_back(shown.previous[i]);
            }
            row.push_back(shown.live[i]);
            table.rows.push_back(std::move(row));
        }
    } else if (chart == 1) {
        const AmplitudeChartData& data = m_amplitudes;
        table.notes.emplace_back("state: 0 steady, 1 growing, 2 approaching, 3 dying");
        table.columns = {"id", "w (rad/s)", "direction from the wind (deg)", "dw (rad/s)"};
        table.columns.insert(table.columns.end(), {"a (m)", "target (m)", "state"});
        for (std::size_t c = 0; c < data.w.size(); ++c) {
            // Ids count the components created, far below 2^53: exact as doubles.
            const double id = c < data.id.size() ? static_cast<double>(data.id[c]) : -1.0;
            table.rows.push_back({id, data.w[c], kDegreesPerRadian * data.relative[c], data.dw[c],
                                  data.amplitude[c], data.target[c],
                                  static_cast<double>(m_plotOrder[c])});
        }
    } else {
        const HsHistoryData& data = m_historyData;
        table.columns = {"t (s)", "Hs (m)", "Hs target (m)"};
        for (std::size_t i = 0; i < data.t.size(); ++i) {
            table.rows.push_back({data.t[i], data.hs[i], data.hsTarget[i]});
        }
    }
    return table;
}

} // namespace seastate::vis
