// The affine estimate of a packing from its own contact list (verification/affine_contacts.hpp;
// cross-check 4): on an FCC lattice, where the affine answer is exact (docs/theory.md §7.4 (f)),
// the engine's contact list gives every contact the law's exact tangent k_n, k_t at its overlap,
// and the Voigt tensor of the list is the lattice's long-wave C11 = ρ V_L², C44 = ρ V_T² and its
// bulk modulus K = (2√2/3) k_n / d (§7.4 (g) without the initial-force term). And the pack-scaling
// measurements (cross-check 3): DEM data made from the EMT with a rising Z(σ) has no exponent
// error, its fixed-Z EMT exponent is exactly 1/6 (Hertz) or 1/4 (power-2), and the ratios of
// check 4 and the rejected stages are what was put in.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>

#include "analytic/contact_laws.hpp"
#include "analytic/effective_medium.hpp"
#include "analytic/lattice.hpp"
#include "lab/lattice.hpp"
#include "results/stage_columns.hpp"
#include "verification/affine_contacts.hpp"
#include "verification/lattice_case_support.hpp"
#include "verification/pack_scaling_case.hpp"
#include "verification/stress_path_case.hpp"

namespace ga = grainwave::analytic;
namespace gd = grainwave::dem;
namespace lab = grainwave::lab;
namespace gv = grainwave::verification;

namespace {

constexpr double kRadius = 0.5e-3, kDensity = 2650.0;

struct LatticeFixture {
  lab::Lattice lattice =
      lab::make_lattice({lab::CubicLattice::face_centred_cubic, {4, 4, 4}, 2.0 * kRadius});
};

// The lattice compressed by ε on every axis, the engine's contact list, and the analytic pair
// response at the overlap 2R − d.
void expect_exact_affine(const gd::PairLaw& law, const ga::ContactResponse& exact, double strain) {
  LatticeFixture f;
  gd::Simulation sim = gv::make_lattice_simulation(f.lattice, kRadius, kDensity, law);
  lab::AffineLatticeLoading loading(sim, f.lattice, f.lattice.interior(f.lattice.cube_edge));
  ASSERT_GT(loading.pressure_at(strain), 0.0);
  const double d = f.lattice.geometry.neighbour_distance * (1.0 - strain);
  const auto contacts = gv::pair_contact_stiffnesses(sim);
  ASSERT_FALSE(contacts.empty());
  for (const ga::AffineContact& c : contacts) {
    EXPECT_NEAR(c.k_n / exact.normal_stiffness, 1.0, 1e-9);
    EXPECT_NEAR(c.k_t / exact.shear_stiffness, 1.0, 1e-9);
    EXPECT_NEAR(c.length / d, 1.0, 1e-12);
  }
  // A cube of FCC cells holds the six <110> bond directions equally often, so the list over the
  // volume its contacts fill in the bulk (24 per cubic cell a³) is the bulk's affine tensor.
  const double a = std::numbers::sqrt2 * d;
  const double volume = double(contacts.size()) * a * a * a / 24.0;
  const ga::AffineEstimate e = ga::affine_estimate(contacts, volume);
  const double mass = 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3) * kDensity;
  const double rho = ga::fcc_density(mass, d);
  const ga::Fcc100Waves waves{exact.normal_stiffness, exact.shear_stiffness, mass, d};
  EXPECT_NEAR(e.stiffness(0, 0) / (rho * std::pow(waves.longitudinal_velocity(), 2)), 1.0, 1e-9);
  EXPECT_NEAR(e.stiffness(3, 3) / (rho * std::pow(waves.transverse_velocity(), 2)), 1.0, 1e-9);
  const double k_exact = 2.0 * std::numbers::sqrt2 / 3.0 * exact.normal_stiffness / d;
  EXPECT_NEAR(e.bulk_modulus / k_exact, 1.0, 1e-9);
  // The measurement leaves the contacts as they were: the same list again.
  const auto again = gv::pair_contact_stiffnesses(sim);
  ASSERT_EQ(again.size(), contacts.size());
  EXPECT_EQ(again.front().k_n, contacts.front().k_n);
}

}  // namespace

