// Lines about measured records, in the compass convention of docs/directions.md.
#include <seastate/app/measured/MeasuredFiles.h>
#include <seastate/app/measured/RecordSummary.h>
#include <seastate/core/common/Compass.h>
#include <seastate/core/common/Names.h>
#include <seastate/core/spectra/Spreading.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace seastate::app {

RecordSummary summarizeRecord(const core::MeasuredSpectrum& record) {
    RecordSummary s;
    s.time = record.time;
    s.hs = 4.0 * std::sqrt(std::max(record.variance(), 0.0));
    double largest = 0.0;
    for (const core::MeasuredBin& bin : record.bins) {
        if (bin.density > largest) {
            largest = bin.density;
            s.tp = core::kTwoPi / bin.w;
        }
    }
    s.directional = record.directional();
    s.meanDirection = record.meanDirection();
    return s;
}

std::string directionText(double theta) {
    char text[128];
    std::snprintf(text, sizeof text, "toward %.0f deg, from %.0f deg true (%s)",
                  core::wrapDegrees(core::radToDeg(theta)), core::bearingFrom(theta),
                  core::compassPoint(core::bearingFrom(theta)));
    return text;
}

std::string recordFacts(const RecordSummary& s) {
    char text[128];
    std::snprintf(text, sizeof text, "Hs %.2f m  Tp %.1f s  ", s.hs, s.tp);
    std::string line = text;
    if (std::isnan(s.meanDirection)) {
        return line + "no directional data";
    }
    std::snprintf(text, sizeof text, "from %.0f deg true (%s)", core::bearingFrom(s.meanDirection),
                  core::compassPoint(core::bearingFrom(s.meanDirection)));
    return line + text;
}

std::string assumedDirectionNote(const core::SeaParams& sea) {
    if (sea.spectrum != core::SpectrumModel::Measured || !sea.measured ||
        sea.measured->directional()) {
        return {};
    }
    const std::string file = std::filesystem::path(sea.measured->source).filename().string();
    return (file.empty() ? std::string("the record") : file) +
           " has no directional data: " + core::labelOf(sea.spreading.model) +
           " spreading assumed around " + directionText(sea.direction);
}

} // namespace seastate::app

namespace seastate::app {

std::string assumedDirectionNote(const core::Scenario& scenario) {
    if (scenario.sea.spectrum != core::SpectrumModel::Measured || scenario.wind.empty()) {
        return {};
    }
    core::SeaParams sea = scenario.seaParams(scenario.wind.front().speed,
                                             core::degToRad(scenario.wind.front().directionDeg));
    for (const auto& record : scenario.measured.records) {
        sea.measured = record;
        std::string note = assumedDirectionNote(sea);
        if (!note.empty()) {
            return note;
        }
    }
    return {};
}

} // namespace seastate::app

namespace seastate::app {

std::vector<RecordChoice> recordChoices(const MeasuredSource& source) {
    std::vector<RecordChoice> choices;
    for (const std::string& time : source.times()) {
        const auto record = source.record(time);
        choices.push_back({time, (time.empty() ? std::string("table") : time) + "   " +
                                     recordFacts(summarizeRecord(*record))});
    }
    return choices;
}

} // namespace seastate::app
