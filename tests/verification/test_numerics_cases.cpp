// The numerics case kinds of cross-check 10 (rate-check, probe-invariance, energy-balance): each
// runs through parse_suite / run_suite on a 200-element specimen, its quantities are sane, and bad
// input is refused before anything runs, naming file, line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "results/results_folder.hpp"
#include "suite_test_support.hpp"
#include "verification/suite.hpp"

namespace gv = grainwave::verification;
namespace fs = std::filesystem;

namespace {

const std::string kSpecimen =
    "{count: 200, porosity: 0.45, seed: 1, genesis: {unbalanced_force_ratio: 0.02}";

// Each test's own suite folder (ctest runs the tests of this file in parallel processes),
// removed before and after.
fs::path suite_folder() {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  return fs::temp_directory_path() /
         (std::string("grainwave-test-numerics-") + test->test_suite_name() + "-" + test->name());
}

class NumericsCase : public ::testing::Test {
 protected:
  void SetUp() override { fs::remove_all(suite_folder()); }
  void TearDown() override { fs::remove_all(suite_folder()); }
};

gv::CaseResult run_one(const std::string& text) {
  const gv::Suite suite = gv::parse_suite(gv::ConfigSection::load_string(text, "s.yaml"));
  gv::SuiteResult r = gv::run_suite(suite, gv::SuiteOptions{suite_folder(), 1, false, false});
  EXPECT_EQ(r.cases.size(), 1u);
  for (const grainwave::results::Check& c : r.checks)
    EXPECT_TRUE(c.pass()) << c.id << ": " << c.measured;
  return r.cases.at(0);
}

const std::string kRateSuite = R"(suite: t
cases:
  - name: rate
    kind: rate-check
    case:
      name: rate
      specimen: )" + kSpecimen +
                               R"(}
      path: {type: triaxial, stress: 5 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.003}
      stages: {every_strain: 0.001}
      numerics: {scaled_timestep: 1 us, moduli_strain_window: 0.0005, strain_measure: plates}
      strain_slice: {nx: 0}
    rate_factor: 0.5
    checks:
      - {id: r.i, category: software, quantity: inertial_number, at_most: 1e-3, detail: quasi-static}
)";

const std::string kProbeSuite = R"(suite: t
cases:
  - name: probes
    kind: probe-invariance
    case:
      name: probes
      specimen: )" + kSpecimen + R"(}
      path: {type: triaxial, stress: 2 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.002}
      stages: {every_strain: 0.001}
      numerics: {scaled_timestep: 1 us, strain_measure: plates}
      probes: {every: 1, axes: z}
    checks:
      - {id: p.hash, category: software, quantity: final_hash_mismatch, equals: 0, absolute: 0, detail: same end}
      - {id: p.stages, category: software, quantity: stage_stress_mismatches, equals: 0, absolute: 0, detail: same}
      - {id: p.record, category: software, quantity: record_mismatches, equals: 0, absolute: 0, detail: same}
)";

// Hertz–Mindlin plates: the stiff linear platens do not settle this loose pack under density
// scaling (the quick suite's energy-balance case says why).
const std::string kEnergySuite = R"(suite: t
cases:
  - name: energy
    kind: energy-balance
    case:
      name: energy
      specimen: )" + kSpecimen + R"(, bonds: false}
      law: {name: hertz-mindlin, youngs_modulus: 90.2 GPa, poisson_ratio: 0.1,
            friction_coefficient: 0.3, restitution: 0.5}
      wall_law: {name: hertz-mindlin}
      path: {type: triaxial, stress: 2 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.004}
      stages: {every_strain: 0.001}
      numerics: {scaled_timestep: 1 us, strain_measure: plates}
    checks:
      - {id: e.balance, category: software, quantity: energy_balance_error, at_most: 0.01, detail: closes}
)";

}  // namespace

TEST_F(NumericsCase, RateCheckRunsBothRatesAndReportsTheirInertialNumbers) {
  const gv::CaseResult r = run_one(kRateSuite);
  ASSERT_TRUE(r.completed) << r.error;
  const gv::Measurements& m = r.measurements;
  // Above the confinement at both rates, and the slow run really ran at half the rate.
  EXPECT_GT(m.at("peak_axial_stress_MPa"), 5.0);
  EXPECT_GT(m.at("peak_axial_stress_slow_MPa"), 5.0);
  EXPECT_NEAR(m.at("strain_rate_slow_per_s") / m.at("strain_rate_per_s"), 0.5, 0.02);
  // I = ε̇ d̄ sqrt(ρ/σ_m): half the rate, half the number (σ_m nearly the same).
  EXPECT_NEAR(m.at("inertial_number_slow") / m.at("inertial_number"), 0.5, 0.05);
  EXPECT_GT(m.at("inertial_number"), 0.0);
  EXPECT_NEAR(m.at("peak_change"),
              std::abs(m.at("peak_axial_stress_MPa") - m.at("peak_axial_stress_slow_MPa")) /
                  m.at("peak_axial_stress_slow_MPa"),
              1e-12);
  // Stage stresses differ by at most the peak itself, and the difference is measured.
  EXPECT_GE(m.at("stress_at_strain_change"), 0.0);
  EXPECT_LT(m.at("stress_at_strain_change"), 1.0);
  EXPECT_TRUE(fs::exists(suite_folder() / "rate" / "rate-1" / "stages.csv"));
  EXPECT_TRUE(fs::exists(suite_folder() / "rate" / "rate-0.5" / "record.csv"));
}

