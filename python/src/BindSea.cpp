// A sea's components as arrays, and its surface by the fast and the reference evaluators of seed
// paper eq. 5, and its Eulerian gauges.
#include "Arrays.h"
#include "Bindings.h"
#include "SeaObject.h"
#include "SeaOptions.h"
#include "Times.h"

#include <seastate/core/common/Angles.h>
#include <seastate/core/evaluation/ReferenceEvaluator.h>
#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/records/WaveGauge.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>

#include <chrono>
#include <memory>
#include <pybind11/stl.h>

namespace seastate::python {
namespace {

/// One field of every component, as a new array (components are stored as structs: a copy).
py::array_t<double> field(const Sea& sea, double core::WaveComponent::*member) {
    std::vector<double> values;
    values.reserve(sea.set.components.size());
    for (const core::WaveComponent& c : sea.set.components) {
        values.push_back(c.*member);
    }
    return toArray(values);
}

/// core evaluateReference at every point and time, into rows of `out` per time.
void evaluateReference(const std::vector<core::WaveComponent>& components, const ArrayView& x,
                       const ArrayView& z, const std::vector<double>& times, double choppiness,
                       double* outX, double* outY, double* outZ) {
    for (std::size_t n = 0; n < times.size(); ++n) {
        for (std::size_t i = 0; i < x.size; ++i) {
            const core::SurfaceSample s =
                core::evaluateReference(components, x.data[i], z.data[i], times[n], choppiness);
            const std::size_t at = n * x.size + i;
            outX[at] = s.dx;
            outY[at] = s.dy;
            outZ[at] = s.dz;
        }
    }
}

/// The sea's SurfaceEvaluator at every point and time (the points are read in place).
void evaluateFast(Sea& sea, const ArrayView& x, const ArrayView& z,
                  const std::vector<double>& times, double choppiness, double* outX, double* outY,
                  double* outZ) {
    const std::lock_guard<std::mutex> lock(sea.mutex);
    if (!sea.evaluator || sea.evaluatorChoppiness != choppiness) {
        core::EvaluatorParams params;
        params.choppiness = choppiness;
        sea.evaluator = std::make_unique<core::SurfaceEvaluator>(params);
        sea.evaluatorChoppiness = choppiness;
    }
    // The evaluator sums in float (a few 1e-6 m, docs/evaluator.md): float work arrays, widened.
    std::vector<float> fx(x.size), fy(x.size), fz(x.size);
    core::SurfaceOutput out;
    out.dx = fx.data();
    out.dy = fy.data();
    out.dz = fz.data();
    for (std::size_t n = 0; n < times.size(); ++n) {
        sea.evaluator->evaluatePoints(sea.set.components, x.data, z.data, x.size, times[n],
                                      core::kDisplacement, out);
        std::copy(fx.begin(), fx.end(), outX + n * x.size);
        std::copy(fy.begin(), fy.end(), outY + n * x.size);
        std::copy(fz.begin(), fz.end(), outZ + n * x.size);
    }
}

py::tuple surface(Sea& sea, const py::object& x0, const py::object& z0, const py::object& t,
                  const std::string& evaluator, double choppiness) {
    const auto [x, z] = viewPair(x0, "x0", z0, "z0");
    const Times times = readTimes(t);
    if (evaluator != "fast" && evaluator != "reference") {
        throw py::value_error("evaluator must be fast or reference (got " + evaluator + ")");
    }
    // core's check of the choppiness (the same range for every evaluator), for both.
    core::GaugeSolverParams check;
    check.choppiness = choppiness;
    check.validate();
    const std::vector<py::ssize_t> shape = shapeOf(times, x.size);
    py::array_t<double> dx = newArray(shape), dy = newArray(shape), dz = newArray(shape);
    double* outX = dx.mutable_data();
    double* outY = dy.mutable_data();
    double* outZ = dz.mutable_data();
    {
        py::gil_scoped_release release;
        if (evaluator == "reference") {
            evaluateReference(sea.set.components, x, z, times.values, choppiness, outX, outY, outZ);
        } else {
            evaluateFast(sea, x, z, times.values, choppiness, outX, outY, outZ);
        }
    }
    return py::make_tuple(dx, dy, dz);
}

py::dict gauge(const Sea& sea, double x, double z, const py::object& t, double choppiness) {
    const ArrayView times = viewArray(t, "t");
    core::GaugeSolverParams params;
    params.choppiness = choppiness;
    core::WaveGauge gauge(x, z, params);
    const auto n = static_cast<py::ssize_t>(times.size);
    py::array_t<double> eta(n), x0(n), z0(n);
    py::array_t<bool> converged(n);
    std::vector<core::GaugeStatus> status(times.size);
    {
        double* e = eta.mutable_data();
        double* px = x0.mutable_data();
        double* pz = z0.mutable_data();
        bool* ok = converged.mutable_data();
        py::gil_scoped_release release;
        for (std::size_t i = 0; i < times.size; ++i) {
            const core::GaugeReading r = gauge.read(sea.set.components, times.data[i]);
            e[i] = r.sample.dy;
            px[i] = r.x0;
            pz[i] = r.z0;
            ok[i] = r.status == core::GaugeStatus::Converged;
            status[i] = r.status;
        }
    }
    py::list names;
    for (const core::GaugeStatus s : status) {
        names.append(core::toString(s));
    }
    py::dict out;
    out["eta"] = eta;
    out["x0"] = x0;
    out["z0"] = z0;
    out["converged"] = converged;
    out["status"] = names;
    return out;
}

/// Seconds per call of the fast evaluator on the points at time t, called from C++ `repeats`
/// times (the Python call's cost without Python, for docs/python.md's comparison).
double evaluateSeconds(Sea& sea, const py::object& x0, const py::object& z0, double t,
                       int repeats) {
    const auto [x, z] = viewPair(x0, "x0", z0, "z0");
    if (repeats < 1) {
        throw py::value_error("repeats must be >= 1 (got " + std::to_string(repeats) + ")");
    }
    std::vector<double> dx(x.size), dy(x.size), dz(x.size);
    const std::vector<double> times{t};
    py::gil_scoped_release release;
    evaluateFast(sea, x, z, times, 1.0, dx.data(), dy.data(), dz.data()); // warm: threads, buffers
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < repeats; ++i) {
        evaluateFast(sea, x, z, times, 1.0, dx.data(), dy.data(), dz.data());
    }
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    return elapsed.count() / repeats;
}

std::optional<std::string> decimal(const std::optional<py::int_>& value) {
    if (!value) {
        return std::nullopt;
    }
    return std::string(py::repr(*value));
}

} // namespace

