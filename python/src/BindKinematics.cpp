// Water particle kinematics below a sea's surface (core Kinematics) on NumPy arrays: at fixed
// points (Eulerian, optionally Wheeler-stretched) and of particles (Lagrangian).
#include "Arrays.h"
#include "Bindings.h"
#include "SeaObject.h"
#include "Times.h"

#include <seastate/core/evaluation/Kinematics.h>
#include <seastate/core/spectra/Diagnostics.h>

#include <array>
#include <string>

namespace seastate::python {
namespace {

/// The three coordinate arrays of the points, of one length, read in place.
struct PointViews {
    ArrayView x, y, z;
};

PointViews viewPoints(const py::handle& x, const py::handle& y, const py::handle& z,
                      const std::array<const char*, 3>& names) {
    const auto [a, b] = viewPair(x, names[0], y, names[1]);
    const ArrayView c = viewArray(z, names[2]);
    if (c.size != a.size) {
        throw py::value_error(std::string(names[0]) + " and " + names[2] +
                              " must have the same length (got " + std::to_string(a.size) +
                              " and " + std::to_string(c.size) + ")");
    }
    return {a, b, c};
}

/// The output arrays of a call, written in place: (T, N, 3) vectors and (T, N) scalars, or
/// without the leading T for one time given as a number.
struct Outputs {
    Outputs(const Times& times, std::size_t points)
        : velocity(newArray(shapeOf(times, points, {3}))),
          acceleration(newArray(shapeOf(times, points, {3}))),
          pressure(newArray(shapeOf(times, points))), elevation(newArray(shapeOf(times, points))),
          position(newArray(shapeOf(times, points, {3}))), wet(shapeOf(times, points)),
          v(velocity.mutable_data()), a(acceleration.mutable_data()), p(pressure.mutable_data()),
          e(elevation.mutable_data()), r(position.mutable_data()), w(wet.mutable_data()) {}

    /// Stores sample `s` at flat index `at` (time-major, then point).
    void store(std::size_t at, const core::KinematicsSample& s) const {
        for (std::size_t c = 0; c < 3; ++c) {
            v[3 * at + c] = s.velocity[c];
            a[3 * at + c] = s.acceleration[c];
            r[3 * at + c] = s.position[c];
        }
        p[at] = s.dynamicPressure;
        e[at] = s.elevation;
        w[at] = s.wet;
    }