TEST(AffineContacts, FccHertzMindlinIsExact) {
  gd::HertzMindlinLaw::Params p;
  p.youngs_modulus = 70e9;
  p.poisson_ratio = 0.2;
  p.friction_coefficient = 10.0;
  const double strain = 2e-4;
  const auto pair = ga::HertzPair::identical(p.youngs_modulus / (2.0 * (1.0 + p.poisson_ratio)),
                                             p.poisson_ratio, kRadius);
  const double overlap = 2.0 * kRadius * strain;
  expect_exact_affine(
      gd::LawChoice<gd::HertzMindlinLaw>{p},
      {ga::hertz_normal_force(pair, overlap), ga::hertz_normal_stiffness(pair, overlap),
       ga::mindlin_tangential_stiffness(pair, overlap)},
      strain);
}

TEST(AffineContacts, FccPowerTwoIsExact) {
  gd::LiFjaerLaw::Params p;
  p.p_a = p.p_b = 0.0;  // eq (1) made elastic
  const double strain = 2e-4;
  const double k_c = gd::LiFjaerLaw::prepare(p).grain_stiffness * kRadius / 2.0;
  const ga::Power2UnbondedContact contact{k_c, p.b_ub};
  expect_exact_affine(gd::LawChoice<gd::LiFjaerLaw>{p}, contact.at(2.0 * kRadius * strain), strain);
}

TEST(AffineContacts, DefaultVolumeIsTheWallBox) {
  // Two touching spheres pressed together between walls: K_affine = k_n l² / (9 V_box).
  gd::Model m;
  m.radius = {kRadius, kRadius};
  m.density = {kDensity, kDensity};
  m.box.lo = gd::Vec3(-2.0 * kRadius, -kRadius, -kRadius);
  m.box.hi = gd::Vec3(2.0 * kRadius, kRadius, kRadius);
  m.pair_law = gd::LawChoice<gd::LinearLaw>{};
  const double l = 2.0 * kRadius - 1e-6;
  gd::Simulation sim(m, {gd::Vec3(-0.5 * l, 0, 0), gd::Vec3(0.5 * l, 0, 0)});
  sim.evaluate_forces();
  const auto contacts = gv::pair_contact_stiffnesses(sim);
  ASSERT_EQ(contacts.size(), 1u);
  const double volume = 4.0 * kRadius * 2.0 * kRadius * 2.0 * kRadius;
  const ga::AffineEstimate e = gv::contact_list_affine_estimate(sim);
  EXPECT_NEAR(e.bulk_modulus, contacts[0].k_n * l * l / (9.0 * volume), 1e-9 * e.bulk_modulus);
  EXPECT_NEAR(e.shear_modulus, (contacts[0].k_n + 1.5 * contacts[0].k_t) * l * l / (15.0 * volume),
              1e-9 * e.shear_modulus);
}

