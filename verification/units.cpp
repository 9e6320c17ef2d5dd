#include "verification/units.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <utility>

namespace grainwave::verification {
namespace {

struct Unit {
  std::string_view symbol;
  double to_si;
  bool written = true;  // false: read, but never chosen to write a value in
};

// Symbols are case-sensitive (mm vs Mm, ms vs Ms would be ambiguous otherwise). The first of
// each list is the SI unit. Micro is accepted as "u", the micro sign and the Greek mu.
constexpr std::array kLength{Unit{"m", 1.0},
                             Unit{"cm", 1e-2},
                             Unit{"mm", 1e-3},
                             Unit{"um", 1e-6},
                             Unit{"\u00b5m", 1e-6, false},
                             Unit{"\u03bcm", 1e-6, false},
                             Unit{"nm", 1e-9, false}};
// psi: lbf/in² = 0.45359237 kg × 9.80665 m/s² / (0.0254 m)².
constexpr double kPsi = 6894.757293168361;
constexpr std::array kPressure{Unit{"Pa", 1.0},
                               Unit{"kPa", 1e3},
                               Unit{"MPa", 1e6},
                               Unit{"GPa", 1e9},
                               Unit{"bar", 1e5, false},
                               Unit{"psi", kPsi, false},
                               Unit{"ksi", 1e3 * kPsi, false}};
constexpr std::array kTime{Unit{"s", 1.0},
                           Unit{"ms", 1e-3},
                           Unit{"us", 1e-6},
                           Unit{"\u00b5s", 1e-6, false},
                           Unit{"\u03bcs", 1e-6, false},
                           Unit{"ns", 1e-9},
                           Unit{"min", 60.0, false},
                           Unit{"h", 3600.0, false}};
constexpr std::array kFrequency{Unit{"Hz", 1.0}, Unit{"kHz", 1e3}, Unit{"MHz", 1e6}};
constexpr std::array kDensity{Unit{"kg/m3", 1.0}, Unit{"kg/m^3", 1.0, false}, Unit{"g/cm3", 1e3},
                              Unit{"g/cm^3", 1e3, false}};
constexpr std::array kVelocity{Unit{"m/s", 1.0}, Unit{"km/s", 1e3}, Unit{"mm/s", 1e-3}};
constexpr std::array kStiffness{Unit{"N/m", 1.0}, Unit{"kN/m", 1e3}, Unit{"MN/m", 1e6},
                                Unit{"GN/m", 1e9}, Unit{"N/mm", 1e3, false}};
constexpr std::array kInverseLength{Unit{"1/m", 1.0}, Unit{"1/mm", 1e3}, Unit{"1/um", 1e6, false}};
constexpr std::array kInverseForce{Unit{"1/N", 1.0}, Unit{"1/kN", 1e-3, false},
                                   Unit{"1/MN", 1e-6, false}};
constexpr std::array kRootPressure{Unit{"sqrt(Pa)", 1.0}, Unit{"sqrt(MPa)", 1e3},
                                   Unit{"Pa^0.5", 1.0, false}, Unit{"MPa^0.5", 1e3, false}};
constexpr std::array kDimensionless{Unit{"", 1.0}, Unit{"%", 1e-2, false},
                                    Unit{"\u2030", 1e-3, false}};

// The unit a refusal of a bare number suggests: the one a laboratory would write.
std::string_view example_unit(Dimension d) {
  switch (d) {
    case Dimension::length:
      return "mm";
    case Dimension::pressure:
      return "MPa";
    case Dimension::time:
      return "us";
    case Dimension::frequency:
      return "kHz";
    case Dimension::density:
      return "kg/m3";
    case Dimension::velocity:
      return "m/s";
    case Dimension::stiffness:
      return "N/m";
    case Dimension::inverse_length:
      return "1/m";
    case Dimension::inverse_force:
      return "1/N";
    case Dimension::root_pressure:
      return "sqrt(MPa)";
    case Dimension::dimensionless:
      return "";
  }
  return "";
}

template <std::size_t N>
std::pair<const Unit*, std::size_t> as_span(const std::array<Unit, N>& units) {
  return {units.data(), N};
}

std::pair<const Unit*, std::size_t> units_of(Dimension d) {
  switch (d) {
    case Dimension::length:
      return as_span(kLength);
    case Dimension::pressure:
      return as_span(kPressure);
    case Dimension::time:
      return as_span(kTime);
    case Dimension::frequency:
      return as_span(kFrequency);
    case Dimension::density:
      return as_span(kDensity);
    case Dimension::velocity:
      return as_span(kVelocity);
    case Dimension::stiffness:
      return as_span(kStiffness);
    case Dimension::inverse_length:
      return as_span(kInverseLength);
    case Dimension::inverse_force:
      return as_span(kInverseForce);
    case Dimension::root_pressure:
      return as_span(kRootPressure);
    case Dimension::dimensionless:
      return as_span(kDimensionless);
  }
  return as_span(kDimensionless);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string_view dimension_name(Dimension d) {
  switch (d) {
    case Dimension::length:
      return "length";
    case Dimension::pressure:
      return "pressure";
    case Dimension::time:
      return "time";
    case Dimension::frequency:
      return "frequency";
    case Dimension::density:
      return "density";
    case Dimension::velocity:
      return "velocity";
    case Dimension::stiffness:
      return "stiffness";
    case Dimension::inverse_length:
      return "inverse length";
    case Dimension::inverse_force:
      return "inverse force";
    case Dimension::root_pressure:
      return "square root of pressure";
    case Dimension::dimensionless:
      return "dimensionless";
  }
  return "dimensionless";
}

std::string unit_symbols(Dimension d) {
  if (d == Dimension::dimensionless) return "";
  auto [units, n] = units_of(d);
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    if (i) s += ", ";
    s += units[i].symbol;
  }
  return s;
}

std::string allowed_units(Dimension d) {
  if (d == Dimension::dimensionless) return "a plain number, or one with % or \u2030";
  return unit_symbols(d);
}

Dimension dimension_of_si_unit(std::string_view si_symbol) {
  if (si_symbol.empty() || si_symbol == "-") return Dimension::dimensionless;
  for (Dimension d :
       {Dimension::length, Dimension::pressure, Dimension::time, Dimension::frequency,
        Dimension::density, Dimension::velocity, Dimension::stiffness, Dimension::inverse_length,
        Dimension::inverse_force, Dimension::root_pressure}) {
    if (units_of(d).first[0].symbol == si_symbol) return d;
  }
  throw UnitError("no dimension has the SI unit '" + std::string(si_symbol) + "'");
}

std::string format_quantity(double si, Dimension d) {
  // The unit in which the number reads best: from 1 to below 1000, else as close to it as can be.
  auto awkwardness = [](double x) {
    const double l = std::log10(x);
    return l < 0.0 ? -l : l < 3.0 ? 0.0 : l - 2.0;
  };
  auto [units, n] = units_of(d);
  const Unit* best = units;  // SI
  for (std::size_t i = 1; si != 0.0 && i < n; ++i)
    if (units[i].written &&
        awkwardness(std::abs(si) / units[i].to_si) < awkwardness(std::abs(si) / best->to_si))
      best = units + i;
  std::array<char, 64> text{};
  std::snprintf(text.data(), text.size(), "%.6g", si / best->to_si);
  return best->symbol.empty() ? std::string(text.data())
                              : std::string(text.data()) + " " + std::string(best->symbol);
}

std::string si_unit(Dimension d) {
  return std::string(units_of(d).first[0].symbol);
}

double parse_quantity(std::string_view text, Dimension d) {
  const std::string_view t = trim(text);
  double value = 0.0;
  const char* begin = t.data();
  const char* end = t.data() + t.size();
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) {
    throw UnitError("'" + std::string(text) + "' is out of range (beyond ±1.8e308)");
  }
  if (ec != std::errc() || ptr == begin) {
    throw UnitError("'" + std::string(text) + "' is not a number with a " +
                    std::string(dimension_name(d)) + " unit; allowed: " + allowed_units(d));
  }
  if (!std::isfinite(value)) {
    throw UnitError("'" + std::string(text) + "' is not a finite number");
  }
  const std::string_view symbol = trim(std::string_view(ptr, static_cast<std::size_t>(end - ptr)));
  if (symbol.empty() && d != Dimension::dimensionless && value != 0.0) {
    throw UnitError("'" + std::string(text) + "' needs a unit, e.g. '" + std::string(t) + " " +
                    std::string(example_unit(d)) + "' (" + std::string(dimension_name(d)) + ": " +
                    allowed_units(d) + ")");
  }
  if (symbol.empty()) return value;
  auto [units, n] = units_of(d);
  for (std::size_t i = 0; i < n; ++i) {
    if (units[i].symbol != symbol) continue;
    const double si = value * units[i].to_si;
    if (!std::isfinite(si))
      throw UnitError("'" + std::string(text) + "' is out of range: in SI units it overflows");
    return si;
  }
  throw UnitError("unknown " + std::string(dimension_name(d)) + " unit '" + std::string(symbol) +
                  "' in '" + std::string(text) + "'; allowed: " + allowed_units(d));
}

}  // namespace grainwave::verification
