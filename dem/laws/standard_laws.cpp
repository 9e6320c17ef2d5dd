// The parameter tables of the two standard laws (linear, Hertz–Mindlin): the keys a case file's
// `law:` / `wall_law:` section takes and what `grainwave params` prints.
#include "dem/laws/hertz_mindlin_law.hpp"
#include "dem/laws/linear_law.hpp"

namespace grainwave::dem {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Contact stiffnesses and moduli above 10 TPa (eight times diamond's modulus) are no grain's.
constexpr double kMaxStiffness = 1e13;

using LinearInfo = ParameterInfo<LinearLaw::Params>;
using Linear = LinearLaw::Params;
const LinearInfo kLinear[] = {
    real_parameter("normal_stiffness", "N/m", &Linear::normal_stiffness,
                   "normal spring stiffness k_n", 0.0, kMaxStiffness, true),
    real_parameter("shear_stiffness", "N/m", &Linear::shear_stiffness,
                   "shear spring stiffness k_s (0: frictionless contacts carry no shear)", 0.0,
                   kMaxStiffness),
    real_parameter("friction_coefficient", "-", &Linear::friction_coefficient,
                   "Coulomb friction coefficient mu", 0.0, kInf),
    real_parameter("restitution", "-", &Linear::restitution,
                   "coefficient of restitution e of a head-on impact (1: undamped)", 0.0, 1.0,
                   true),
};

using HertzInfo = ParameterInfo<HertzMindlinLaw::Params>;
using Hertz = HertzMindlinLaw::Params;
const HertzInfo kHertzMindlin[] = {
    // From a soft rubber (1 MPa) to eight times diamond (10 TPa).
    real_parameter("youngs_modulus", "Pa", &Hertz::youngs_modulus,
                   "Young's modulus E of the grains (and walls)", 1e6, kMaxStiffness),
    real_parameter("poisson_ratio", "-", &Hertz::poisson_ratio, "Poisson ratio nu of the grains",
                   -1.0, 0.5, true, true),
    real_parameter("friction_coefficient", "-", &Hertz::friction_coefficient,
                   "Coulomb friction coefficient mu", 0.0, kInf),
    real_parameter("restitution", "-", &Hertz::restitution,
                   "coefficient of restitution e of a head-on impact (1: undamped)", 0.0, 1.0,
                   true),
};

}  // namespace

std::span<const LinearInfo> LinearLaw::parameters() {
  return kLinear;
}

std::span<const HertzInfo> HertzMindlinLaw::parameters() {
  return kHertzMindlin;
}

}  // namespace grainwave::dem
