#pragma once
// The measurements of the pack-scaling case kind (verification/pack_scaling_case.cpp), apart
// from the run, for tests.
#include <filesystem>
#include <string>

#include "analytic/effective_medium.hpp"
#include "results/results_folder.hpp"
#include "verification/suite.hpp"

namespace grainwave::verification {

// From a stages.csv of a probed hydrostatic pack: DEM (waves, and the relaxed tangent: keys
// vp_elastic_exponent, ...) and EMT-with-Z(σ) exponents, K_dyn / K_affine, G_affine / G_dyn and
// the wave_modulus_bounds below; writes the per-stage table to `csv`.
// (V_g / V)² of the lowest S mode of a specimen whose walls, W apart, hold the displacement along
// the polarization (the stiff plates): 1 − (V / 2fW)², 0 below the guide's cut-off V / 2W.
double s_guide_factor(double shear_velocity, double frequency, double width);

Measurements pack_scaling_measurements(const results::StageTable& stages,
                                       const analytic::EmtModel& model,
                                       const analytic::GrainProperties& grain,
                                       const std::filesystem::path& csv);

// The wave moduli ρV² (ρ = (1 − φ_interior) ρ_s: the region of K_affine, G_affine, M_elastic,
// G_elastic) of every stage with an admissible pick against the affine upper bounds
// M_affine = K_affine + 4/3 G_affine, G_affine and the relaxed tangent M_elastic, G_elastic:
// p_/s_modulus_over_affine_max (and _front_max, the path from the transmitter's front face),
// _over_elastic_min/max and _over_dispersed_elastic_min (over (1 − (f/f_c)²) × the relaxed, and
// for S also × s_guide_factor; s_guide_factor_min reports the smallest).
void wave_modulus_bounds(const results::StageTable& stages, double grain_density,
                         Measurements& measurements);

// The numbers behind a check of `quantity` (both exponents and the lab value 1/4, the ratio
// ranges), appended to the check's sentence.
std::string pack_scaling_note(const std::string& quantity, const Measurements& measurements);

}  // namespace grainwave::verification
