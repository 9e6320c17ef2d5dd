// The Hertz–Mindlin law's parameter table: the keys a case file's `law:` / `wall_law:` section
// takes and what `grainwave params` prints.
#include "dem/laws/hertz_mindlin_law.hpp"

#include <limits>

namespace grainwave::dem {
namespace {

using Hertz = HertzMindlinLaw::Params;
const ParameterInfo<Hertz> kHertzMindlin[] = {
    // From a soft rubber (1 MPa) to eight times diamond (10 TPa).
    real_parameter("youngs_modulus", "Pa", &Hertz::youngs_modulus,
                   "Young's modulus E of the grains (and walls)", 1e6, kMaxContactStiffness),
    real_parameter("poisson_ratio", "-", &Hertz::poisson_ratio, "Poisson ratio nu of the grains",
                   -1.0, 0.5, true, true),
    real_parameter("friction_coefficient", "-", &Hertz::friction_coefficient,
                   "Coulomb friction coefficient mu", 0.0, std::numeric_limits<double>::infinity()),
    real_parameter("restitution", "-", &Hertz::restitution,
                   "coefficient of restitution e of a head-on impact (1: undamped)", 0.0, 1.0,
                   true),
};

}  // namespace

std::span<const ParameterInfo<Hertz>> HertzMindlinLaw::parameters() {
  return kHertzMindlin;
}

}  // namespace grainwave::dem
