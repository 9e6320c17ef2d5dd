// The contact pass of the engine for pair law LiFjaerLaw, every wall law (see
// GRAINWAVE_CONTACT_PASS_PAIR_LAW in dem/engine/simulation_kernels.hpp).
#include "dem/contact/contact_pass.hpp"

namespace grainwave::dem {

GRAINWAVE_CONTACT_PASS_PAIR_LAW(, LiFjaerLaw)

}  // namespace grainwave::dem
