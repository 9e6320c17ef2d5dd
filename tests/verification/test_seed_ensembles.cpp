// Seed ensembles (suite.hpp expand_seed_ensembles, decide_on_ensembles): cases with a generated
// specimen run on N specimens and their checks are decided on the members together.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "verification/suite.hpp"

namespace gv = grainwave::verification;
namespace fs = std::filesystem;

namespace {

const char* kSuite = R"(suite: seeded
description: one specimen case and one exact case
cases:
  - name: pack
    kind: stress-path
    case:
      name: pack
      specimen: {count: 200, porosity: 0.42, seed: 7}
      law: {name: hertz-mindlin, youngs_modulus: 70 GPa, poisson_ratio: 0.2}
      path: {type: hydrostatic, stress: 1 MPa, stress_rate: 1000 MPa/s}
      numerics: {strain_measure: plates}
    checks:
      - id: pack.bonds
        category: software
        quantity: bonds
        at_least: 0
        detail: a bond count
  - name: loops
    kind: contact-loops
    steps_per_segment: 200
    checks:
      - id: loops.normal
        category: software
        quantity: max_normal_force_error
        at_most: 0.05
        detail: coarse steps, loose bound
)";

gv::Suite tiny() {
  return gv::parse_suite(gv::ConfigSection::load_string(kSuite, "seeded.yaml"));
}

grainwave::results::Check member(const std::string& id, const std::string& name, double measured) {
  grainwave::results::Check c;
  c.id = id;
  c.case_name = name;
  c.quantity = "q";
  c.measured = measured;
  c.expected = 1.05;
  c.kind = grainwave::results::Check::Kind::at_least;
  c.detail = "d";
  return c;
}

}  // namespace

TEST(SeedEnsembles, SpecimenCasesBecomeMembersWithConsecutiveSeeds) {
  const gv::Suite s = gv::expand_seed_ensembles(tiny(), 3);
  ASSERT_EQ(s.cases.size(), 4u);
  EXPECT_EQ(s.seeds, 3);
  for (int k = 0; k < 3; ++k) {
    const gv::SuiteCase& m = s.cases[k];
    EXPECT_EQ(m.name, "pack.seed" + std::to_string(7 + k));
    EXPECT_EQ(m.ensemble_of, "pack");
    EXPECT_EQ(YAML::Load(m.config_text)["case"]["specimen"]["seed"].as<int>(), 7 + k);
  }
  EXPECT_EQ(s.cases[3].name, "loops");  // an exact case runs once
  EXPECT_TRUE(s.cases[3].ensemble_of.empty());
  EXPECT_EQ(gv::expand_seed_ensembles(tiny(), 1).cases.size(), 2u);
}

// Three members at_least 1.05: 1.0, 1.2, 1.1. The mean (1.1) passes; the 95 % interval of the
// mean, 1.1 ± t(0.975, 2) 0.1/sqrt(3) = [0.852, 1.348], does not lie above 1.05.
TEST(SeedEnsembles, TheEnsembleDecidesAndTheMembersAreListed) {
  gv::Suite s = gv::expand_seed_ensembles(tiny(), 3);
  const std::vector<grainwave::results::Check> rows{
      member("pack.bonds", "pack.seed7", 1.0), member("pack.bonds", "pack.seed8", 1.2),
      member("pack.bonds", "pack.seed9", 1.1), member("loops.normal", "loops", 0.01)};
  std::vector<grainwave::results::Check> out = gv::decide_on_ensembles(rows, s);
  ASSERT_EQ(out.size(), 5u);
  const grainwave::results::Check& e = out[0];
  ASSERT_TRUE(e.ensemble);
  EXPECT_EQ(e.case_name, "pack");
  EXPECT_TRUE(e.gating);
  EXPECT_DOUBLE_EQ(e.measured, 1.1);
  EXPECT_NEAR(e.ensemble->sd, 0.1, 1e-12);
  EXPECT_NEAR(e.ensemble->low, 1.1 - 4.302652729911275 * 0.1 / std::sqrt(3.0), 1e-9);
  EXPECT_TRUE(e.pass());
  for (int k = 1; k <= 3; ++k) EXPECT_FALSE(out[k].gating) << k;
  EXPECT_FALSE(out[1].pass());  // 1.0 alone fails, and does not decide
  EXPECT_TRUE(out[4].gating);   // the exact case's check as it was
  EXPECT_FALSE(out[4].ensemble);

  for (int k = 0; k < 3; ++k)
    s.cases[k].checks[0].ensemble_rule = grainwave::results::Check::Ensemble::Rule::interval;
  out = gv::decide_on_ensembles(rows, s);
  EXPECT_FALSE(out[0].pass());

  // A member that measured nothing fails the ensemble.
  std::vector<grainwave::results::Check> with_nan = rows;
  with_nan[1].measured = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 3; ++k)
    s.cases[k].checks[0].ensemble_rule = grainwave::results::Check::Ensemble::Rule::mean;
  EXPECT_FALSE(gv::decide_on_ensembles(with_nan, s)[0].pass());
}

TEST(SeedEnsembles, EnsembleChecksRoundTripThroughChecksJson) {
  const gv::Suite s = gv::expand_seed_ensembles(tiny(), 3);
  const std::vector<grainwave::results::Check> out = gv::decide_on_ensembles(
      {member("pack.bonds", "pack.seed7", 1.0), member("pack.bonds", "pack.seed8", 1.2),
       member("pack.bonds", "pack.seed9", 1.1)},
      s);
  const fs::path file = fs::path(::testing::TempDir()) / "ensemble-checks.json";
  grainwave::results::write_checks(file, out);
  const std::vector<grainwave::results::Check> back = grainwave::results::read_checks(file);
  ASSERT_EQ(back.size(), out.size());
  ASSERT_TRUE(back[0].ensemble);
  EXPECT_EQ(back[0].ensemble->values, out[0].ensemble->values);
  EXPECT_EQ(back[0].ensemble->members, out[0].ensemble->members);
  EXPECT_EQ(back[0].ensemble->low, out[0].ensemble->low);
  EXPECT_FALSE(back[1].gating);
  EXPECT_EQ(back[0].pass(), out[0].pass());
}

// The whole run: three specimens, one folder each, the ensemble check from their measurements.
TEST(SeedEnsembles, ASuiteRunsEachSpecimenAndDecidesOnTheEnsemble) {
  const fs::path out = fs::path(::testing::TempDir()) / "seed-ensemble-run";
  fs::remove_all(out);
  gv::SuiteOptions options{out, 2, false, false};
  options.seeds = 3;
  const gv::SuiteResult r = gv::run_suite(tiny(), options);
  for (const char* m : {"pack.seed7", "pack.seed8", "pack.seed9", "loops"})
    EXPECT_TRUE(fs::exists(out / m / "case.json")) << m;
  ASSERT_GE(r.checks.size(), 5u);
  const grainwave::results::Check& e = r.checks[0];
  ASSERT_TRUE(e.ensemble);
  double sum = 0.0;
  for (int k = 1; k <= 3; ++k) {
    EXPECT_EQ(r.checks[k].measured, e.ensemble->values[k - 1]);
    sum += r.checks[k].measured;
  }
  EXPECT_DOUBLE_EQ(e.measured, sum / 3.0);
  std::ifstream in(out / "manifest.json");
  EXPECT_EQ(nlohmann::json::parse(in).at("seeds").get<int>(), 3);
}
