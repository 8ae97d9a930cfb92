// Colormap tables, field names and lookup-table construction for the sea surface.
#include <seastate/vis/scene/Colormaps.h>

#include <vtkLookupTable.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace seastate::vis {
namespace {

using Stops = std::vector<Rgb>;

// matplotlib's viridis (van der Walt and Smith 2015) sampled at t = 0, 0.1, ..., 1; linear
// interpolation between these 11 samples stays within 1/255 of the 256-entry table.
const Stops& viridisStops() {
    static const Stops stops{{0.267004, 0.004874, 0.329415}, {0.282623, 0.140926, 0.457517},
                             {0.253935, 0.265254, 0.529983}, {0.206756, 0.371758, 0.553117},
                             {0.163625, 0.471133, 0.558148}, {0.127568, 0.566949, 0.550556},
                             {0.134692, 0.658636, 0.517649}, {0.266941, 0.748751, 0.440573},
                             {0.477504, 0.821444, 0.318195}, {0.741388, 0.873449, 0.149561},
                             {0.993248, 0.906157, 0.143936}};
    return stops;
}

// ColorBrewer RdBu, 11 classes (Brewer 2003), reversed so that low values are blue; the middle
// stop is near-white.
const Stops& balanceStops() {
    static const Stops stops{{0.020, 0.188, 0.380}, {0.129, 0.400, 0.675}, {0.263, 0.576, 0.765},
                             {0.573, 0.773, 0.871}, {0.820, 0.898, 0.941}, {0.969, 0.969, 0.969},
                             {0.992, 0.859, 0.780}, {0.957, 0.647, 0.510}, {0.839, 0.376, 0.302},
                             {0.698, 0.094, 0.169}, {0.404, 0.000, 0.122}};
    return stops;
}

// Positive J: light blue where the surface is compressed (J near 0) to deep blue where it is
// stretched, so the foam colour of J <= 0 is the only warm colour on the surface.
const Stops& foldingStops() {
    static const Stops stops{{0.78, 0.90, 0.97},
                             {0.42, 0.68, 0.86},
                             {0.16, 0.42, 0.68},
                             {0.05, 0.20, 0.44},
                             {0.02, 0.09, 0.24}};
    return stops;
}

const Stops& stopsOf(Colormap colormap) {
    switch (colormap) {
    case Colormap::Viridis:
        return viridisStops();
    case Colormap::Balance:
        return balanceStops();
    case Colormap::Folding:
        return foldingStops();
    }
    throw std::invalid_argument("colormap: unknown value");
}

Rgb interpolate(const Stops& stops, double t) {
    const double clamped = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
    const double position = clamped * static_cast<double>(stops.size() - 1);
    const auto lower = std::min(static_cast<std::size_t>(position), stops.size() - 2);
    const double f = position - static_cast<double>(lower);
    const Rgb& a = stops[lower];
    const Rgb& b = stops[lower + 1];
    return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

} // namespace

const std::vector<Colormap>& allColormaps() {
    static const std::vector<Colormap> all = core::valuesOf<Colormap>();
    return all;
}

const std::vector<ColorField>& allColorFields() {
    static const std::vector<ColorField> all = core::valuesOf<ColorField>();
    return all;
}

std::string toString(Colormap colormap) {
    return core::toString(colormap);
}

Colormap parseColormap(const std::string& name) {
    return core::parseName<Colormap>(name);
}

std::string toString(ColorField field) {
    return core::toString(field);
}

ColorField parseColorField(const std::string& name) {
    return core::parseName<ColorField>(name);
}

std::string fieldTitle(ColorField field) {
    return core::labelOf(field);
}

std::string fieldArrayName(ColorField field) {
    switch (field) {
    case ColorField::Height:
        return "Height";
    case ColorField::HorizontalDisplacement:
        return "HorizontalDisplacement";
    case ColorField::Jacobian:
        return "Jacobian";
    case ColorField::Slope:
        return "Slope";
    case ColorField::Shaded:
        return "";
    }
    throw std::invalid_argument("field: unknown value");
}

Colormap defaultColormap(ColorField field) {
    switch (field) {
    case ColorField::Height:
        return Colormap::Balance;
    case ColorField::Jacobian:
        return Colormap::Folding;
    case ColorField::HorizontalDisplacement:
    case ColorField::Slope:
    case ColorField::Shaded:
        return Colormap::Viridis;
    }
    return Colormap::Viridis;
}

Rgb colormapColor(Colormap colormap, double t) {
    return interpolate(stopsOf(colormap), t);
}

Rgb shadedSeaColor() {
    return {0.16, 0.42, 0.62};
}

Rgb foamColor() {
    return {1.0, 0.55, 0.05};
}

vtkSmartPointer<vtkLookupTable> makeLookupTable(Colormap colormap, double lo, double hi,
                                                int entries) {
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
        throw std::invalid_argument("colour range must be finite with lo < hi (got [" +
                                    std::to_string(lo) + ", " + std::to_string(hi) + "])");
    }
    if (entries < 2 || entries > 65536) {
        throw std::invalid_argument("lookup table entries must be in [2, 65536] (got " +
                                    std::to_string(entries) + ")");
    }
    auto table = vtkSmartPointer<vtkLookupTable>::New();
    table->SetNumberOfTableValues(entries);
    table->SetTableRange(lo, hi);
    const double halfWidth = std::max(std::abs(lo), std::abs(hi));
    const Rgb foam = foamColor();
    const double rampLo = std::max(lo, 0.0);
    for (int i = 0; i < entries; ++i) {
        // Value at the centre of entry i: vtkLookupTable maps [lo, hi] onto the entries linearly.
        const double value = lo + (i + 0.5) * (hi - lo) / entries;
        Rgb colour;
        switch (colormap) {
        case Colormap::Viridis:
            colour = colormapColor(colormap, (i + 0.5) / entries);
            break;
        case Colormap::Balance:
            colour = colormapColor(colormap, 0.5 + 0.5 * value / halfWidth);
            break;
        case Colormap::Folding:
            // The ramp spans the positive part of the range, so J near 1 keeps its contrast.
            colour =
                value <= 0.0 ? foam : colormapColor(colormap, (value - rampLo) / (hi - rampLo));
            break;
        }
        table->SetTableValue(i, colour.r, colour.g, colour.b, 1.0);
    }
    // Folding keeps J <= 0 in the foam colour even when a fixed range starts above 0.
    const double* below = table->GetTableValue(0);
    const std::array<double, 4> belowColour =
        colormap == Colormap::Folding ? std::array<double, 4>{foam.r, foam.g, foam.b, 1.0}
                                      : std::array<double, 4>{below[0], below[1], below[2], 1.0};
    table->SetBelowRangeColor(belowColour.data());
    table->SetAboveRangeColor(table->GetTableValue(entries - 1));
    table->UseBelowRangeColorOn();
    table->UseAboveRangeColorOn();
    return table;
}

} // namespace seastate::vis
