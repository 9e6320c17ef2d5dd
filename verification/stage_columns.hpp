#pragma once
// Column names of DIR/<case>/stages.csv — one row per stage of a stress path. The name carries
// the unit (MPa, GPa, m_s = m/s); strains are plain fractions; compression is positive. Writers
// and the report use these constants, never spelled-out strings. A column may be absent (no
// probe on that path) and a cell blank (not measured at that stage).
#include <string>

namespace grainwave::verification::columns {

// --- where the stage is
inline constexpr const char* kStage = "stage";
inline constexpr const char* kTime = "time_s";
inline constexpr const char* kStep = "step";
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
// positions and the interior gauge (dem/strain_gauge.hpp).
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
// Velocities per picker: "Vp_m_s@first-peak", "Vs_m_s@cross-correlation", ...
inline std::string velocity_by_picker(const char* velocity_column, const std::string& picker) {
  return std::string(velocity_column) + "@" + picker;
}
// --- micro-scale diagnostics
inline constexpr const char* kCoordination = "coordination";
inline constexpr const char* kRattlers = "rattlers";
inline constexpr const char* kCracksTensile = "cracks_tensile";
inline constexpr const char* kCracksCompressive = "cracks_compressive";
inline constexpr const char* kCracksShear = "cracks_shear";
inline constexpr const char* kPlasticIndicator = "eps_c_pz";  // eq (16)
inline constexpr const char* kUnbalancedForce = "unbalanced_force_ratio";
inline constexpr const char* kKineticEnergy = "kinetic_energy_J";
// --- the packing: porosity of the wall box; porosity, pair coordination and the affine (Voigt)
// moduli of the contact list inside the box shrunk by two mean diameters on every side
// (verification/affine_contacts.hpp)
inline constexpr const char* kPorosity = "porosity";
inline constexpr const char* kPorosityInterior = "porosity_interior";
inline constexpr const char* kCoordinationInterior = "coordination_interior";
inline constexpr const char* kKAffine = "K_affine_GPa";
inline constexpr const char* kGAffine = "G_affine_GPa";
// --- the relaxed elastic stiffness at a probed stage (dem/elastic_stiffness.hpp): moduli along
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
// "C11_GPa" .. "C66_GPa", "C12_GPa": Voigt indices i, j from 0.
inline std::string stiffness_component(int i, int j) {
  std::string name = "C11_GPa";
  name[1] = static_cast<char>('1' + i);
  name[2] = static_cast<char>('1' + j);
  return name;
}

// DIR/<case>/picks.csv beside stages.csv: one row per stage, pulse and picker with its verdict
// (signal/admissibility.hpp). Text columns (pulse, picker, reason): not a numeric table.
inline constexpr const char* kPicksFile = "picks.csv";

}  // namespace grainwave::verification::columns
