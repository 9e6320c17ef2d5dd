// Quantities with units, as used in case files, suites and command-line options.
#include <gtest/gtest.h>

#include "verification/units.hpp"

using grainwave::verification::Dimension;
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
  EXPECT_THROW(parse_quantity("2 MPa", Dimension::stiffness), UnitError);
  EXPECT_DOUBLE_EQ(parse_quantity("3310 kg/m3", Dimension::density), 3310.0);
  EXPECT_DOUBLE_EQ(parse_quantity("1e-7 s", Dimension::time), 1e-7);
}

TEST(Units, BareNumberIsSI) {
  EXPECT_DOUBLE_EQ(parse_quantity("1.5e6", Dimension::pressure), 1.5e6);
  EXPECT_DOUBLE_EQ(parse_quantity("0.39", Dimension::dimensionless), 0.39);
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
  for (const char* text : {"1e308 GPa", "-1e308 GPa", "1e400 Pa", "1e400"}) {
    try {
      parse_quantity(text, Dimension::pressure);
      ADD_FAILURE() << text << ": expected UnitError";
    } catch (const UnitError& e) {
      EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
    }
  }
  EXPECT_DOUBLE_EQ(parse_quantity("1e300 Pa", Dimension::pressure), 1e300);
}
