// Quantities and arrays between Python and the libraries (python/src/bindings.hpp).
#include <algorithm>
#include <string>
#include <vector>

#include "python/src/bindings.hpp"

namespace grainwave::python {

double si_quantity(const py::handle& value, verification::Dimension dimension,
                   const std::string& what) {
  if (py::isinstance<py::str>(value)) {
    try {
      return verification::parse_quantity(value.cast<std::string>(), dimension);
    } catch (const verification::UnitError& e) {
      throw verification::UnitError(what + ": " + e.what());
    }
  }
  // A bool is a Python int, but never a quantity.
  if (!py::isinstance<py::bool_>(value)) {
    try {
      return value.cast<double>();
    } catch (const py::cast_error&) {
      // not a number either: the error below says what is expected
    }
  }
  throw py::value_error(what + ": expected a number (SI) or a text with units, got " +
                        py::repr(value).cast<std::string>());
}

std::vector<double> si_quantities(const py::handle& values, verification::Dimension dimension,
                                  const std::string& what) {
  if (py::isinstance<py::str>(values) || !py::isinstance<py::iterable>(values))
    return {si_quantity(values, dimension, what)};
  std::vector<double> out;
  for (const py::handle item : values) out.push_back(si_quantity(item, dimension, what));
  return out;
}

py::array_t<double> to_array(std::span<const double> values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

std::vector<double> from_array(const py::handle& values, const std::string& what) {
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
  if (!array) throw py::value_error(what + ": expected an array of numbers");
  if (array.ndim() != 1)
    throw py::value_error(what + ": expected a one-dimensional array, got " +
                          std::to_string(array.ndim()) + " dimensions");
  return {array.data(), array.data() + array.size()};
}

}  // namespace grainwave::python