    py::array_t<double> velocity, acceleration, pressure, elevation, position;
    py::array_t<bool> wet;
    double *v, *a, *p, *e, *r;
    bool* w;
};

core::KinematicsParams paramsOf(const Sea& sea, double density) {
    core::KinematicsParams params;
    params.gravity = sea.set.params.gravity;
    params.depth = sea.set.params.depth;
    params.density = density;
    return params;
}

/// Kinematics::atPoint or ofParticle: a sample at (x, y, z) (m) and time t (s).
using Sampler = core::KinematicsSample (core::Kinematics::*)(double, double, double, double) const;

/// The sea's kinematics with `params` by `sample` at every point of (x, y, z) (named `names` in
/// messages) and every time of t; the loop runs without the GIL.
Outputs sampleAll(const Sea& sea, const core::KinematicsParams& params, const py::object& x,
                  const py::object& y, const py::object& z, const std::array<const char*, 3>& names,
                  const py::object& t, Sampler sample) {
    const PointViews points = viewPoints(x, y, z, names);
    const Times times = readTimes(t);
    const core::Kinematics kinematics(sea.set.components, params);
    Outputs out(times, points.x.size);
    {
        py::gil_scoped_release release;
        for (std::size_t n = 0; n < times.values.size(); ++n) {
            for (std::size_t i = 0; i < points.x.size; ++i) {
                out.store(n * points.x.size + i,
                          (kinematics.*sample)(points.x.data[i], points.y.data[i], points.z.data[i],
                                               times.values[n]));
            }
        }
    }
    return out;
}

/// What both calls return: velocity, acceleration and dynamic pressure.
py::dict motion(const Outputs& out) {
    py::dict result;
    result["velocity"] = out.velocity;
    result["acceleration"] = out.acceleration;
    result["dynamic_pressure"] = out.pressure;
    return result;
}

py::dict eulerian(const Sea& sea, const py::object& x, const py::object& y, const py::object& z,
                  const py::object& t, bool wheeler, double density) {
    core::KinematicsParams params = paramsOf(sea, density);
    params.wheeler = wheeler;
    const Outputs out =
        sampleAll(sea, params, x, y, z, {"x", "y", "z"}, t, &core::Kinematics::atPoint);
    py::dict result = motion(out);
    result["elevation"] = out.elevation;
    result["wet"] = out.wet;
    return result;
}

py::dict lagrangian(const Sea& sea, const py::object& x0, const py::object& y0,
                    const py::object& z0, const py::object& t, double choppiness, double density) {
    core::KinematicsParams params = paramsOf(sea, density);
    params.choppiness = choppiness;
    const Outputs out =
        sampleAll(sea, params, x0, y0, z0, {"x0", "y0", "z0"}, t, &core::Kinematics::ofParticle);
    py::dict result = motion(out);
    result["displacement"] = out.elevation;
    result["position"] = out.position;
    return result;
}

} // namespace

void bindKinematics(py::module_& m) {
    auto sea = py::reinterpret_borrow<py::class_<Sea>>(m.attr("Sea"));
    sea.def(
        "kinematics", &eulerian, py::arg("x"), py::arg("y"), py::arg("z"), py::arg("t"),
        py::kw_only(), py::arg("wheeler") = false, py::arg("density") = core::kSeaWaterDensity,
        R"doc(Water kinematics at the fixed points (x[i], y[i], z[i]) (m) at times t (s): Eulerian.

Linear wave theory on the sea's components (core Kinematics; Dean and Dalrymple 1991, ch. 4),
with the phase p = k (x cos theta + z sin theta) - w t + phi of eq. 5 and h the sea's depth:
  (u, w_z) = sum a w cosh k(y+h) / sinh kh cos p (cos theta, sin theta)   (m/s),
  v        = sum a w sinh k(y+h) / sinh kh sin p                           (m/s, up),
  p_d      = rho g sum a cosh k(y+h) / cosh kh cos p                        (Pa),
the accelerations their time derivatives (m/s^2); deep water replaces each depth factor by
e^{k y}. y is up from the mean level (y <= 0 below it, >= -depth). A point above the local
elevation eta = sum a cos p is dry: its velocity, acceleration and pressure are 0.
wheeler: Wheeler (1970) stretching, the field at y is linear theory's at
h (y - eta) / (h + eta) (deep water y - eta); density rho (kg/m^3).
x, y, z: 1-D float64 arrays of one length, read in place; t: a number or a 1-D float64 array.
Returns a dict of new arrays, shape (len(t), N) or (N,) for one time as a number, and a last
axis of 3 for vectors along (x, y up, z): velocity (m/s), acceleration (m/s^2),
dynamic_pressure (Pa, p + rho g y), elevation (m, eta above each point), wet (bool).
Runs without the GIL. The same numbers as `seastate kinematics`.)doc");
    sea.def(
        "particle_kinematics", &lagrangian, py::arg("x0"), py::arg("y0"), py::arg("z0"),
        py::arg("t"), py::kw_only(), py::arg("choppiness") = 1.0,
        py::arg("density") = core::kSeaWaterDensity,
        R"doc(Kinematics of the particles at rest at (x0[i], y0[i], z0[i]) (m) at times t (s): Lagrangian.

Each particle moves by the Gerstner displacement of eq. 5 with linear theory's depth factors,
  x = x0 - lambda sum cos(theta) a cosh k(y0+h) / sinh kh sin p,
  y = y0 + sum a sinh k(y0+h) / sinh kh cos p,
  z = z0 - lambda sum sin(theta) a cosh k(y0+h) / sinh kh sin p,
with p at the rest position (deep water: e^{k y0} for each factor), so that at y0 = 0 it is the
surface particle of Sea.surface; velocity and acceleration are its time derivatives, and
dynamic_pressure rho g sum a cosh k(y0+h) / cosh kh cos p (Pa), linear theory's p + rho g y at
the particle. y0 in [-depth, 0]; choppiness lambda in [0, 10]; density rho (kg/m^3).
x0, y0, z0: 1-D float64 arrays of one length, read in place; t: a number or a 1-D float64 array.
Returns a dict of new arrays shaped as Sea.kinematics': velocity (m/s), acceleration (m/s^2),
dynamic_pressure (Pa), displacement (m, y - y0) and position (m, where each particle is).
Runs without the GIL. The same numbers as `seastate kinematics --lagrangian`.)doc");
}

} // namespace seastate::python
