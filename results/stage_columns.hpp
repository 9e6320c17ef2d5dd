#pragma once
// Column names of DIR/<case>/stages.csv — one row per stage of a stress path. The name carries
// the unit (MPa, GPa, m_s = m/s); strains are plain fractions; compression is positive. Writers
// and the report use these constants, never spelled-out strings; the column dictionary
// (results/column_dictionary.hpp, docs/stages-columns.md) describes each. A column may be
// absent (no probe on that path) and a cell blank (not measured at that stage).
#include <array>
#include <string>
#include <utility>

namespace grainwave::results::columns {

// --- where the stage is
inline constexpr const char* kStage = "stage";
inline constexpr const char* kTime = "time_s";
inline constexpr const char* kStep = "step";
inline constexpr const char* kSegment = "segment";  // the path segment's place, from 0
// --- stresses from the plates (force / current area) and from the Love–Weber average
inline constexpr const char* kSigmaX = "sigma_x_MPa";
inline constexpr const char* kSigmaY = "sigma_y_MPa";
inline constexpr const char* kSigmaZ = "sigma_z_MPa";
inline constexpr const char* kSigmaMean = "sigma_m_MPa";
inline constexpr const char* kSigmaXInternal = "sigma_x_internal_MPa";
inline constexpr const char* kSigmaYInternal = "sigma_y_internal_MPa";
inline constexpr const char* kSigmaZInternal = "sigma_z_internal_MPa";
// --- the measured strains: the interior gauge or the plates (numerics.strain_measure)
inline constexpr const char* kEpsX = "eps_x";
inline constexpr const char* kEpsY = "eps_y";
inline constexpr const char* kEpsZ = "eps_z";
inline constexpr const char* kEpsV = "eps_v";
// The two strain measures behind eps_x..eps_v (numerics.strain_measure chooses): the plates'
// positions and the interior gauge (lab/strain_gauge.hpp).
inline constexpr const char* kEpsXPlates = "eps_x_plates";
inline constexpr const char* kEpsYPlates = "eps_y_plates";
inline constexpr const char* kEpsZPlates = "eps_z_plates";
inline constexpr const char* kEpsXInterior = "eps_x_interior";
inline constexpr const char* kEpsYInterior = "eps_y_interior";
inline constexpr const char* kEpsZInterior = "eps_z_interior";
// --- static tangent moduli (eqs 14, 17, 18, 21, 22)
inline constexpr const char* kKStatic = "K_static_GPa";
inline constexpr const char* kEStatic = "E_static_GPa";
inline constexpr const char* kNuStatic = "nu_static";
inline constexpr const char* kHStatic = "H_static_GPa";
inline constexpr const char* kNuStaticUniaxial = "nu_static_uniaxial";
// --- dynamic moduli (eqs 15, 19, 20, 23) from the reference picker, and P (eq 24)
inline constexpr const char* kVp = "Vp_m_s";
inline constexpr const char* kVs = "Vs_m_s";
inline constexpr const char* kKDynamic = "K_dynamic_GPa";
inline constexpr const char* kGDynamic = "G_dynamic_GPa";
inline constexpr const char* kEDynamic = "E_dynamic_GPa";
inline constexpr const char* kNuDynamic = "nu_dynamic";
inline constexpr const char* kHDynamic = "H_dynamic_GPa";
inline constexpr const char* kNonElasticCompliance = "P_per_GPa";
inline constexpr const char* kInverseP = "inv_P_GPa";
// The pickers as column names spell them, in signal::kAllMethods order (signal::method_name;
// tests/verification/test_column_dictionary.cpp holds the two lists equal).
inline constexpr const char* kPickerNames[] = {"first-peak", "threshold",         "aic",
                                               "sta-lta",    "cross-correlation", "envelope-peak"};
// Velocities per picker: "Vp_m_s@first-peak", "Vs_m_s@cross-correlation", ...
inline std::string velocity_by_picker(const char* velocity_column, const std::string& picker) {
  std::string name(velocity_column);
  name += '@';
  name += picker;
  return name;
}
// --- per axis and per pulse of a probe, from the reference picker (blank where not admissible):
// `axes` is an axis letter or a pulse's propagation axis then polarization ("zx"), `pulse`
// PulseMeasurement::name() ("P_zz", "S_zx").
// "Vp_x_m_s", "Vs_y_m_s" (along another probed axis than the primary one), "Vs_zx_m_s".
inline std::string velocity_along(const char* velocity_column, const std::string& axes) {
  const std::string v(velocity_column);
  const std::size_t unit = v.find("_m_s");
  std::string name = v.substr(0, unit);
  name += '_';
  name += axes;
  name += v.substr(unit);
  return name;
}
// "Vp_z_admissible", "Vs_zx_admissible": 1 if the pulse's pick is admissible, else 0.
inline std::string pulse_admissible(const char* velocity_column, const std::string& axes) {
  std::string name = velocity_along(velocity_column, axes);
  name.replace(name.find("_m_s"), 4, "_admissible");
  return name;
}
// "wave_strain_P_zz": the pulse's peak receiver velocity over its first-peak velocity.
inline std::string wave_strain(const std::string& pulse) {
  std::string name = "wave_strain_";
  name += pulse;
  return name;
}
// "probe_box_x_m": the wall spacing along an axis, an S wave's guide width.
inline std::string probe_box(const std::string& axis) {
  std::string name = "probe_box_";
  name += axis;
  name += "_m";
  return name;
}
// Probe diagnostics (lab/probe.hpp), and the regime f / f_c of the primary axis' pulses.
inline constexpr const char* kProbeBackgroundVelocity = "probe_background_velocity_m_s";
inline constexpr const char* kProbeSettleForceRatio = "probe_settle_force_ratio";
inline constexpr const char* kProbeDistance = "probe_distance_m";
inline constexpr const char* kProbeFrontDistance = "probe_front_distance_m";
inline constexpr const char* kProbeCentroidDistance = "probe_centroid_distance_m";
inline constexpr const char* kProbeBackgroundSubtracted = "probe_background_subtracted_pulses";
inline constexpr const char* kProbeFOverFcP = "probe_f_over_fc_P";
inline constexpr const char* kProbeFOverFcS = "probe_f_over_fc_S";
inline constexpr const char* kProbeFrequencyP = "probe_frequency_P_Hz";
inline constexpr const char* kProbeFrequencyS = "probe_frequency_S_Hz";
// --- micro-scale diagnostics
inline constexpr const char* kCoordination = "coordination";
inline constexpr const char* kCoordinationLoadBearing = "coordination_load_bearing";
inline constexpr const char* kRattlers = "rattlers";
inline constexpr const char* kBonds = "bonds";
inline constexpr const char* kCracksTensile = "cracks_tensile";
inline constexpr const char* kCracksCompressive = "cracks_compressive";
inline constexpr const char* kCracksShear = "cracks_shear";
inline constexpr const char* kCracksTotal = "cracks_total";
inline constexpr const char* kPlasticIndicator = "eps_c_pz";  // eq (16)
inline constexpr const char* kUnbalancedForce = "unbalanced_force_ratio";
inline constexpr const char* kKineticEnergy = "kinetic_energy_J";
inline constexpr const char* kServoError = "servo_error";
inline constexpr const char* kProbeSeconds = "probe_wall_seconds";
// --- the packing: porosity of the wall box; porosity, pair coordination and the affine (Voigt)
// moduli of the contact list inside the box shrunk by two mean diameters on every side
// (verification/affine_contacts.hpp)
inline constexpr const char* kPorosity = "porosity";
inline constexpr const char* kPorosityInterior = "porosity_interior";
inline constexpr const char* kCoordinationInterior = "coordination_interior";
inline constexpr const char* kKAffine = "K_affine_GPa";
inline constexpr const char* kGAffine = "G_affine_GPa";
// --- the relaxed elastic stiffness at a probed stage (lab/elastic_stiffness.hpp): moduli along
// the primary probe axis, then C's diagonal and normal block (Voigt xx yy zz yz xz xy,
// engineering shears), the asymmetry ‖C − Cᵀ‖/‖C‖, the worst interior force ratio the
// relaxations ended at, their total steps and the wall time
inline constexpr const char* kMElastic = "M_elastic_GPa";
inline constexpr const char* kKElastic = "K_elastic_GPa";
inline constexpr const char* kGElastic = "G_elastic_GPa";
inline constexpr const char* kEElastic = "E_elastic_GPa";
inline constexpr const char* kNuElastic = "nu_elastic";
inline constexpr const char* kElasticAsymmetry = "elastic_asymmetry";
inline constexpr const char* kElasticForceRatio = "elastic_force_ratio";
inline constexpr const char* kElasticRelaxSteps = "elastic_relax_steps";
inline constexpr const char* kElasticSeconds = "elastic_wall_seconds";
// Wall-time columns (probe_wall_seconds, elastic_wall_seconds): the only cells that differ
// between two runs of the same case, which comparisons of stage tables skip.
inline bool is_wall_time(const std::string& name) {
  const std::string suffix = "_wall_seconds";
  return name.size() >= suffix.size() &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}
// "C11_GPa" .. "C66_GPa", "C12_GPa": the Voigt indices as written ("33").
inline std::string stiffness_component(const std::string& voigt_indices) {
  std::string name = "C";
  name += voigt_indices;
  name += "_GPa";
  return name;
}
// The same with Voigt indices i, j from 0.
inline std::string stiffness_component(int i, int j) {
  return stiffness_component(std::string{static_cast<char>('1' + i), static_cast<char>('1' + j)});
}
// The components stages.csv has, in column order (i, j from 0): C's diagonal, then the normal
// block's upper triangle.
inline constexpr std::array<std::pair<int, int>, 9> kStiffnessComponents{
    {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 5}, {0, 1}, {0, 2}, {1, 2}}};

// DIR/<case>/picks.csv beside stages.csv: one row per stage, pulse and picker with its verdict
// (signal/admissibility.hpp). Text columns (pulse, picker, reason): not a numeric table.
inline constexpr const char* kPicksFile = "picks.csv";
inline constexpr const char* kPicksHeader =
    "stage,pulse,picker,velocity_m_s,travel_time_s,quality,admissible,reason";

}  // namespace grainwave::results::columns
