#pragma once
// The measurements of the pack-scaling case kind (verification/pack_scaling_case.cpp), apart
// from the run, for tests.
#include <filesystem>
#include <string>

#include "analytic/effective_medium.hpp"
#include "verification/results.hpp"
#include "verification/suite.hpp"

namespace grainwave::verification {

// From a stages.csv of a probed hydrostatic pack: DEM and EMT-with-Z(σ) exponents, K_dyn /
// K_affine and G_affine / G_dyn; writes the per-stage table to `csv`.
Measurements pack_scaling_measurements(const StageTable& stages, const analytic::EmtModel& model,
                                       const analytic::GrainProperties& grain,
                                       const std::filesystem::path& csv);

// The numbers behind a check of `quantity` (both exponents and the lab value 1/4, the ratio
// ranges), appended to the check's sentence.
std::string pack_scaling_note(const std::string& quantity, const Measurements& measurements);

}  // namespace grainwave::verification