TEST(AffineContacts, InteriorOfAnFccBlockIsTheBulk) {
  // A 6-cell FCC block (cube edge a) compressed by ε in a box of absent walls from −3a/8 to
  // 45a/8: a margin of one cube edge leaves the region [5a/8, 37a/8], four lattice periods on
  // each axis (up to ε), so the branch-weighted contact sums and the volume-weighted sphere
  // volume inside are the bulk's up to O(ε) and the edge spheres' product approximation: every
  // sphere has its 12 neighbours, the porosity is FCC's 1 − π/(3√2) and the affine bulk modulus
  // is (2√2/3) k_n/d.
  LatticeFixture f;
  f.lattice = lab::make_lattice({lab::CubicLattice::face_centred_cubic, {6, 6, 6}, 2.0 * kRadius});
  gd::Model m;
  m.radius.assign(f.lattice.sites.size(), kRadius);
  m.density.assign(f.lattice.sites.size(), kDensity);
  const double a = f.lattice.cube_edge;
  m.box.lo = gd::Vec3::Constant(-0.375 * a);
  m.box.hi = gd::Vec3::Constant(5.625 * a);
  m.wall_present.fill(false);
  gd::HertzMindlinLaw::Params p;
  p.youngs_modulus = 70e9;
  m.pair_law = gd::LawChoice<gd::HertzMindlinLaw>{p};
  m.skin = 0.05 * kRadius;
  gd::Simulation sim(m, f.lattice.sites);
  lab::AffineLatticeLoading loading(sim, f.lattice, f.lattice.interior(f.lattice.cube_edge));
  const double strain = 2e-4;
  ASSERT_GT(loading.pressure_at(strain), 0.0);
  const gv::InteriorPacking in = gv::measure_interior(sim, a);
  EXPECT_GT(in.particles, 100);
  EXPECT_NEAR(in.coordination, 12.0, 1e-12);
  const double d = f.lattice.geometry.neighbour_distance * (1.0 - strain);
  const auto pair = ga::HertzPair::identical(p.youngs_modulus / (2.0 * (1.0 + p.poisson_ratio)),
                                             p.poisson_ratio, kRadius);
  const double k_n = ga::hertz_normal_stiffness(pair, 2.0 * kRadius - d);
  EXPECT_NEAR(in.affine.bulk_modulus / (2.0 * std::numbers::sqrt2 / 3.0 * k_n / d), 1.0, 1e-3);
  EXPECT_NEAR(in.porosity, 1.0 - std::numbers::pi / (3.0 * std::numbers::sqrt2), 2e-3);
  EXPECT_THROW(gv::measure_interior(sim, 3.0 * a), std::invalid_argument);
}

namespace {

// A stages table whose DEM columns are the EMT's own with Z(σ) = 5 + 0.6 ln(σ/1 MPa) and a
// falling porosity: the DEM "is" the EMT with its own Z(σ).
grainwave::results::StageTable emt_stages(const ga::EmtModel& model,
                                          const ga::GrainProperties& grain, bool with_failed_pick) {
  namespace c = grainwave::results::columns;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  grainwave::results::StageTable t(
      {c::kSigmaMean, c::kCoordinationInterior, c::kPorosityInterior, c::kKAffine, c::kGAffine,
       c::kVp, c::kVs, c::kKDynamic, c::kGDynamic, c::kNuDynamic, "probe_distance_m",
       "probe_front_distance_m", c::kMElastic, c::kKElastic, c::kGElastic});
  for (double s : {1.0, 2.0, 5.0, 10.0, 20.0, 30.0}) {
    const double z = 5.0 + 0.6 * std::log(s), phi = 0.40 - 0.002 * std::log(s);
    const ga::EffectiveModuli e =
        ga::effective_moduli(model, grain, {phi, ga::Coordination::constant(z)}, s * 1e6);
    // The relaxed tangent is the EMT's too, softened by a constant factor (no exponent change).
    const double m_el = 0.8 * (e.bulk_modulus + 4.0 / 3.0 * e.shear_modulus) / 1e9;
    t.add_row({s, z, phi, e.bulk_modulus / 1.2e9, 2.0 * e.shear_modulus / 1e9, e.vp, e.vs,
               e.bulk_modulus / 1e9, e.shear_modulus / 1e9, e.poisson_ratio, 0.01, 0.009, m_el,
               0.9 * e.bulk_modulus / 1e9, 0.7 * e.shear_modulus / 1e9});
  }
  if (with_failed_pick)
    t.add_row(
        {40.0, 9.0, 0.39, 1.0, 1.0, 1000.0, 900.0, 1.0, 1.0, 0.6, 0.01, 0.009, nan, nan, nan});
  return t;
}

}  // namespace

