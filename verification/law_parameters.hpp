#pragma once
// Case files and suites override contact-law parameters by name, through the law's single
// parameter table (dem::ParameterInfo): the table decides which keys exist, their units and
// their allowed values, so a new parameter needs no parsing code.
//
//   law_parameters:
//     a_k: 2.0e5 1/m      # every parameter with a unit needs it (the table's SI unit or another)
//     s_t: 4 MPa
//     moment_at_failure: keep

#include <algorithm>
#include <span>
#include <string>
#include <vector>

#include "dem/laws/li_fjaer_law.hpp"
#include "verification/config.hpp"

namespace grainwave::verification {

// Reads every key of `section` into `params`; an unknown key, a bad unit or value, or a choice
// outside the table's names is a ConfigError naming file, line and key. Reals must be finite and
// in the table's range, and those in Pa at most 10 TPa.
template <class Params>
void read_law_parameters(const ConfigSection& section,
                         std::span<const dem::ParameterInfo<Params>> table, Params& params) {
  using Kind = typename dem::ParameterInfo<Params>::Kind;
  for (const auto& info : table) {
    // Each key with the current value as its default: absent keys keep it, and the key reference
    // (verification/key_reference.hpp) lists every parameter with it.
    switch (info.kind) {
      case Kind::real: {
        const Dimension d = dimension_of_si_unit(info.unit);
        // Moduli and strengths above 10 TPa (eight times diamond's modulus) are no grain's.
        const double hi = d == Dimension::pressure ? std::min(info.hi, 1e13) : info.hi;
        params.*info.real = section.quantity(info.name, d, params.*info.real,
                                             Bounds{info.lo, hi, info.lo_open, info.hi_open});
        break;
      }
      case Kind::flag:
        params.*info.flag = section.flag(info.name, params.*info.flag);
        break;
      case Kind::choice: {
        const std::vector<std::string> names(info.choices.begin(), info.choices.end());
        const std::string value =
            section.choice(info.name, names, names.at(info.get_choice(params)));
        for (std::size_t i = 0; i < names.size(); ++i) {
          if (names[i] == value) info.set_choice(params, static_cast<int>(i));
        }
        break;
      }
    }
  }
  section.reject_unknown_keys();
}

}  // namespace grainwave::verification
