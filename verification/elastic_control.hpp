#pragma once
// The frozen-plasticity control of a stress-path case (case file `control: elastic`).
//
// A static/dynamic ratio measured on the DEM mixes two things: the contact law's non-elastic
// deformation (what the paper is about) and the measurement itself (a strain gauge and local fits
// on one side, waves of a few grains' wavelength picked over ~25 diameters on the other). The
// control separates them: the same specimen and path with the law's plasticity frozen from the
// first step (Li–Fjær `freeze_plasticity`: no plastic overlap, eqs 3 and 7, no h_p reduction,
// eq 8a; bonds still fail by eq 9). Its ratios are the measurement floor of an elastic packing,
// and a case's ratio over the control's at the same stage is the law's part alone.
//
// ratios.csv (one row per stage of the case): for each pair static/dynamic (K eqs 14/15, E
// 17/19, ν 18/20, H 22/23, ν_uniaxial 21/20) the case's ratio, the control's at the same stage
// number (both runs have the same stage rule, so stage k is at the same stress or plate strain)
// and their quotient, blank where either is not measured.
#include <map>
#include <string>
#include <vector>

#include "results/results_folder.hpp"
#include "verification/case_file.hpp"

namespace grainwave::verification {

// The folder of the control run inside the case's folder.
inline constexpr const char* kElasticControlFolder = "elastic-control";

// The case with its pair law's plasticity frozen and "-elastic-control" appended to its name.
// Throws ConfigError (at the case's `control` key) if the law has no freeze_plasticity switch.
CaseSpec elastic_control_spec(const CaseSpec& spec);

// The ratios table of a case's stages against its control's (columns: stage, sigma_m_MPa,
// eps_z, then <pair>_ratio, <pair>_ratio_control, <pair>_ratio_normalised per pair).
results::StageTable control_ratios(const results::StageTable& case_stages,
                                   const results::StageTable& control_stages);

// From a ratios table: per pair, the mean over the stages that have all three values and the
// values at the first such stage of the last segment's stages (raw, control, normalised):
// k_ratio_mean, k_ratio_control_mean, k_ratio_normalised_mean, e_ratio_start, ... (NaN where
// no stage has them).
std::map<std::string, double> control_ratio_measurements(const results::StageTable& ratios,
                                                         const results::StageTable& case_stages);

// Fjær's rule (¶18) against the elastic floor: on unloading the static/dynamic ratio (K, E or H,
// stress_path_case.hpp StaticOverDynamic) rises from the case's last virgin value r_v towards
// what the measurement gives for an elastic specimen. The fraction of that gap its unloading
// stages close, (r_u − r_v)/(r_c − r_v), r_u and r_c the means over the case's and the control's
// own unloading stages (each run unloads at its own stages: a cycle at a strain, with stages at
// stresses, puts them at different stage numbers). NaN without unloading stages.
double unloading_gap_closed(const results::StageTable& case_stages,
                            const results::StageTable& control_stages);

// The names control_ratio_measurements() gives and unloading_gap_closed (for the stress-path
// kind's quantity list).
std::vector<std::string> control_ratio_quantities();

}  // namespace grainwave::verification
