#pragma once
// The pieces of the grainwave._core extension (one file per concern in python/src/) and the
// conversions they share: quantities given as text with units or as plain SI numbers, and
// numpy arrays in and out.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>  // in every file: type casters must agree across the module

#include <span>
#include <string>
#include <vector>

#include "verification/units.hpp"

namespace grainwave::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_units(py::module_& m);
void bind_pickers(py::module_& m);
void bind_effective_medium(py::module_& m);
void bind_fjaer(py::module_& m);
void bind_cases(py::module_& m);
void bind_results(py::module_& m);

// `value` in SI: a text with units ("5 MPa", through verification::parse_quantity) or a plain
// number taken as SI. ValueError naming `what` for anything else (a bool, a bad unit).
double si_quantity(const py::handle& value, verification::Dimension dimension,
                   const std::string& what);
// A scalar or a sequence of them (texts or numbers) in SI, one value per element.
std::vector<double> si_quantities(const py::handle& values, verification::Dimension dimension,
                                  const std::string& what);

// A one-dimensional float64 array holding a copy of `values`.
py::array_t<double> to_array(std::span<const double> values);
// A contiguous float64 copy of any one-dimensional array-like; ValueError naming `what` if it
// has more dimensions.
std::vector<double> from_array(const py::handle& values, const std::string& what);

}  // namespace grainwave::python
