// NumPy arrays at the module's boundary: checked views of float64 input (no copy) and new
// float64 output arrays.
#pragma once

#include <cmath>
#include <cstddef>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <string>
#include <vector>

namespace seastate::python {

namespace py = pybind11;

/// A view of a caller's 1-D array: valid while the caller's array lives (the call's duration).
struct ArrayView {
    const double* data = nullptr;
    std::size_t size = 0;
};

/// The data of `object` without a copy. Throws py::value_error (ValueError) naming `name` unless
/// it is a 1-D, C-contiguous NumPy array of native float64 holding finite values only.
inline ArrayView viewArray(const py::handle& object, const char* name) {
    const std::string prefix = std::string(name) + " must be ";
    if (!py::isinstance<py::array>(object)) {
        throw py::value_error(prefix + "a NumPy array of float64 (got " +
                              std::string(py::str(object.get_type().attr("__name__"))) + ")");
    }
    const auto array = py::reinterpret_borrow<py::array>(object);
    if (!array.dtype().equal(py::dtype::of<double>())) {
        throw py::value_error(prefix + "a NumPy array of float64 (got dtype " +
                              std::string(py::str(array.dtype())) + ")");
    }
    if (array.ndim() != 1) {
        throw py::value_error(prefix + "one-dimensional (got " + std::to_string(array.ndim()) +
                              " dimensions)");
    }
    if ((array.flags() & py::array::c_style) == 0) {
        throw py::value_error(prefix + "C-contiguous (use numpy.ascontiguousarray)");
    }
    ArrayView view{static_cast<const double*>(array.data()),
                   static_cast<std::size_t>(array.size())};
    for (std::size_t i = 0; i < view.size; ++i) {
        if (!std::isfinite(view.data[i])) {
            throw py::value_error(prefix + "finite (element " + std::to_string(i) + " is " +
                                  std::string(py::str(py::float_(view.data[i]))) + ")");
        }
    }
    return view;
}

/// The two views of x and z, which must have the same length.
inline std::pair<ArrayView, ArrayView> viewPair(const py::handle& x, const char* xName,
                                                const py::handle& z, const char* zName) {
    const ArrayView a = viewArray(x, xName);
    const ArrayView b = viewArray(z, zName);
    if (a.size != b.size) {
        throw py::value_error(std::string(xName) + " and " + zName +
                              " must have the same length (got " + std::to_string(a.size) +
                              " and " + std::to_string(b.size) + ")");
    }
    return {a, b};
}

/// A new float64 array of `shape`.
inline py::array_t<double> newArray(const std::vector<py::ssize_t>& shape) {
    return py::array_t<double>(shape);
}

/// A new 1-D float64 array holding `values` (a copy).
inline py::array_t<double> toArray(const std::vector<double>& values) {
    py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
    std::copy(values.begin(), values.end(), out.mutable_data());
    return out;
}

} // namespace seastate::python
