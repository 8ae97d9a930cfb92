// A sea's directional spectrum in wavespectra's conventions (frequency in Hz, direction the waves
// come from in degrees true, density in m^2 s/deg), as NumPy arrays and as an xarray Dataset.
#include "Arrays.h"
#include "Bindings.h"
#include "SeaObject.h"

#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Compass.h>

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

namespace seastate::python {
namespace {

/// The sea's components as an n x m grid of frequency bins i and direction bins j, stored
/// frequency-major (component i m + j); `order` lists j by increasing bearing-from.
struct Grid {
    std::size_t n = 0;
    std::size_t m = 0;
    std::vector<std::size_t> order;
};

/// Throws ValueError unless every frequency bin holds the same direction bins.
Grid gridOf(const std::vector<core::WaveComponent>& c) {
    const std::string notGrid =
        "the sea's components are not a grid of frequency and direction bins (as a steady sea "
        "with frequencies=\"centre\" is), so they have no directional spectrum";
    if (c.empty()) {
        throw py::value_error("the sea has no components, so it has no directional spectrum");
    }
    Grid grid;
    while (grid.m < c.size() && c[grid.m].w == c[0].w) {
        ++grid.m;
    }
    if (c.size() % grid.m != 0) {
        throw py::value_error(notGrid);
    }
    grid.n = c.size() / grid.m;
    for (std::size_t i = 0; i < grid.n; ++i) {
        for (std::size_t j = 0; j < grid.m; ++j) {
            const core::WaveComponent& at = c[i * grid.m + j];
            const core::WaveComponent& row = c[i * grid.m];
            const core::WaveComponent& column = c[j];
            if (at.w != row.w || at.dw != row.dw || at.theta != column.theta ||
                at.dtheta != column.dtheta || (i > 0 && row.w <= c[(i - 1) * grid.m].w)) {
                throw py::value_error(notGrid);
            }
        }
    }
    grid.order.resize(grid.m);
    std::iota(grid.order.begin(), grid.order.end(), std::size_t{0});
    std::stable_sort(grid.order.begin(), grid.order.end(), [&c](std::size_t a, std::size_t b) {
        return core::bearingFrom(c[a].theta) < core::bearingFrom(c[b].theta);
    });
    return grid;
}

/// freq, dir, efth, dfreq and ddir as new arrays.
py::dict directionalSpectrum(const Sea& sea) {
    const std::vector<core::WaveComponent>& c = sea.set.components;
    const Grid grid = gridOf(c);
    const auto n = static_cast<py::ssize_t>(grid.n);
    const auto m = static_cast<py::ssize_t>(grid.m);
    py::array_t<double> freq(n), dfreq(n), dir(m), ddir(m), efth({n, m});
    double* f = freq.mutable_data();
    double* df = dfreq.mutable_data();
    double* d = dir.mutable_data();
    double* dd = ddir.mutable_data();
    double* e = efth.mutable_data();
    for (std::size_t i = 0; i < grid.n; ++i) {
        f[i] = c[i * grid.m].w / core::kTwoPi;
        df[i] = c[i * grid.m].dw / core::kTwoPi;
    }
    for (std::size_t j = 0; j < grid.m; ++j) {
        const core::WaveComponent& column = c[grid.order[j]];
        d[j] = core::bearingFrom(column.theta);
        dd[j] = core::radToDeg(column.dtheta);
    }
    // Eq. 6 read backwards: a^2 / 2 = E dw dtheta, the variance of the cell (m^2).
    for (std::size_t i = 0; i < grid.n; ++i) {
        for (std::size_t j = 0; j < grid.m; ++j) {
            const double a = c[i * grid.m + grid.order[j]].amplitude;
            e[i * grid.m + j] = 0.5 * a * a / (df[i] * dd[j]);
        }
    }
    py::dict out;
    out["freq"] = freq;
    out["dir"] = dir;
    out["efth"] = efth;
    out["dfreq"] = dfreq;
    out["ddir"] = ddir;
    return out;
}

/// The same as an xarray Dataset; raises ModuleNotFoundError when xarray is not installed.
py::object toXarray(const Sea& sea) {
    py::module_ xarray;
    try {
        xarray = py::module_::import("xarray");
    } catch (const py::error_already_set& error) {
        if (!error.matches(PyExc_ImportError)) {
            throw;
        }
        throw py::import_error("Sea.to_xarray needs xarray (Debian: python3-xarray): " +
                               std::string(error.what()));
    }
    const py::dict s = directionalSpectrum(sea);
    py::dict freqAttrs;
    freqAttrs["units"] = "Hz";
    freqAttrs["standard_name"] = "sea_surface_wave_frequency";
    py::dict dirAttrs;
    dirAttrs["units"] = "degree";
    dirAttrs["standard_name"] = "sea_surface_wave_from_direction";
    py::dict efthAttrs;
    efthAttrs["units"] = "m2 s degree-1";
    efthAttrs["standard_name"] = "sea_surface_wave_directional_variance_spectral_density";
    py::dict coords;
    coords["freq"] = py::make_tuple("freq", s["freq"], freqAttrs);
    coords["dir"] = py::make_tuple("dir", s["dir"], dirAttrs);
    py::dict variables;
    variables["efth"] = py::make_tuple(py::make_tuple("freq", "dir"), s["efth"], efthAttrs);
    py::dict attrs;
    attrs["source"] = "SeaState";
    attrs["spectrum"] = core::toString(sea.set.params.spectrum);
    return xarray.attr("Dataset")(variables, coords, attrs);
}

} // namespace

void bindDirectional(py::module_& m) {
    auto sea = py::reinterpret_borrow<py::class_<Sea>>(m.attr("Sea"));
    sea.def("directional_spectrum", &directionalSpectrum,
            R"doc(The sea's directional spectrum in wavespectra's conventions, as new NumPy arrays.

A dict: freq (Hz, f = w / 2 pi, increasing), dir (degree true the waves come from,
bearing_from = theta - 90 deg in [0, 360), increasing: docs/directions.md), efth (m^2 s deg^-1,
shape (len(freq), len(dir))), dfreq (Hz) and ddir (deg), the widths of the bins. Each cell holds
the variance of its component, eq. 6 read backwards: efth dfreq ddir = a^2 / 2, so
4 sqrt(sum efth dfreq ddir) is the sea's Hs of its components, and for the model's bins
efth = 2 pi (pi / 180) S(w) D(theta) with the discrete normalisation of D. Needs a steady sea
whose components are a grid of bins (frequencies="centre", or a measured file); raises ValueError
otherwise.)doc");
    sea.def("to_xarray", &toXarray,
            R"doc(directional_spectrum() as an xarray Dataset in wavespectra's conventions.

Data variable efth (m2 s degree-1) with dims (freq, dir), coordinates freq (Hz) and dir (degree,
coming from), so that wavespectra's hs, 4 sqrt(sum efth dfreq ddir) with its own bin widths from
the coordinates, is the sea's. Needs xarray (Debian: python3-xarray): raises ImportError without
it; the rest of the module does not use it.)doc");
}

} // namespace seastate::python
