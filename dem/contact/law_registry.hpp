#pragma once
// Contact-law registry: name → law, chosen once per run, dispatched at compile time.
//
// The laws are those of the law table (dem/laws/laws.cmake; the build writes it out as
// dem/law_table.hpp in build/<preset>/generated/include). A PairLaw / WallLaw value is a
// std::variant of LawChoice<Law>; the engine visits it once per step (outside the contact loop) and
// runs a kernel instantiated for that law, so there is no virtual or indirect call per contact.
// Optional hooks of a law (dem/contact/contact_law.hpp) are detected here with
// requires-expressions.
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "dem/contact/contact_law.hpp"
#include "dem/law_table.hpp"

namespace grainwave::dem {

// One law with its parameters.
template <class L>
struct LawChoice {
  using Law = L;
  typename L::Params params{};
};

template <class... Laws>
using LawVariantOf = std::variant<LawChoice<Laws>...>;
// Laws usable between two particles (PAIRS in the table), in table order.
using PairLaw = LawVariantOf<GRAINWAVE_PAIR_LAW_TYPES>;
// Laws usable between a particle and a wall (WALLS; radius_j = +∞).
using WallLaw = LawVariantOf<GRAINWAVE_WALL_LAW_TYPES>;

// --- optional hooks ---------------------------------------------------------------------------
template <class L>
concept LawWithBond = requires(typename L::History& h, const ContactKinematics& k) {
  L::bond(h, k);
};
template <class L>
concept LawWithElasticEnergy = requires(const ContactKinematics& k, const typename L::Params& p,
                                        const typename L::History& h) {
  { L::elastic_energy(k, p, h) } -> std::convertible_to<double>;
};
template <class L>
concept LawWithSwapSides = requires(typename L::History& h) {
  L::swap_sides(h);
};

// Optional `static Prepared prepare(const Params&)` plus `compute(kin, const Prepared&, History&)`:
// run constants derived once per step instead of once per contact.
template <class L>
concept LawWithPrepare = requires(const typename L::Params& p) {
  L::prepare(p);
};
template <class L>
auto prepared_params(const typename L::Params& p) {
  if constexpr (LawWithPrepare<L>)
    return L::prepare(p);
  else
    return p;
}

// Optional `static void freeze_plasticity(Prepared&)`: the law's plastic increments off, for the
// steps run with Controls::freeze_plasticity (elastic wave probes; the Model stays as it is).
template <class L>
concept LawWithPlasticityFreeze = LawWithPrepare<L> && requires(typename L::Prepared& p) {
  L::freeze_plasticity(p);
};
// The constants a step runs with: the law's prepared Params, frozen where the control says so.
template <class L>
auto prepared_for_step(const typename L::Params& p, bool freeze_plasticity) {
  auto prepared = prepared_params<L>(p);
  if constexpr (LawWithPlasticityFreeze<L>) {
    if (freeze_plasticity) L::freeze_plasticity(prepared);
  }
  return prepared;
}

template <class L>
constexpr bool law_uses_moment() {
  if constexpr (requires { L::kUsesMoment; })
    return L::kUsesMoment;
  else
    return true;
}

// The engine exchanged the roles of i and j of a stored contact.
template <class L>
void swap_history_sides(typename L::History& h) {
  if constexpr (LawWithSwapSides<L>) {
    L::swap_sides(h);
  } else {
    h.shear_force = -h.shear_force;
    if constexpr (law_uses_moment<L>()) h.moment = -h.moment;
  }
}

// --- the laws of a variant, and their names ----------------------------------------------------
// f.template operator()<L>() for each law L of Variant, in table order.
template <class Variant, class F>
void for_each_law(F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (f.template operator()<typename std::variant_alternative_t<I, Variant>::Law>(), ...);
  }
  (std::make_index_sequence<std::variant_size_v<Variant>>{});
}

// The names of the laws L of Variant for which keep.template operator()<L>() is true (all by
// default), for choices and the allowed-name messages.
template <class Variant, class Keep>
std::vector<std::string> law_names(Keep keep) {
  std::vector<std::string> names;
  for_each_law<Variant>([&]<class L>() {
    if (keep.template operator()<L>()) names.emplace_back(L::kName);
  });
  return names;
}
template <class Variant>
std::vector<std::string> law_names() {
  return law_names<Variant>([]<class>() { return true; });
}

// The law registered under `name`, with default parameters; std::invalid_argument naming the
// allowed names otherwise.
template <class Variant>
Variant law_by_name(std::string_view name) {
  Variant result;
  bool found = false;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((!found && name == std::variant_alternative_t<I, Variant>::Law::kName
          ? (result = std::variant_alternative_t<I, Variant>{}, found = true)
          : false),
     ...);
  }
  (std::make_index_sequence<std::variant_size_v<Variant>>{});
  if (!found) {
    std::string allowed;
    for (const auto& n : law_names<Variant>()) allowed += (allowed.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown contact law '" + std::string(name) +
                                "'; allowed: " + allowed);
  }
  return result;
}

template <class Variant>
std::string_view law_name(const Variant& law) {
  return std::visit(
      [](const auto& c) { return std::string_view(std::decay_t<decltype(c)>::Law::kName); }, law);
}

}  // namespace grainwave::dem