std::unique_ptr<Sea> makeSea(const SeaOptions& options) {
    const core::SeaParams params = options.toSeaParams();
    auto sea = std::make_unique<Sea>();
    {
        py::gil_scoped_release release;
        sea->set = core::buildComponents(params);
        sea->diagnostics = core::diagnose(sea->set);
    }
    return sea;
}

void bindSea(py::module_& m) {
    py::class_<Sea>(m, "Sea", R"doc(A steady sea: the components of seed paper section 3.1.

Built from the model options of the command line (`seastate summary`, `seastate components`),
as keywords; an option left at None takes the CLI's default:
  wind (m/s at 19.5 m), direction (deg: where the wind blows toward, from +x toward +z),
  directions (m, bins over the half-plane), spectrum ("pm", "jonswap", "tma"), fetch (m),
  spreading ("ittc", "paper-literal", "cos2s"), s, depth (m), gravity (m/s^2), seed,
  frequencies ("centre", "random", "periodic"), frequency_period (s: T of "periodic", each
  component its own multiple of 2 pi / T), w_min, w_max, dw (rad/s: a band override, all three),
  spectrum_file (an NDBC .data_spec or historical file, or a CSV table) and record
  ("YYYY-MM-DD hh:mm"), for a measured sea.
Frequencies w_i at bin centres, directions by eq. 7, amplitudes by eq. 6
a = sqrt(2 S(w) D(theta) dw dtheta), k by the dispersion relation w^2 = g k tanh(k h).)doc")
        .def(
            py::init(
                [](std::optional<double> wind, std::optional<double> direction,
                   const std::optional<py::int_>& directions, std::optional<std::string> spectrum,
                   std::optional<double> fetch, std::optional<std::string> spreading,
                   std::optional<double> s, std::optional<double> depth,
                   std::optional<double> gravity, const std::optional<py::int_>& seed,
                   std::optional<std::string> frequencies, std::optional<double> frequencyPeriod,
                   std::optional<double> wMin, std::optional<double> wMax, std::optional<double> dw,
                   std::optional<std::string> spectrumFile, std::optional<std::string> record) {
                    SeaOptions o;
                    o.wind = wind;
                    o.direction = direction;
                    o.directions = decimal(directions);
                    o.spectrum = std::move(spectrum);
                    o.fetch = fetch;
                    o.spreading = std::move(spreading);
                    o.s = s;
                    o.depth = depth;
                    o.gravity = gravity;
                    o.seed = decimal(seed);
                    o.frequencies = std::move(frequencies);
                    o.frequencyPeriod = frequencyPeriod;
                    o.wMin = wMin;
                    o.wMax = wMax;
                    o.dw = dw;
                    o.spectrumFile = std::move(spectrumFile);
                    o.record = std::move(record);
                    return makeSea(o);
                }),
            py::kw_only(), py::arg("wind") = py::none(), py::arg("direction") = py::none(),
            py::arg("directions") = py::none(), py::arg("spectrum") = py::none(),
            py::arg("fetch") = py::none(), py::arg("spreading") = py::none(),
            py::arg("s") = py::none(), py::arg("depth") = py::none(),
            py::arg("gravity") = py::none(), py::arg("seed") = py::none(),
            py::arg("frequencies") = py::none(), py::arg("frequency_period") = py::none(),
            py::arg("w_min") = py::none(), py::arg("w_max") = py::none(),
            py::arg("dw") = py::none(), py::arg("spectrum_file") = py::none(),
            py::arg("record") = py::none())
        .def("__len__", [](const Sea& sea) { return sea.set.components.size(); })
        .def_property_readonly(
            "w", [](const Sea& sea) { return field(sea, &core::WaveComponent::w); },
            "Angular frequencies w (rad/s), one per component (frequency-major: i * m + j).")
        .def_property_readonly(
            "theta", [](const Sea& sea) { return field(sea, &core::WaveComponent::theta); },
            "Propagation directions theta (rad, from +x toward +z).")
        .def_property_readonly(
            "k", [](const Sea& sea) { return field(sea, &core::WaveComponent::k); },
            "Wave numbers k (rad/m): w^2 = g k tanh(k h).")
        .def_property_readonly(
            "amplitude", [](const Sea& sea) { return field(sea, &core::WaveComponent::amplitude); },
            "Amplitudes a (m): eq. 6, a = sqrt(2 S(w) D(theta) dw dtheta), D dtheta normalised.")
        .def_property_readonly(
            "phase", [](const Sea& sea) { return field(sea, &core::WaveComponent::phase); },
            "Initial phases phi in [0, 2 pi) (rad), seeded.")
        .def_property_readonly(
            "dw", [](const Sea& sea) { return field(sea, &core::WaveComponent::dw); },
            "Widths of the frequency bins dw (rad/s).")
        .def_property_readonly(
            "dtheta", [](const Sea& sea) { return field(sea, &core::WaveComponent::dtheta); },
            "Widths of the direction bins dtheta (rad): pi / m (eq. 7).")
        .def_property_readonly(
            "horizontal_scale",
            [](const Sea& sea) { return field(sea, &core::WaveComponent::horizontalScale); },
            "Horizontal over vertical orbit semi-axis q = coth(k h) (1 in deep water).")
        .def_property_readonly(
            "sea_state_class", [](const Sea& sea) { return sea.set.seaStateClass; },
            "The class of the sea-state table (Table 1) for the wind.")
        .def_property_readonly(
            "band", [](const Sea& sea) { return bandDict(sea.set.band); },
            "The simulated band: w_min, w_max, dw (rad/s), count.")
        .def_property_readonly(
            "spectrum", [](const Sea& sea) { return core::toString(sea.set.params.spectrum); },
            "The spectrum model's name.")
        .def_property_readonly(
            "direction", [](const Sea& sea) { return core::radToDeg(sea.set.params.direction); },
            "Direction the wind blows toward (deg, from +x toward +z), wrapped.")
        .def_property_readonly(
            "diagnostics",
            [](const Sea& sea) {
                const core::SeaDiagnostics& d = sea.diagnostics;
                py::dict out;
                out["hs_full"] = d.hsFull;
                out["hs_band"] = d.hsBand;
                out["hs_components"] = d.hsComponents;
                out["w_peak"] = d.peakFrequency;
                out["tp"] = d.tp;
                out["tm01"] = d.tm01;
                out["tm02"] = d.tm02;
                out["variance"] = d.variance;
                out["steepness"] = d.steepness;
                return out;
            },
            R"doc(What `seastate summary` reports: hs_full = 4 sqrt(m0) (m) of the spectrum,
hs_band of the simulated band, hs_components = 4 sqrt(sum a^2 / 2), w_peak (rad/s),
tp = 2 pi / w_p, tm01 = 2 pi m0 / m1, tm02 = 2 pi sqrt(m0 / m2) (s), variance (m^2),
steepness sum a k.)doc")
        .def(
            "surface", &surface, py::arg("x0"), py::arg("z0"), py::arg("t"),
            py::arg("evaluator") = "fast", py::arg("choppiness") = 1.0,
            R"doc(Displacement (dx, dy, dz) (m) of the rest points (x0[i], z0[i]) (m) at times t (s).

Seed paper eq. 5 with the initial phase: p = k (x0 cos theta + z0 sin theta) - w t + phi,
dx = -lambda sum cos(theta) q a sin p, dy = sum a cos p, dz = -lambda sum sin(theta) q a sin p,
lambda the choppiness in [0, 10], q = coth(k h). y is up: dy is the height.
x0, z0: 1-D float64 arrays of one length, read in place; t: a number (outputs shaped like x0) or
a 1-D float64 array (outputs of shape (len(t), len(x0))).
evaluator: "fast" (core SurfaceEvaluator: float sums, within a few 1e-6 m of the reference) or
"reference" (core evaluateReference: the plain double sum). Runs without the GIL.)doc")
        .def(
            "gauge", &gauge, py::arg("x"), py::arg("z"), py::arg("t"), py::arg("choppiness") = 1.0,
            R"doc(An Eulerian gauge at the fixed position (x, z) (m) over the times t (s, 1-D float64).

Each time, Newton steps find the rest point (x0, z0) whose displaced position is (x, z)
(core WaveGauge, docs/gauges.md), starting from the previous time's. Returns a dict: eta
(m, the elevation at the gauge), x0, z0 (m), converged (bool), status (names). Runs without the
GIL.)doc")
        .def(
            "_evaluate_seconds", &evaluateSeconds, py::arg("x0"), py::arg("z0"), py::arg("t"),
            py::arg("repeats") = 100,
            R"doc(Seconds per call of the fast evaluation of surface(x0, z0, t) made from C++, without
Python (the same evaluator, widening included): a measurement aid for docs/python.md.)doc");
}

} // namespace seastate::python
