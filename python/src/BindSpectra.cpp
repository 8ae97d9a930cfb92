// Spectra S(w), spreading D(theta) and the sea-state table (seed paper eq. 1, eq. 2, Table 1).
#include "Arrays.h"
#include "Bindings.h"
#include "SeaOptions.h"

#include <seastate/core/spectra/SeaStateTable.h>
#include <seastate/core/spectra/Spectrum.h>
#include <seastate/core/spectra/Spreading.h>

#include <memory>
#include <pybind11/stl.h>

namespace seastate::python {
namespace {

py::dict classDict(const core::SeaStateClass& row) {
    py::dict out;
    out["class"] = row.number;
    out["name"] = row.name;
    out["u_lo"] = row.uLo;
    out["u_hi"] = row.uHi;
    out["band"] = bandDict(row.band);
    return out;
}

/// f(x[i]) into a new array shaped like x, without the GIL.
template <typename F>
py::array_t<double> mapArray(const ArrayView& x, F f) {
    py::array_t<double> out(static_cast<py::ssize_t>(x.size));
    double* y = out.mutable_data();
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < x.size; ++i) {
        y[i] = f(x.data[i]);
    }
    return out;
}

} // namespace

py::dict bandDict(const core::FrequencyBand& band) {
    py::dict out;
    out["w_min"] = band.wMin;
    out["w_max"] = band.wMax;
    out["dw"] = band.dw;
    out["count"] = band.count;
    return out;
}

void bindSpectra(py::module_& m) {
    m.def(
        "spectrum",
        [](const py::object& w, const std::string& model, std::optional<double> wind,
           std::optional<double> fetch, std::optional<double> gravity,
           std::optional<double> depth) {
            const ArrayView view = viewArray(w, "w");
            SeaOptions options;
            options.spectrum = model;
            options.wind = wind;
            options.fetch = fetch;
            options.gravity = gravity;
            options.depth = depth;
            const std::shared_ptr<const core::Spectrum> spectrum =
                core::makeSpectrum(options.toSeaParams().spectrumParams());
            return mapArray(view, [&spectrum](double x) { return spectrum->density(x); });
        },
        py::arg("w"), py::arg("spectrum") = "pm", py::arg("wind") = py::none(),
        py::arg("fetch") = py::none(), py::arg("gravity") = py::none(),
        py::arg("depth") = py::none(),
        R"doc(Spectral density S(w) (m^2 s/rad) at the angular frequencies w (rad/s, float64 array).

spectrum: "pm" (Pierson-Moskowitz, seed paper eq. 1:
  S = alpha g^2 / w^5 exp(-beta (g / (u w))^4), alpha = 8.1e-3, beta = 0.74),
  "jonswap" (Hasselmann et al. 1973, fetch-limited, capped at the fully developed sea),
  "tma" (Bouws et al. 1985: JONSWAP times the depth function phi(w sqrt(h / g)); needs depth).
wind: u at 19.5 m (m/s), default 10; fetch: JONSWAP/TMA fetch (m), default 1e5;
gravity: g (m/s^2), default 9.8; depth: water depth h (m), default deep water.
S is 0 for w <= 0. Options, defaults and messages are those of `seastate summary`.)doc");

    m.def(
        "spreading",
        [](const py::object& theta, const std::string& model, std::optional<double> s) {
            const ArrayView view = viewArray(theta, "theta");
            SeaOptions options;
            options.spreading = model;
            options.s = s;
            const std::shared_ptr<const core::Spreading> spreading =
                core::makeSpreading(options.toSeaParams().spreading);
            return mapArray(view, [&spreading](double x) { return spreading->density(x); });
        },
        py::arg("theta"), py::arg("spreading") = "ittc", py::arg("s") = py::none(),
        R"doc(Directional spreading D(theta) (1/rad) at directions theta relative to the wind (rad).

spreading: "ittc" (D = (2/pi) cos^2(theta) for |theta| <= pi/2, the seed paper's eq. 2 as
  meant), "paper-literal" (eq. 2 as printed, (2/pi) cos^2(theta/2)), "cos2s"
  (Longuet-Higgins et al. 1963, C(s) cos^(2s)(theta/2)); s: the cos-2s parameter, default 10.
These are the continuous D; a sea's direction weights D dtheta are rescaled to sum 1.)doc");

    m.def(
        "sea_state",
        [](double wind) {
            SeaOptions options;
            options.wind = wind;
            options.toSeaParams(); // the command line's check of the wind
            return classDict(core::SeaStateTable::builtin().lookup(wind));
        },
        py::arg("wind"),
        R"doc(The sea-state class of a wind speed (m/s, at 19.5 m): seed paper Table 1.

Returns a dict: class (1..6), name, u_lo, u_hi (m/s, the class is [u_lo, u_hi)) and band
(w_min, w_max, dw in rad/s, count: the simulated frequency bins, centres w_min + (i + 1/2) dw).)doc");

    m.def(
        "sea_state_table",
        [] {
            py::list rows;
            for (const core::SeaStateClass& row : core::SeaStateTable::builtin().classes()) {
                rows.append(classDict(row));
            }
            return rows;
        },
        R"doc(Every class of the sea-state table (seed paper Table 1), as sea_state's dicts.)doc");
}

} // namespace seastate::python
