#pragma once
// Contact-law registry: name → law, chosen once per run, dispatched at compile time.
//
// A PairLaw / WallLaw value is a std::variant of LawChoice<Law>; the engine visits it once per
// step (outside the contact loop) and runs a kernel instantiated for that law, so there is no
// virtual or indirect call per contact. Optional hooks of a law (dem/contact/contact_law.hpp) are
// detected here with requires-expressions.
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "dem/contact/contact_law.hpp"
#include "dem/laws/hertz_mindlin_law.hpp"
#include "dem/laws/li_fjaer_law.hpp"
#include "dem/laws/linear_law.hpp"

namespace grainwave::dem {

// One law with its parameters.
template <class L>
struct LawChoice {
  using Law = L;
  typename L::Params params{};
};

// Laws usable between two particles.
using PairLaw =
    std::variant<LawChoice<LinearLaw>, LawChoice<HertzMindlinLaw>, LawChoice<LiFjaerLaw>>;
// Laws usable between a particle and a wall (radius_j = +∞).
using WallLaw = std::variant<LawChoice<LinearLaw>, LawChoice<HertzMindlinLaw>>;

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

// --- names ------------------------------------------------------------------------------------
template <class Variant>
std::vector<std::string> law_names() {
  std::vector<std::string> names;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (names.emplace_back(std::variant_alternative_t<I, Variant>::Law::kName), ...);
  }
  (std::make_index_sequence<std::variant_size_v<Variant>>{});
  return names;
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
