// Quantities with units, as used in case files, suites and command-line options.
#include <gtest/gtest.h>

#include <utility>

#include "verification/units.hpp"

using grainwave::verification::Dimension;
using grainwave::verification::dimension_name;
using grainwave::verification::parse_quantity;
using grainwave::verification::UnitError;

TEST(Units, ParsesPrefixedUnitsToSI) {
  EXPECT_DOUBLE_EQ(parse_quantity("20 MPa", Dimension::pressure), 20e6);
  EXPECT_DOUBLE_EQ(parse_quantity("45 GPa", Dimension::pressure), 45e9);
  EXPECT_DOUBLE_EQ(parse_quantity("20 mm", Dimension::length), 0.02);
  EXPECT_DOUBLE_EQ(parse_quantity("0.5mm", Dimension::length), 0.5e-3);
  EXPECT_DOUBLE_EQ(parse_quantity(" 600 kHz ", Dimension::frequency), 6e5);
  EXPECT_DOUBLE_EQ(parse_quantity("2.5 km/s", Dimension::velocity), 2500.0);
  EXPECT_DOUBLE_EQ(parse_quantity("2 MN/m", Dimension::stiffness), 2e6);
  EXPECT_DOUBLE_EQ(parse_quantity("3 N/mm", Dimension::stiffness), 3e3);
  EXPECT_DOUBLE_EQ(parse_quantity("0.1 GN/m", Dimension::stiffness), 1e8);
  EXPECT_THROW(parse_quantity("2 MPa", Dimension::stiffness), UnitError);
  EXPECT_DOUBLE_EQ(parse_quantity("3310 kg/m3", Dimension::density), 3310.0);
  EXPECT_DOUBLE_EQ(parse_quantity("1e-7 s", Dimension::time), 1e-7);
}

// A bare "5" once confined a specimen at 5 Pa (issue 24): a dimensional quantity needs its unit,
// and the refusal names the dimension and an example; 0 reads the same in every unit.
TEST(Units, BareDimensionalNumberIsRefusedWithAnExample) {
  const std::pair<Dimension, const char*> cases[] = {
      {Dimension::pressure, "'5' needs a unit, e.g. '5 MPa'"},
      {Dimension::length, "'5' needs a unit, e.g. '5 mm'"},
      {Dimension::time, "'5' needs a unit, e.g. '5 us'"},
      {Dimension::frequency, "'5' needs a unit, e.g. '5 kHz'"},
      {Dimension::inverse_length, "'5' needs a unit, e.g. '5 1/m'"},
      {Dimension::inverse_force, "'5' needs a unit, e.g. '5 1/N'"},
      {Dimension::root_pressure, "'5' needs a unit, e.g. '5 sqrt(MPa)'"},
      {Dimension::stiffness, "'5' needs a unit, e.g. '5 N/m'"}};
  for (const auto& [d, message] : cases) {
    try {
      parse_quantity("5", d);
      ADD_FAILURE() << dimension_name(d) << ": accepted a bare 5";
    } catch (const UnitError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  EXPECT_DOUBLE_EQ(parse_quantity("0", Dimension::pressure), 0.0);
  EXPECT_DOUBLE_EQ(parse_quantity("0.39", Dimension::dimensionless), 0.39);
}

TEST(Units, LaboratoryUnitsAndPercentages) {
  EXPECT_DOUBLE_EQ(parse_quantity("1000 psi", Dimension::pressure), 6894757.293168361);
  EXPECT_DOUBLE_EQ(parse_quantity("1 ksi", Dimension::pressure), 6894757.293168361);
  EXPECT_DOUBLE_EQ(parse_quantity("50 bar", Dimension::pressure), 5e6);
  EXPECT_DOUBLE_EQ(parse_quantity("400 um", Dimension::length), 4e-4);
  EXPECT_DOUBLE_EQ(parse_quantity("400 \u00b5m", Dimension::length), 4e-4);  // micro sign
  EXPECT_DOUBLE_EQ(parse_quantity("400 \u03bcm", Dimension::length), 4e-4);  // Greek mu
  EXPECT_DOUBLE_EQ(parse_quantity("2 \u00b5s", Dimension::time), 2e-6);
  EXPECT_DOUBLE_EQ(parse_quantity("1.5 %", Dimension::dimensionless), 0.015);
  EXPECT_DOUBLE_EQ(parse_quantity("1.5%", Dimension::dimensionless), 0.015);
  EXPECT_DOUBLE_EQ(parse_quantity("3 \u2030", Dimension::dimensionless), 0.003);
  EXPECT_DOUBLE_EQ(parse_quantity("150 1/mm", Dimension::inverse_length), 1.5e5);
  EXPECT_DOUBLE_EQ(parse_quantity("0.15 1/N", Dimension::inverse_force), 0.15);
  EXPECT_DOUBLE_EQ(parse_quantity("350 sqrt(MPa)", Dimension::root_pressure), 3.5e5);
  EXPECT_THROW(parse_quantity("5 %", Dimension::pressure), UnitError);
  // Written values keep to the plain symbols: no psi, bar or percent in a default.
  EXPECT_EQ(grainwave::verification::format_quantity(5e6, Dimension::pressure), "5 MPa");
  EXPECT_EQ(grainwave::verification::format_quantity(1.5e5, Dimension::inverse_length), "150 1/mm");
  EXPECT_EQ(grainwave::verification::format_quantity(0.015, Dimension::dimensionless), "0.015");
}

TEST(Units, DimensionOfAParameterTablesUnit) {
  using grainwave::verification::dimension_of_si_unit;
  EXPECT_EQ(dimension_of_si_unit("Pa"), Dimension::pressure);
  EXPECT_EQ(dimension_of_si_unit("1/m"), Dimension::inverse_length);
  EXPECT_EQ(dimension_of_si_unit("1/N"), Dimension::inverse_force);
  EXPECT_EQ(dimension_of_si_unit("-"), Dimension::dimensionless);
  EXPECT_THROW(dimension_of_si_unit("furlong"), UnitError);
}

TEST(Units, RejectsWrongUnitAndNamesAllowedOnes) {
  try {
    parse_quantity("20 mm", Dimension::pressure);
    FAIL() << "expected UnitError";
  } catch (const UnitError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("mm"), std::string::npos) << m;
    EXPECT_NE(m.find("MPa"), std::string::npos) << m;
  }
  EXPECT_THROW(parse_quantity("MPa", Dimension::pressure), UnitError);
  EXPECT_THROW(parse_quantity("", Dimension::length), UnitError);
  EXPECT_THROW(parse_quantity("nan MPa", Dimension::pressure), UnitError);
  EXPECT_THROW(parse_quantity("0.3 x", Dimension::dimensionless), UnitError);
}

// A value that overflows, as written or once in SI units, is refused as out of range, never
// passed on as ±inf (issue 25: `emt --pressure "1e308 GPa"` printed inf and exited 0).
TEST(Units, OverflowIsRefusedAsOutOfRange) {
  for (const char* text : {"1e308 GPa", "-1e308 GPa", "1e400 Pa", "1e400 MPa"}) {
    try {
      parse_quantity(text, Dimension::pressure);
      ADD_FAILURE() << text << ": expected UnitError";
    } catch (const UnitError& e) {
      EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
    }
  }
  EXPECT_DOUBLE_EQ(parse_quantity("1e300 Pa", Dimension::pressure), 1e300);
}
