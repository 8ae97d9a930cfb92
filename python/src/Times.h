// The times of a call: one number (outputs shaped like the points) or a 1-D float64 array
// (outputs with a leading time axis).
#pragma once

#include "Arrays.h"

#include <cmath>
#include <string>
#include <vector>

namespace seastate::python {

/// Times (s): one number, or the values of a 1-D array.
struct Times {
    std::vector<double> values;
    bool scalar = false;
};

/// The times `t`: a Python number or a checked 1-D float64 array (viewArray). Throws ValueError
/// for a non-finite number or a bad array.
inline Times readTimes(const py::object& t) {
    Times times;
    if (py::isinstance<py::float_>(t) || py::isinstance<py::int_>(t)) {
        const double value = t.cast<double>();
        if (!std::isfinite(value)) {
            throw py::value_error("t must be finite (got " + std::string(py::str(t)) + ")");
        }
        times.values = {value};
        times.scalar = true;
        return times;
    }
    const ArrayView view = viewArray(t, "t");
    times.values.assign(view.data, view.data + view.size);
    return times;
}

/// The shape of an output of `points` values per time, with `trailing` extra axes: (points,
/// trailing...) for one time as a number, (len(t), points, trailing...) for an array of times.
inline std::vector<py::ssize_t> shapeOf(const Times& times, std::size_t points,
                                        const std::vector<py::ssize_t>& trailing = {}) {
    std::vector<py::ssize_t> shape;
    if (!times.scalar) {
        shape.push_back(static_cast<py::ssize_t>(times.values.size()));
    }
    shape.push_back(static_cast<py::ssize_t>(points));
    shape.insert(shape.end(), trailing.begin(), trailing.end());
    return shape;
}

} // namespace seastate::python
