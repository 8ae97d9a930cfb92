// Memory and work estimates of a scenario and the caps that refuse it up front.
#include <seastate/core/common/ResourceEstimate.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/session/Scenario.h>
#include <seastate/core/spectra/SeaStateTable.h>

#include <set>
#include <sstream>

namespace seastate::core {
namespace {

std::string showFigure(double value) {
    std::ostringstream out;
    out.precision(3);
    out << value;
    return out.str();
}

std::string describe(const ResourceEstimate& e) {
    return showFigure(e.gridPoints) + " grid points, up to " + showFigure(e.components) + " components" +
           (e.measuredBytes > 0.0
                ? ", " + showFigure(e.measuredBytes / 1e6) + " MB to read the measured records"
                : "");
}

} // namespace

int arrayValuesPerPoint(const std::vector<std::string>& arrays) {
    int values = 0;
    for (const std::string& name : arrays) {
        const bool vector = name == "Displacement" || name == "Normals" || name == "RestPosition";
        values += vector ? 3 : 1;
    }
    return values;
}

ResourceEstimate estimateResources(const Scenario& scenario) {
    ResourceEstimate e;
    const double m = scenario.grid.cells;
    const double levels = scenario.grid.levels;
    // V = (M+1)^2 + (L-1)(3 M^2/4 + M) (docs/grid.md).
    e.gridPoints = (m + 1.0) * (m + 1.0) + (levels - 1.0) * (0.75 * m * m + m);

    // A transition holds the components of every class it passes through (decaying ones stay
    // until they reach 0), and a turning wind covers up to the whole circle, 2m directions.
    std::set<int> classes;
    bool turns = false;
    for (const WindPoint& p : scenario.wind) {
        classes.insert(SeaStateTable::builtin().lookup(p.speed).number);
        turns = turns || p.directionDeg != scenario.wind.front().directionDeg;
    }
    double frequencies = 0.0;
    for (const SeaStateClass& c : SeaStateTable::builtin().classes()) {
        if (classes.count(c.number) != 0) {
            frequencies += c.band.count;
        }
    }
    e.components = frequencies * scenario.sea.directions * (turns ? 2.0 : 1.0);
    if (scenario.sea.spectrum == SpectrumModel::Measured) {
        // Every record's bins over the full circle: an upper bound for a sea moving between them.
        double bins = 0.0;
        for (const auto& record : scenario.measured.records) {
            bins += record ? static_cast<double>(record->bins.size()) : 0.0;
        }
        e.components = bins * 2.0 * scenario.sea.directions;
    }

    e.pointEvaluations = e.gridPoints * e.components;
    const double perPoint =
        kBytesPerGridPoint + kBytesPerArrayValue * arrayValuesPerPoint(scenario.output.arrays);
    e.bytes = kBaseBytes + e.gridPoints * perPoint +
              e.components * (m + 1.0) * levels * kBytesPerComponentRow;
    if (scenario.sea.spectrum == SpectrumModel::Measured) {
        e.measuredBytes = scenario.measured.textBytes * kBytesPerMeasuredTextByte;
        e.bytes += e.measuredBytes;
    }
    return e;
}

void checkResourceLimits(const ResourceEstimate& e, const ResourceLimits& limits) {
    if (e.bytes > limits.maxBytes) {
        throw ResourceLimitError("needs an estimated " + showFigure(e.bytes / 1e9) + " GB of memory (" +
                                 describe(e) + "); the cap is " + showFigure(limits.maxBytes / 1e9) +
                                 " GB (docs/limits.md)");
    }
    if (e.pointEvaluations > limits.maxPointEvaluations) {
        throw ResourceLimitError("needs an estimated " + showFigure(e.pointEvaluations) +
                                 " component-point evaluations per frame (" + describe(e) +
                                 "); the cap is " + showFigure(limits.maxPointEvaluations) +
                                 " (docs/limits.md)");
    }
}

} // namespace seastate::core
