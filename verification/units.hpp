#pragma once
// Physical quantities given as text with units ("20 MPa", "0.5 mm", "600 kHz"), parsed once into
// SI. A dimensional quantity needs its unit: a bare number is refused (a bare "5" read as 5 Pa
// once confined a specimen at 5 Pa), except 0, which reads the same in every unit.
// Dimensionless ones stay bare and also take "%" and "‰". Used by case files, suites and the
// command line.
#include <stdexcept>
#include <string>
#include <string_view>

namespace grainwave::verification {

// stiffness: a contact's force per overlap (N/m), e.g. the linear law's k_n.
// inverse_length (1/m): the Li–Fjær a_k; inverse_force (1/N): its p_c; root_pressure (√Pa):
// the D of Fjær's term (b).
enum class Dimension {
  dimensionless,
  length,
  pressure,
  time,
  frequency,
  density,
  velocity,
  stiffness,
  inverse_length,
  inverse_force,
  root_pressure
};

// Thrown for text that is not a number with an allowed unit; what() lists the allowed units.
class UnitError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Parses `text` as a quantity of the given dimension and returns it in SI units.
double parse_quantity(std::string_view text, Dimension dimension);

// The unit symbols accepted for a dimension, e.g. "Pa, kPa, MPa, GPa" (for messages and help).
std::string allowed_units(Dimension dimension);
// The same symbols alone ("Pa, kPa, MPa, GPa"); "" for dimensionless.
std::string unit_symbols(Dimension dimension);
// The SI unit's symbol ("Pa", "kg/m3"); "" for dimensionless.
std::string si_unit(Dimension dimension);
// A value in SI written in the unit of its dimension that gives it 1 to 999, to six digits:
// 4e-4 m -> "400 um", 1e8 Pa -> "100 MPa", 6e5 Hz -> "600 kHz", 0 Pa -> "0 Pa".
std::string format_quantity(double si, Dimension dimension);

std::string_view dimension_name(Dimension dimension);

// The dimension whose SI unit is `si_symbol` ("Pa", "1/m", "-" or "" for dimensionless), for
// parameter tables that state their unit as text; UnitError for a symbol no dimension has.
Dimension dimension_of_si_unit(std::string_view si_symbol);

}  // namespace grainwave::verification
