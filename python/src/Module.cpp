// The Python module `seastate`: SeaState's core from Python, with NumPy arrays (docs/python.md).
#include "Bindings.h"

#include <seastate/app/cli/UsageError.h>
#include <seastate/app/scenario/ScenarioJson.h>

#include <CLI/CLI.hpp>

namespace py = pybind11;

PYBIND11_MODULE(seastate, module) {
    module.doc() =
        "SeaState: wind-driven ocean waves as a sum of spectrum-based Gerstner waves.\n\n"
        "Units are SI (m, s, rad/s, rad/m); directions in degrees are those of the command line:\n"
        "the direction the wind blows toward, from +x toward +z. y is up. Arrays are float64\n"
        "NumPy arrays. Invalid input raises ValueError with the command line's message.";
    // The command line's bad-input errors, with its messages. core's std::invalid_argument
    // (SpectrumFileError among them) is a ValueError already.
    // pybind11's translators take the exception_ptr by value (its ExceptionTranslator type).
    // NOLINTNEXTLINE(performance-unnecessary-value-param)
    py::register_exception_translator([](std::exception_ptr error) {
        try {
            if (error) {
                std::rethrow_exception(error);
            }
        } catch (const seastate::app::UsageError& usage) {
            PyErr_SetString(PyExc_ValueError, usage.what());
        } catch (const CLI::ParseError& parse) {
            PyErr_SetString(PyExc_ValueError, parse.what());
        } catch (const seastate::app::ScenarioError& scenario) {
            PyErr_SetString(PyExc_ValueError, scenario.what());
        }
    });
    seastate::python::bindSpectra(module);
    seastate::python::bindSea(module);
    seastate::python::bindKinematics(module);
    seastate::python::bindDirectional(module);
    seastate::python::bindRecords(module);
    seastate::python::bindSession(module);
    seastate::python::bindSeries(module);
}
