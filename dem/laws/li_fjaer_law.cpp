// The parameter table of the Li–Fjær law, generated from GRAINWAVE_LI_FJAER_PARAMETERS.
#include "dem/laws/li_fjaer_law.hpp"

#include <array>
#include <limits>

namespace grainwave::dem {
namespace {

using Params = LiFjaerLaw::Params;
using Info = ParameterInfo<Params>;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Reals are >= 0 (every Li–Fjær parameter is a size, a stiffness or a fraction).
#define GRAINWAVE_ROW_REAL(member, unit, value, tag, doc)                                           \
  Info{                                                                                             \
      #member, unit, tag,   doc,  Info::Kind::real, &Params::member, nullptr, {}, nullptr, nullptr, \
      0.0,     kInf, false, false},
#define GRAINWAVE_ROW_FLAG(member, value, tag, doc)                                                 \
  Info{                                                                                             \
      #member, "",   tag,   doc,  Info::Kind::flag, nullptr, &Params::member, {}, nullptr, nullptr, \
      0.0,     kInf, false, false},
#define GRAINWAVE_ROW_CHOICE(member, type, value, tag, doc)               \
  Info{#member,                                                           \
       "",                                                                \
       tag,                                                               \
       doc,                                                               \
       Info::Kind::choice,                                                \
       nullptr,                                                           \
       nullptr,                                                           \
       kChoiceNames<type>,                                                \
       [](const Params& p) { return static_cast<int>(p.member); },        \
       [](Params& p, int index) { p.member = static_cast<type>(index); }, \
       0.0,                                                               \
       kInf,                                                              \
       false,                                                             \
       false},

const Info kParameters[] = {
    GRAINWAVE_LI_FJAER_PARAMETERS(GRAINWAVE_ROW_REAL, GRAINWAVE_ROW_FLAG, GRAINWAVE_ROW_CHOICE)};

#undef GRAINWAVE_ROW_REAL
#undef GRAINWAVE_ROW_FLAG
#undef GRAINWAVE_ROW_CHOICE

}  // namespace

std::span<const ParameterInfo<LiFjaerLaw::Params>> LiFjaerLaw::parameters() {
  return kParameters;
}

}  // namespace grainwave::dem