TEST_F(NumericsCase, RateCheckRefusesAPathWithoutAStrainControlledEnd) {
  const std::string text =
      gv::testing::replace(kRateSuite,
                           "{type: triaxial, stress: 5 MPa, stress_rate: 1000 MPa/s, strain_rate: "
                           "0.4 /s,\n             until_strain: 0.003}",
                           "{type: hydrostatic, stress: 5 MPa, stress_rate: 1000 MPa/s}");
  const std::string error = gv::testing::error_of(text);
  EXPECT_NE(error.find("s.yaml:"), std::string::npos) << error;
  EXPECT_NE(error.find("cases.0.case"), std::string::npos) << error;
  EXPECT_NE(error.find("strain-controlled"), std::string::npos) << error;
}

TEST_F(NumericsCase, ProbeInvarianceProbedAndUnprobedPathsAreBitwiseEqual) {
  const gv::CaseResult r = run_one(kProbeSuite);
  ASSERT_TRUE(r.completed) << r.error;
  const gv::Measurements& m = r.measurements;
  EXPECT_EQ(m.at("final_hash_mismatch"), 0.0);
  EXPECT_EQ(m.at("stage_stress_mismatches"), 0.0);
  EXPECT_EQ(m.at("record_mismatches"), 0.0);
  EXPECT_EQ(m.at("restore_mismatches"), 0.0);
  // Probes fired at the stages (P and two S pulses each) and reached the receivers.
  EXPECT_GE(m.at("probes"), 2.0);
  EXPECT_EQ(m.at("pulses"), 3.0 * m.at("probes"));
  EXPECT_GT(m.at("pulses_arrived"), 0.0);
  EXPECT_GE(m.at("stages"), m.at("probes"));
  EXPECT_GT(m.at("steps"), 0.0);
}

TEST_F(NumericsCase, ProbeInvarianceRefusesACaseWithoutProbes) {
  const std::string text =
      gv::testing::replace(kProbeSuite, "      probes: {every: 1, axes: z}\n", "");
  const std::string error = gv::testing::error_of(text);
  EXPECT_NE(error.find("cases.0.case"), std::string::npos) << error;
  EXPECT_NE(error.find("probes"), std::string::npos) << error;
}

TEST_F(NumericsCase, EnergyBalanceHertzMindlinPackBalancesItsBoundaryWork) {
  const gv::CaseResult r = run_one(kEnergySuite);
  ASSERT_TRUE(r.completed) << r.error;
  const gv::Measurements& m = r.measurements;
  // The walls compress the pack: positive work, stored and dissipated.
  EXPECT_GT(m.at("boundary_work_J"), 0.0);
  EXPECT_GT(m.at("elastic_change_J"), 0.0);
  EXPECT_GT(m.at("friction_J"), 0.0);
  EXPECT_GT(m.at("viscous_J"), 0.0);
  EXPECT_GT(m.at("damping_J"), 0.0);
  const double sum = m.at("kinetic_change_J") + m.at("elastic_change_J") + m.at("damping_J") +
                     m.at("friction_J") + m.at("viscous_J");
  // The density scaling's mass changes add kinetic energy without work (EnergyBudget::
  // mass_scaling): a source on the work's side, small but not zero here.
  const double supplied = m.at("boundary_work_J") + m.at("mass_scaling_J");
  EXPECT_NE(m.at("mass_scaling_J"), 0.0);
  EXPECT_NEAR(m.at("energy_balance_error"), std::abs(supplied - sum) / m.at("boundary_work_J"),
              1e-12);
  EXPECT_LT(m.at("energy_balance_error"), 0.01);
  EXPECT_GE(m.at("energy_balance_error_max"), m.at("energy_balance_error"));
  EXPECT_NEAR(m.at("friction_fraction"), m.at("friction_J") / m.at("boundary_work_J"), 1e-12);
  EXPECT_NEAR(m.at("mass_scaling_fraction"), m.at("mass_scaling_J") / m.at("boundary_work_J"),
              1e-12);
}

TEST_F(NumericsCase, EnergyBalanceLiFjaerSpecimenBalancesWithPlasticAndBondFailureTerms) {
  const std::string text = gv::testing::replace(
      gv::testing::replace(kEnergySuite,
                           "{name: hertz-mindlin, youngs_modulus: 90.2 GPa, poisson_ratio: 0.1,\n"
                           "            friction_coefficient: 0.3, restitution: 0.5}",
                           "{name: li-fjaer}"),
      ", bonds: false}", "}");
  const gv::CaseResult r =
      run_one(gv::testing::replace(gv::testing::replace(text, "stress: 2 MPa", "stress: 5 MPa"),
                                   "until_strain: 0.004", "until_strain: 0.012"));
  ASSERT_TRUE(r.completed) << r.error;
  const gv::Measurements& m = r.measurements;
  EXPECT_GT(m.at("cracks"), 0.0);
  EXPECT_GT(m.at("plastic_J"), 0.0);
  EXPECT_NE(m.at("bond_failure_J"), 0.0);
  EXPECT_GT(m.at("elastic_change_J"), 0.0);
  EXPECT_LT(m.at("energy_balance_error"), 0.01);
}
