// Colormaps and colour fields of the sea surface: which scalar colours the surface, through which
// map, over which range.
#pragma once

#include <seastate/core/common/Names.h>

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkLookupTable;

namespace seastate::vis {

/// The colormaps SeaState ships.
enum class Colormap {
    Viridis, ///< perceptually uniform sequential (van der Walt and Smith 2015, matplotlib)
    Balance, ///< diverging blue-white-red, white at 0 whatever the range (for height)
    Folding, ///< blue ramp for values > 0, a bright foam colour for values <= 0 (for J)
};

/// The point scalars the surface can be coloured by.
enum class ColorField {
    Height,                 ///< y displacement (m)
    HorizontalDisplacement, ///< sqrt(dx^2 + dz^2) (m)
    Jacobian,               ///< J of the horizontal map (dimensionless); J <= 0 is folding
    Slope,                  ///< |grad y| = sqrt(nx^2 + nz^2) / ny (dimensionless)
    Shaded,                 ///< no field: one sea-blue, lit, so the light alone shows the waves
};

} // namespace seastate::vis

template <>
struct seastate::core::NameTable<seastate::vis::Colormap> {
    using Colormap = seastate::vis::Colormap;
    static constexpr const char* kWhat = "colormap";
    static constexpr std::array<NamedValue<Colormap>, 3> kTable{{
        {Colormap::Viridis, "viridis", "viridis"},
        {Colormap::Balance, "balance", "balance"},
        {Colormap::Folding, "folding", "folding"},
    }};
};

/// The labels are the scalar bar's titles.
template <>
struct seastate::core::NameTable<seastate::vis::ColorField> {
    using ColorField = seastate::vis::ColorField;
    static constexpr const char* kWhat = "field";
    static constexpr std::array<NamedValue<ColorField>, 5> kTable{{
        {ColorField::Height, "height", "Height (m)"},
        {ColorField::HorizontalDisplacement, "horizontal-displacement",
         "Horizontal displacement (m)"},
        {ColorField::Jacobian, "jacobian", "Jacobian J (1)"},
        {ColorField::Slope, "slope", "Slope |grad y| (1)"},
        {ColorField::Shaded, "shaded", "Shaded (no colour field)"},
    }};
};

namespace seastate::vis {

/// An sRGB colour, each channel in [0, 1].
struct Rgb {
    double r = 0.0;
    double g = 0.0;
    double b = 0.0;
};

/// All colormaps / fields, in menu order (their name tables').
const std::vector<Colormap>& allColormaps();
const std::vector<ColorField>& allColorFields();

/// Short names as used in files and settings, from the name tables; parse throws
/// std::invalid_argument listing the names for any other.
std::string toString(Colormap colormap);
Colormap parseColormap(const std::string& name);
std::string toString(ColorField field);
ColorField parseColorField(const std::string& name);

/// Human-readable label and unit of a field, for the scalar bar ("Height (m)").
std::string fieldTitle(ColorField field);
/// Name of the point-data array that holds the field ("" for Shaded, which has none).
std::string fieldArrayName(ColorField field);
/// The colormap that suits a field best: Balance for height, Folding for J, Viridis otherwise.
Colormap defaultColormap(ColorField field);

/// Colour of a sequential map at t in [0, 1] (t is clamped). For Balance, t = 0.5 is white;
/// for Folding, t is the position in the ramp of positive values.
Rgb colormapColor(Colormap colormap, double t);

/// A lookup table of `entries` colours for the scalar range [lo, hi] (lo < hi). Balance puts white
/// at value 0 and saturates symmetrically at max(|lo|, |hi|); Folding gives every entry whose value
/// is <= 0 (and values below the range) the foam colour and spreads its blue ramp over
/// [max(lo, 0), hi]. Throws std::invalid_argument unless lo < hi, both finite, and
/// entries is in [2, 65536].
vtkSmartPointer<vtkLookupTable> makeLookupTable(Colormap colormap, double lo, double hi,
                                                int entries = 1024);

/// The sea's colour in the Shaded mode.
Rgb shadedSeaColor();

/// Colour given to J <= 0 by the Folding map.
Rgb foamColor();

} // namespace seastate::vis
