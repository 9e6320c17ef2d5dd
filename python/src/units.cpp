// The project's unit parser (verification/units.hpp) for Python: the same texts as case files
// and the command line ("5 MPa", "600 kHz", "0.5 mm"), always returning SI.
#include <string>
#include <vector>

#include "python/src/bindings.hpp"

namespace grainwave::python {

namespace {

using verification::Dimension;

constexpr Dimension kDimensions[] = {
    Dimension::dimensionless, Dimension::length,       Dimension::pressure,
    Dimension::time,          Dimension::frequency,    Dimension::density,
    Dimension::velocity,      Dimension::stiffness,    Dimension::inverse_length,
    Dimension::inverse_force, Dimension::root_pressure};

// "inverse length" is also "inverse_length" (a Python identifier's spelling).
std::string python_name(Dimension d) {
  std::string name(verification::dimension_name(d));
  for (char& c : name)
    if (c == ' ') c = '_';
  return name;
}

Dimension dimension_named(const std::string& name) {
  std::string names;
  for (Dimension d : kDimensions) {
    if (verification::dimension_name(d) == name || python_name(d) == name) return d;
    names += (names.empty() ? "" : ", ") + python_name(d);
  }
  throw py::value_error("unknown dimension '" + name + "'; allowed: " + names);
}

}  // namespace

void bind_units(py::module_& m) {
  m.def(
      "parse_quantity",
      [](const std::string& text, const std::string& dimension) {
        return verification::parse_quantity(text, dimension_named(dimension));
      },
      py::arg("text"), py::arg("dimension"),
      "A text with units ('5 MPa') in SI; a bare number is SI already. UnitError if the unit is "
      "not one of the dimension's.");
  m.def(
      "format_quantity",
      [](double si, const std::string& dimension) {
        return verification::format_quantity(si, dimension_named(dimension));
      },
      py::arg("si"), py::arg("dimension"), "An SI value in the unit that gives 1 to 999.");
  m.def(
      "unit_symbols",
      [](const std::string& dimension) {
        return verification::unit_symbols(dimension_named(dimension));
      },
      py::arg("dimension"), "The unit symbols accepted for a dimension, comma-separated.");
  m.def(
      "si_unit",
      [](const std::string& dimension) {
        return verification::si_unit(dimension_named(dimension));
      },
      py::arg("dimension"));
  m.def("dimensions", [] {
    std::vector<std::string> names;
    for (Dimension d : kDimensions) names.emplace_back(verification::dimension_name(d));
    return names;
  });
}

}  // namespace grainwave::python
