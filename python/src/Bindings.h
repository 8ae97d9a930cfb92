// The parts of the Python module, each binding one area of core.
#pragma once

#include <seastate/core/spectra/SeaStateTable.h>

#include <pybind11/pybind11.h>

namespace seastate::python {

/// A band as a dict: w_min, w_max, dw (rad/s) and count.
pybind11::dict bandDict(const core::FrequencyBand& band);

void bindSpectra(pybind11::module_& module);
void bindSea(pybind11::module_& module);
/// Sea.kinematics and Sea.particle_kinematics (after bindSea).
void bindKinematics(pybind11::module_& module);
/// Sea.directional_spectrum and Sea.to_xarray (after bindSea).
void bindDirectional(pybind11::module_& module);
void bindRecords(pybind11::module_& module);
void bindSession(pybind11::module_& module);
void bindSeries(pybind11::module_& module);

} // namespace seastate::python
