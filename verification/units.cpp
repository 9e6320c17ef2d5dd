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
};

// Symbols are case-sensitive (mm vs Mm, ms vs Ms would be ambiguous otherwise).
constexpr std::array kLength{Unit{"m", 1.0}, Unit{"cm", 1e-2}, Unit{"mm", 1e-3}, Unit{"um", 1e-6}};
constexpr std::array kPressure{Unit{"Pa", 1.0}, Unit{"kPa", 1e3}, Unit{"MPa", 1e6},
                               Unit{"GPa", 1e9}};
constexpr std::array kTime{Unit{"s", 1.0}, Unit{"ms", 1e-3}, Unit{"us", 1e-6}, Unit{"ns", 1e-9}};
constexpr std::array kFrequency{Unit{"Hz", 1.0}, Unit{"kHz", 1e3}, Unit{"MHz", 1e6}};
constexpr std::array kDensity{Unit{"kg/m3", 1.0}, Unit{"kg/m^3", 1.0}, Unit{"g/cm3", 1e3},
                              Unit{"g/cm^3", 1e3}};
constexpr std::array kVelocity{Unit{"m/s", 1.0}, Unit{"km/s", 1e3}, Unit{"mm/s", 1e-3}};
constexpr std::array kStiffness{Unit{"N/m", 1.0}, Unit{"kN/m", 1e3}, Unit{"MN/m", 1e6},
                                Unit{"N/mm", 1e3}};
constexpr std::array kDimensionless{Unit{"", 1.0}};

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
    case Dimension::dimensionless:
      return "dimensionless";
  }
  return "dimensionless";
}

std::string unit_symbols(Dimension d) {
  auto [units, n] = units_of(d);
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    if (i) s += ", ";
    s += units[i].symbol;
  }
  return s;
}

std::string allowed_units(Dimension d) {
  if (d == Dimension::dimensionless) return "a plain number";
  return unit_symbols(d) + " (a bare number is SI)";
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
    if (awkwardness(std::abs(si) / units[i].to_si) < awkwardness(std::abs(si) / best->to_si))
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
