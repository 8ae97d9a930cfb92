// The info panel's facts of a session's current sea.
#include <seastate/app/gui/docks/SeaInfo.h>
#include <seastate/app/measured/RecordSummary.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/core/spectra/SeaStateTable.h>

#include <cmath>

namespace seastate::app {

SeaInfo seaInfo(const core::SeaSession& session) {
    const core::SeaParams sea = session.model().currentSea();
    const core::SeaStateClass& seaClass = core::SeaStateTable::builtin().lookup(sea.windSpeed);
    const core::FrequencyBand& band = session.band();
    const core::WindModelDiagnostics live = session.diagnostics();
    const core::SeaDiagnostics d = session.seaDiagnostics();
    SeaInfo info;
    info.seaStateClass = seaClass.number;
    info.className = seaClass.name;
    info.bandMin = band.wMin;
    info.bandMax = band.wMax;
    info.dw = band.dw;
    info.frequencies = band.count;
    info.directions = sea.directions;
    info.components = live.componentCount;
    info.hsFull = d.hsFull;
    info.hsBand = d.hsBand;
    info.hsTarget = live.hsTarget;
    info.hsComponents = live.hs;
    info.tp = d.tp;
    info.wPeak = d.tp > 0.0 ? d.peakFrequency : 0.0;
    info.vertices = session.grid().vertexCount();
    info.spacing = session.grid().spacing();
    info.settled = live.settled;
    info.gridSide = session.gridSide();
    info.peakWavelength = session.peakWavelength();
    info.arrowDirection = sea.direction;
    if (sea.spectrum == core::SpectrumModel::Measured && sea.measured) {
        // A measured sea has no wind class: its bins (uneven) over the full circle (2m).
        const core::MeasuredSpectrum& record = *sea.measured;
        info.seaStateClass = 0;
        info.className = "measured, record " + (record.time.empty() ? "of a table" : record.time);
        info.bandMin = record.bins.front().wLow;
        info.bandMax = record.bins.back().wHigh;
        info.dw = 0.0;
        info.frequencies = static_cast<int>(record.bins.size());
        info.directions = 2 * sea.directions;
        const RecordSummary summary = summarizeRecord(record);
        info.measured = true;
        info.recordTime = record.time;
        info.recordFacts = recordFacts(summary);
        info.meanDirection = summary.meanDirection;
        info.assumedDirections = assumedDirectionNote(sea);
        info.arrowDirection =
            std::isnan(summary.meanDirection) ? sea.direction : summary.meanDirection;
    }
    return info;
}

} // namespace seastate::app
