#pragma once
// The paper's observations that no earlier quantity of a stress-path case covered (issue 20),
// measured on its stages.csv and summary.json (NaN where the path or the probes do not give
// them). Strains are the total axial strain ε_z (counted from the start of the path) unless
// named "segment"; "onset" is the first stage of the last segment where the bonds broken in it
// pass 1 % of the specimen's bonds (crack_onset_axial_strain_total).
//   k_ratio_trend                 K_static/K_dynamic at the last stage with both over the same at
//                                 the first (> 1: ¶68's rising ratio; < 1: ¶80's falling one)
//   k_gap_growth                  (K_dyn − K_stat) at the last stage with both over the first (¶67)
//   plastic_at_first_stage        ε_c,pz (eq 16) at the first stage over its value at the end of
//                                 the first segment (> 0: contacts yield from the start, ¶81)
//   e_static_drop_strain          the first stage after E_static's maximum with E_static at most
//                                 half of it (¶71's "dramatic change")
//   nu_static_rise_strain         the knee of ν_static's rise in the last segment up to the peak:
//                                 the stage farthest below the chord from its first value to its
//                                 largest (¶72's "onset of the rapid change")
//   e_static_drop_after_onset, nu_static_rise_after_onset  those strains minus the onset (¶73)
//   nu_static_rise                largest ν_static of the last segment up to the peak minus its
//                                 first (¶74)
//   nu_static_over_dynamic_max    largest ν_static/ν_dynamic over the admissible probed stages of
//                                 the last segment from the onset on (¶72: "much larger")
//   coordination_change_after_onset  coordination at the last stage minus at the onset
//   plastic_growth_after_onset    ε_c,pz at the last stage over at the onset
//   nu_uniaxial_after_over_before_onset  mean ν_static (eq 21) over the last segment's stages
//                                 from the onset on over the mean before it (¶76: < 1)
//   sigma_h_slope_early           dσ_h/dσ_z of the first half of the last segment (¶77)
//   vp_axial_over_lateral         Vp along z over the mean of Vp along x and y, largest over the
//                                 last segment's probed stages up to the peak (¶69)
//   reload_stiffening             mean M_static/M_dynamic over reloading stages below the largest
//                                 earlier ε_z over the same ratio at the last virgin stage before
//                                 the first unloading (Fjær's memory rule, ¶18: reloading below
//                                 the previous maximum is as stiff as unloading)
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "results/results_folder.hpp"
#include "verification/suite.hpp"

namespace grainwave::verification {

// The last segment of a path as the measurements read it: its rows, the ε_z it starts from (the
// previous segment's end; 0 for the first), its peak's strain counted from there (NaN without a
// peak) and the crack onset, the first of its rows where the bonds broken in it pass 1 % of the
// specimen's bonds.
struct LastSegment {
  std::vector<std::size_t> rows;
  double origin = 0.0;
  double peak_strain = std::numeric_limits<double>::quiet_NaN();
  std::optional<std::size_t> onset;
};
LastSegment last_segment(const results::StageTable& stages, const nlohmann::json& summary);

Measurements observation_measurements(const results::StageTable& stages, const LastSegment& last);
Measurements observation_measurements(const results::StageTable& stages,
                                      const nlohmann::json& summary);

// Strain localisation in the ZOX mid-slice (Fig 16; DIR/strain_slice_<k>_<segment>.csv, one per
// segment, each the segment's own strain): the share of Σ|ε_v − mean ε_v| over the slice's cells
// carried by the tenth of them that deviate most, in the last segment's slice
// (slice_localisation) and over the same in the first segment's (slice_localisation_growth,
// > 1: the strain concentrates more than in the first segment's packing-scale scatter). NaN
// without two slices.
Measurements slice_measurements(const std::filesystem::path& case_dir);
const std::vector<std::string>& observation_quantities();

}  // namespace grainwave::verification
