#pragma once
// A contact law's parameter table: one row per parameter with its SI unit, provenance tag,
// meaning and allowed range. Case files read a law's parameters through it
// (verification/law_parameters.hpp) and `grainwave params` prints it, so a parameter is
// declared once. Every law has one: LinearLaw, HertzMindlinLaw, LiFjaerLaw::parameters().
#include <cstdint>
#include <limits>
#include <span>

namespace grainwave::dem {

// Contact stiffnesses and moduli above 10 TPa (eight times diamond's modulus) are no grain's.
inline constexpr double kMaxContactStiffness = 1e13;

// One row of a law's parameter table. `Params` is the law's parameter struct.
template <class Params>
struct ParameterInfo {
  enum class Kind : std::uint8_t { real, flag, choice };
  const char* name;
  const char* unit;  // SI unit of a real ("-" if dimensionless); "" for flags and choices
  // "P" stated in the paper, "I" inferred (docs/theory.md), "S" a standard law's parameter
  const char* tag;
  const char* meaning;
  Kind kind;
  double Params::*real;                  // kind == real
  bool Params::*flag;                    // kind == flag
  std::span<const char* const> choices;  // kind == choice: value names, index = enum value
  int (*get_choice)(const Params&);      // kind == choice
  void (*set_choice)(Params&, int);      // kind == choice
  // The range of a real; open ends exclude the bound.
  double lo = 0.0;
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
};

// A real row of a standard law (tag "S") with its range.
template <class Params>
constexpr ParameterInfo<Params> real_parameter(const char* name, const char* unit,
                                               double Params::*member, const char* meaning,
                                               double lo, double hi, bool lo_open = false,
                                               bool hi_open = false) {
  return {name,   unit,    "S",     meaning, ParameterInfo<Params>::Kind::real,
          member, nullptr, {},      nullptr, nullptr,
          lo,     hi,      lo_open, hi_open};
}

}  // namespace grainwave::dem