TEST(PackScaling, EmtDataHasNoExponentErrorAndFixedZGivesTheTheory) {
  const ga::GrainProperties grain{41e9, 0.1, 2650.0};
  const auto csv = std::filesystem::temp_directory_path() / "grainwave_pack_scaling_test.csv";
  const ga::EmtModel hertz = ga::HertzMindlin{1.0};
  const gv::Measurements m =
      gv::pack_scaling_measurements(emt_stages(hertz, grain, true), hertz, grain, csv);
  EXPECT_EQ(m.at("stages_probed"), 6.0);
  EXPECT_EQ(m.at("dynamic_stages_rejected"), 1.0);
  EXPECT_NEAR(m.at("vp_exponent_emt_error"), 0.0, 1e-12);
  EXPECT_NEAR(m.at("vs_exponent_minus_emt"), 0.0, 1e-12);
  EXPECT_NEAR(m.at("k_exponent_emt_error"), 0.0, 1e-12);
  EXPECT_NEAR(m.at("vp_exponent_emt_fixed_z"), 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(m.at("vs_exponent_emt_fixed_z"), 1.0 / 6.0, 1e-12);
  // A rising Z raises the exponent above the fixed-Z theory, and the EMT with Z(σ) tracks it.
  EXPECT_GT(m.at("vp_exponent_above_fixed_z"), 0.02);
  EXPECT_NEAR(m.at("vp_exponent_emt_gain"), m.at("vp_exponent_above_fixed_z"), 1e-12);
  EXPECT_GT(m.at("coordination_exponent"), 0.0);
  EXPECT_NEAR(m.at("k_dynamic_affine_deviation"), 0.2, 1e-12);
  EXPECT_NEAR(m.at("g_affine_over_dynamic_min"), 2.0, 1e-12);
  EXPECT_NEAR(m.at("g_affine_over_dynamic_max"), 2.0, 1e-12);
  // From the transmitter's front face the path is 0.9 of the centroid one: moduli × 0.81.
  EXPECT_NEAR(m.at("k_dynamic_over_affine_front_max"), 1.2 * 0.81, 1e-12);
  EXPECT_NEAR(m.at("g_affine_over_dynamic_front_min"), 2.0 / 0.81, 1e-12);
  const grainwave::results::StageTable out = grainwave::results::StageTable::read(csv);
  EXPECT_EQ(out.rows(), 6u);
  EXPECT_TRUE(out.has_column("log10_Vp_emt_m_s"));
  // The relaxed tangent's exponents are the EMT's (its stage at 40 MPa has no tangent).
  EXPECT_EQ(m.at("elastic_stages"), 6.0);
  EXPECT_NEAR(m.at("vp_elastic_exponent_emt_error"), 0.0, 1e-12);
  EXPECT_NEAR(m.at("vs_elastic_exponent_minus_emt"), 0.0, 1e-12);
  EXPECT_NEAR(m.at("k_elastic_exponent_emt_error"), 0.0, 1e-12);
  EXPECT_NEAR(m.at("vp_elastic_exponent_emt_gain"), m.at("vp_elastic_exponent_above_fixed_z"),
              1e-12);
  // ρ_interior = (1 − φ) ρ_s is the EMT's density, so ρVp² = K + 4G/3 = M_el / 0.8.
  EXPECT_NEAR(m.at("p_modulus_over_elastic_min"), 1.25, 1e-9);
  EXPECT_NEAR(m.at("s_modulus_over_elastic_max"), 1.0 / 0.7, 1e-9);
  EXPECT_NEAR(m.at("s_modulus_over_affine_max"), 0.5, 1e-9);
  const std::string note = gv::pack_scaling_note("vp_exponent_emt_error", m);
  EXPECT_NE(note.find("lab 1/4"), std::string::npos) << note;
  EXPECT_NE(note.find("EMT with the DEM's Z"), std::string::npos) << note;
  std::filesystem::remove(csv);
}

TEST(PackScaling, WaveModuliAgainstTheAffineBoundAndTheRelaxedTangent) {
  // ρ = (1 − 0.4) × 2500 = 1500 kg/m³ of the interior. Stage 1: ρVp² 1.5 GPa over M_affine 2
  // and M_el 1; stage 2: 6 over 5 and 5; stage 3 (ν_dyn 0.6) is no wave; stage 4 has a P pick
  // only.
  namespace c = grainwave::results::columns;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  grainwave::results::StageTable t({c::kPorosityInterior, c::kKAffine, c::kGAffine, c::kVp, c::kVs,
                                    c::kNuDynamic, c::kMElastic, c::kGElastic, "probe_f_over_fc_P",
                                    "probe_f_over_fc_S", "probe_distance_m",
                                    "probe_front_distance_m"});
  t.add_row({0.4, 1.0, 0.75, 1000.0, 500.0, 0.33, 1.0, 0.25, 0.6, 0.8, 0.01, 0.009});
  t.add_row({0.4, 3.0, 1.5, 2000.0, 1000.0, 0.33, 5.0, 1.2, 0.5, 0.6, 0.01, 0.009});
  t.add_row({0.4, 1.0, 1.0, 9000.0, 8000.0, 0.6, 1.0, 1.0, 0.5, 0.5, 0.01, 0.009});
  t.add_row({0.4, 2.0, 1.5, 1000.0, nan, nan, 2.0, 1.0, 0.5, nan, 0.01, 0.009});
  gv::Measurements m;
  gv::wave_modulus_bounds(t, 2500.0, m);
  EXPECT_EQ(m.at("p_modulus_stages"), 3.0);
  EXPECT_EQ(m.at("s_modulus_stages"), 2.0);
  EXPECT_NEAR(m.at("p_modulus_over_affine_max"), 1.2, 1e-12);
  EXPECT_NEAR(m.at("p_modulus_over_affine_front_max"), 1.2 * 0.81, 1e-12);
  EXPECT_NEAR(m.at("s_modulus_over_affine_max"), 1.0, 1e-12);
  EXPECT_NEAR(m.at("p_modulus_over_elastic_min"), 0.75, 1e-12);  // stage 4: 1.5 / 2
  EXPECT_NEAR(m.at("p_modulus_over_elastic_max"), 1.5, 1e-12);
  EXPECT_NEAR(m.at("s_modulus_over_elastic_min"), 1.25, 1e-12);
  EXPECT_NEAR(m.at("s_modulus_over_elastic_max"), 1.5, 1e-12);
  // Over the group-velocity floor 1 − (f/f_c)²: 1.5/0.64, 1.2/0.75, 0.75/0.75;
  // S 1.5/0.36, 1.25/0.64.
  EXPECT_NEAR(m.at("p_modulus_over_dispersed_elastic_min"), 1.0, 1e-12);
  EXPECT_NEAR(m.at("s_modulus_over_dispersed_elastic_min"), 1.25 / 0.64, 1e-12);
  const std::string note = gv::pack_scaling_note("p_modulus_over_affine_max", m);
  EXPECT_NE(note.find("1.200"), std::string::npos) << note;
}

TEST(PackScaling, ShearFloorCarriesTheGuideOfTheHeldWalls) {
  // V / 2fW = 1000 / (2 × 1e5 × 0.01) = 0.5: (V_g / V)² = 0.75; below the cut-off V / 2W: 0.
  EXPECT_NEAR(gv::s_guide_factor(1000.0, 1e5, 0.01), 0.75, 1e-12);
  EXPECT_EQ(gv::s_guide_factor(1000.0, 4e4, 0.01), 0.0);
  // ρ = 1500 kg/m³; G_el 1.5 GPa: V_el = 1000 m/s. Stage 1: guide 0.01 × 0.01 m at 100 kHz
  // (factor 0.75), ρVs² 0.375 GPa over 0.64 × 0.75 × 1.5; stage 2: below the cut-off.
  namespace c = grainwave::results::columns;
  grainwave::results::StageTable t(
      {c::kPorosityInterior, c::kKAffine, c::kGAffine, c::kVp, c::kVs, c::kNuDynamic, c::kMElastic,
       c::kGElastic, "probe_f_over_fc_P", "probe_f_over_fc_S", "probe_distance_m",
       "probe_front_distance_m", "probe_frequency_S_Hz", "probe_box_x_m", "probe_box_y_m"});
  t.add_row(
      {0.4, 3.0, 2.0, 2000.0, 500.0, 0.33, 5.0, 1.5, 0.5, 0.6, 0.01, 0.01, 1e5, 0.012, 0.008});
  t.add_row({0.4, 3.0, 2.0, 2000.0, 100.0, 0.33, 5.0, 1.5, 0.5, 0.6, 0.01, 0.01, 4e4, 0.01, 0.01});
  gv::Measurements m;
  gv::wave_modulus_bounds(t, 2500.0, m);
  EXPECT_NEAR(m.at("s_guide_factor_min"), 0.0, 1e-12);
  EXPECT_NEAR(m.at("s_modulus_over_dispersed_elastic_min"), 0.375 / (0.64 * 0.75 * 1.5), 1e-12);
}

TEST(PackScaling, PowerTwoFixedZExponentIsOneQuarter) {
  const ga::GrainProperties grain{41e9, 0.1, 2650.0};
  const auto csv = std::filesystem::temp_directory_path() / "grainwave_pack_scaling_test2.csv";
  const ga::EmtModel power2 = ga::Power2Unbonded{1.5e5, 0.5e-3, 5.0};
  const gv::Measurements m =
      gv::pack_scaling_measurements(emt_stages(power2, grain, false), power2, grain, csv);
  EXPECT_NEAR(m.at("vp_exponent_emt_fixed_z"), 0.25, 1e-12);
  EXPECT_NEAR(m.at("vp_exponent_emt_error"), 0.0, 1e-12);
  EXPECT_EQ(m.at("dynamic_stages_rejected"), 0.0);
  std::filesystem::remove(csv);
}

TEST(StressPathAffineCheck, KAndGAgainstTheContactListOnAllStressStages) {
  // Cross-check 4 on a stress-path case: only stages with K_static (all-stress segments) and a
  // probe count; a stage rejected for its ν_dynamic is left out.
  namespace c = grainwave::results::columns;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  grainwave::results::StageTable t({"segment", c::kSigmaMean, c::kEpsZ, c::kKStatic, c::kEStatic,
                                    c::kNuStatic, c::kCoordination, "cracks_total", c::kKDynamic,
                                    c::kGDynamic, c::kNuDynamic, c::kKAffine, c::kGAffine});
  t.add_row({0, 1.0, 0.001, 1.0, nan, nan, 5.0, 0, 2.0, 1.0, 0.25, 2.5, 1.5});  // 0.8, 1.5
  t.add_row({0, 2.0, 0.002, 1.2, nan, nan, 5.1, 0, 3.0, 1.2, 0.25, 2.4, 1.5});  // 1.25, 1.25
  t.add_row({0, 3.0, 0.003, 1.4, nan, nan, 5.2, 0, 9.0, 9.0, 0.45, 1.0, 1.0});  // (probe ok)
  t.add_row({0, 4.0, 0.004, 1.5, nan, nan, 5.2, 0, 9.0, 9.0, 0.70, 1.0, 1.0});  // rejected
  t.add_row({1, 5.0, 0.005, nan, 2.0, 0.2, 5.2, 0, nan, 9.0, 0.25, 1.0, 1.0});  // deviatoric
  const nlohmann::json summary = nlohmann::json::parse(R"({
    "cracks_total": 0, "cracks_by_mode": {"tensile": 0, "compressive": 0, "shear": 0},
    "specimen": {"bonds": 10}, "segments": [{"end_strain": [0, 0, 0.004]},
    {"end_strain": [0, 0, 0.005]}], "probes": {"count": 5, "wall_seconds_mean": 1},
    "path_seconds": 1})");
  const gv::Measurements m = gv::stress_path_measurements(t, summary);
  EXPECT_NEAR(m.at("k_dynamic_affine_deviation"), 8.0, 1e-12);  // stage 3: 9 / 1
  EXPECT_NEAR(m.at("g_affine_over_dynamic_min"), 1.0 / 9.0, 1e-12);
  t = grainwave::results::StageTable(t.columns());
  t.add_row({0, 1.0, 0.001, 1.0, nan, nan, 5.0, 0, 2.0, 1.0, 0.25, 2.5, 1.5});
  t.add_row({0, 2.0, 0.002, 1.2, nan, nan, 5.1, 0, 3.0, 1.2, 0.25, 2.4, 1.5});
  const gv::Measurements two = gv::stress_path_measurements(t, summary);
  EXPECT_NEAR(two.at("k_dynamic_affine_deviation"), 0.25, 1e-12);
  EXPECT_NEAR(two.at("g_affine_over_dynamic_min"), 1.25, 1e-12);
}
