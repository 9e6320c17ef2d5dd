// The exact lattice case kinds (lattice-waves, lattice-hydrostatic, lattice-scaling) run from YAML
// through parse_suite / run_suite: their checks pass, their tables are written and say what the
// physics says (K_static/K_dynamic = 1 − p_b, V ∝ σ^{1/6} and σ^{1/4}, stresses as asked), and
// bad keys are refused with file, line and key before anything runs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "results/results_folder.hpp"
#include "verification/suite.hpp"

namespace gv = grainwave::verification;
namespace fs = std::filesystem;

namespace {

const char* kHydrostatic = R"(suite: lattice-test
cases:
  - name: bonded
    kind: lattice-hydrostatic
    law: li-fjaer-bonded
    pressure: 15 MPa
    load_steps: 2000
    checks:
      - {id: b.p, category: software, quantity: pressure_relative_error, at_most: 1e-9, detail: exact path}
      - {id: b.ks, category: software, quantity: k_static_relative_error, at_most: 1e-4, detail: loading tangent}
      - {id: b.kd, category: software, quantity: k_dynamic_relative_error, at_most: 1e-5, detail: unloading tangent}
      - {id: b.f, category: software, quantity: bond_failures, at_most: 0, detail: no failure}
  - name: unbonded
    kind: lattice-hydrostatic
    law: li-fjaer-unbonded
    pressure: 5 MPa
    load_steps: 2000
    law_parameters:
      p_c: 0.3 1/N
    checks:
      - {id: u.p, category: software, quantity: pressure_relative_error, at_most: 2e-3, detail: explicit eq 3}
      - {id: u.ks, category: software, quantity: k_static_relative_error, at_most: 1e-4, detail: loading tangent}
      - {id: u.kd, category: software, quantity: k_dynamic_relative_error, at_most: 1e-5, detail: unloading tangent}
  - name: hertz
    kind: lattice-hydrostatic
    law: hertz-mindlin
    youngs_modulus: 70 GPa
    pressure: 15 MPa
    checks:
      - {id: h.kd, category: software, quantity: k_dynamic_relative_error, at_most: 1e-5, detail: unloading tangent}
      - {id: h.ks, category: software, quantity: k_static_relative_error, at_most: 1e-4, detail: elastic}
)";

const char* kScaling = R"(suite: scaling-test
cases:
  - name: hertz
    kind: lattice-scaling
    law: hertz-mindlin
    youngs_modulus: 70 GPa
    stresses: [1 MPa, 3 MPa, 10 MPa, 30 MPa]
    checks:
      - {id: h.vp, category: software, quantity: exponent_error, at_most: 0.005, detail: Vp exponent 1/6}
      - {id: h.vs, category: software, quantity: vs_exponent_error, at_most: 0.005, detail: Vs exponent 1/6}
      - {id: h.k, category: software, quantity: k_exponent_error, at_most: 0.01, detail: K exponent 1/3}
      - {id: h.v, category: software, quantity: max_velocity_relative_error, at_most: 0.005, detail: docs/theory.md f}
  - name: power-2
    kind: lattice-scaling
    law: power-2
    stresses: [1 MPa, 3 MPa, 10 MPa, 30 MPa]
    checks:
      - {id: p.vp, category: software, quantity: exponent_error, at_most: 0.005, detail: Vp exponent 1/4}
      - {id: p.k, category: software, quantity: k_exponent_error, at_most: 0.01, detail: K exponent 1/2}
)";

const char* kWaves = R"(suite: waves-test
cases:
  - name: p
    kind: lattice-waves
    cells: [55, 2, 2]
    frequency_ratio: 0.1
    transmitter_plane: 40
    receiver_plane: 70
    checks:
      - {id: w.vp, category: software, quantity: vp_relative_error, at_most: 0.01, detail: first peak within 1 %}
      - {id: w.th, category: software, quantity: vp_relative_error_threshold, at_most: 0.01, detail: onset pick}
      - {id: w.d, category: software, quantity: distance_planes, equals: 30, absolute: 1e-6, detail: 30 planes}
)";

gv::SuiteResult run(const char* text, const std::string& folder) {
  const gv::Suite suite = gv::parse_suite(gv::ConfigSection::load_string(text, "s.yaml"));
  const fs::path out = fs::path(::testing::TempDir()) / folder;
  fs::remove_all(out);
  return gv::run_suite(suite, gv::SuiteOptions{out, 2, false, false});
}

void expect_all_pass(const gv::SuiteResult& r) {
  for (const auto& c : r.cases) EXPECT_TRUE(c.completed) << c.name << ": " << c.error;
  for (const auto& c : r.checks)
    EXPECT_TRUE(c.pass()) << c.id << ": measured " << c.measured << ", " << c.expectation();
}

std::string error_of(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  try {
    gv::parse_suite(gv::ConfigSection::load_string(text, "s.yaml"));
  } catch (const gv::ConfigError& e) {
    return e.what();
  }
  return "";
}

double slope(const std::vector<double>& x, const std::vector<double>& y) {
  // Two-point slope between the ends: independent of the case's least-squares fit.
  return std::log(y.back() / y.front()) / std::log(x.back() / x.front());
}

}  // namespace

TEST(LatticeCases, HydrostaticLiFjaerAndHertzMatchTheExactModuli) {
  const gv::SuiteResult r = run(kHydrostatic, "lattice_hydrostatic");
  ASSERT_EQ(r.checks.size(), 9u);
  expect_all_pass(r);
  // Bonded, eq (7): K_static / K_dynamic = 1 − p_b = 0.7 (docs/theory.md §7.4 (g)).
  const fs::path out = fs::path(::testing::TempDir()) / "lattice_hydrostatic";
  const auto bonded = grainwave::results::StageTable::read(out / "bonded" / "moduli.csv");
  EXPECT_NEAR(bonded.column("K_static_GPa")[0] / bonded.column("K_dynamic_GPa")[0], 0.7, 1e-3);
  EXPECT_GE(bonded.column("sigma_m_MPa")[0], 15.0);
  const auto hertz = grainwave::results::StageTable::read(out / "hertz" / "moduli.csv");
  EXPECT_NEAR(hertz.column("K_static_GPa")[0] / hertz.column("K_dynamic_GPa")[0], 1.0, 1e-3);
  EXPECT_TRUE(fs::exists(out / "unbonded" / "loading.csv"));
}

TEST(LatticeCases, ScalingExponentsAreOneSixthAndOneQuarter) {
  const gv::SuiteResult r = run(kScaling, "lattice_scaling");
  ASSERT_EQ(r.checks.size(), 6u);
  expect_all_pass(r);
  const fs::path out = fs::path(::testing::TempDir()) / "lattice_scaling";
  for (const auto& [name, exponent] :
       {std::pair<std::string, double>{"hertz", 1.0 / 6.0}, {"power-2", 0.25}}) {
    const auto t = grainwave::results::StageTable::read(out / name / "scaling.csv");
    const auto sigma = t.column("sigma_m_MPa");
    ASSERT_EQ(sigma.size(), 4u);
    EXPECT_NEAR(sigma.front(), 1.0, 1e-6);  // the stresses asked for
    EXPECT_NEAR(sigma.back(), 30.0, 30e-6);
    EXPECT_NEAR(slope(sigma, t.column("Vp_m_s")), exponent, 0.005) << name;
    EXPECT_NEAR(slope(sigma, t.column("Vp_exact_m_s")), exponent, 0.005) << name;
  }
}

TEST(LatticeCases, WavesFirstPeakAndThresholdWithinOnePercent) {
  const gv::SuiteResult r = run(kWaves, "lattice_waves");
  ASSERT_EQ(r.checks.size(), 3u);
  expect_all_pass(r);
  const fs::path out = fs::path(::testing::TempDir()) / "lattice_waves" / "p";
  EXPECT_TRUE(fs::exists(out / "picks.csv"));
  EXPECT_FALSE(fs::is_empty(out / "traces"));
}

TEST(LatticeCases, BadKeysAreRefusedWithFileLineAndKey) {
  auto has = [](const std::string& error, const std::string& part) {
    return error.find(part) != std::string::npos;
  };
  std::string e = error_of(kHydrostatic, "load_steps: 2000", "load_step: 2000");
  EXPECT_TRUE(has(e, "s.yaml:7: key 'cases.0.load_step': unknown key")) << e;
  e = error_of(kHydrostatic, "pressure: 5 MPa", "pressure: 5 mm");
  EXPECT_TRUE(has(e, "s.yaml:16: key 'cases.1.pressure'")) << e;
  e = error_of(kHydrostatic, "law: li-fjaer-bonded", "law: linear");
  EXPECT_TRUE(has(e, "key 'cases.0.law'") && has(e, "li-fjaer-unbonded")) << e;
  e = error_of(kHydrostatic, "p_c: 0.3 1/N", "p_cc: 0.3 1/N");
  EXPECT_TRUE(has(e, "s.yaml:19: key 'cases.1.law_parameters.p_cc': unknown key")) << e;
  // Hertz parameters on a Li–Fjær case, Li–Fjær parameters on a Hertz case.
  e = error_of(kHydrostatic, "    law: li-fjaer-bonded\n",
               "    law: li-fjaer-bonded\n    youngs_modulus: 1 GPa\n");
  EXPECT_TRUE(has(e, "key 'cases.0.youngs_modulus': unknown key")) << e;
  // The power-2 law is elastic.
  e = error_of(kScaling, "    law: power-2\n",
               "    law: power-2\n    law_parameters:\n      p_b: 0.3\n");
  EXPECT_TRUE(has(e, "key 'cases.1.law_parameters.p_b'") && has(e, "elastic")) << e;
  e = error_of(kScaling, "[1 MPa, 3 MPa, 10 MPa, 30 MPa]\n    checks:\n      - {id: h.vp",
               "[1 MPa, 30 MPa, 10 MPa, 3 MPa]\n    checks:\n      - {id: h.vp");
  EXPECT_TRUE(has(e, "s.yaml:7: key 'cases.0.stresses'") && has(e, "increasing")) << e;
  e = error_of(kWaves, "frequency_ratio: 0.1", "frequency_ratio: 0.1\n    wave: q");
  EXPECT_TRUE(has(e, "key 'cases.0.wave'") && has(e, "p") && has(e, "s")) << e;
  // The receiver's half width is an S-wave key (a P shot's transducers span the section).
  e = error_of(kWaves, "frequency_ratio: 0.1", "frequency_ratio: 0.1\n    receiver_half_width: 1");
  EXPECT_TRUE(has(e, "key 'cases.0.receiver_half_width': unknown key")) << e;
  e = error_of(kWaves, "frequency_ratio: 0.1",
               "frequency_ratio: 0.1\n    wave: s\n    receiver_half_width: 1.5");
  EXPECT_TRUE(has(e, "key 'cases.0.receiver_half_width'")) << e;  // cells [55, 2, 2]: at most 1
  e = error_of(kWaves, "cells: [55, 2, 2]", "cells: [55, 2]");
  EXPECT_TRUE(has(e, "s.yaml:5: key 'cases.0.cells'")) << e;
  e = error_of(kWaves, "receiver_plane: 70", "receiver_plane: 30");
  EXPECT_TRUE(has(e, "key 'cases.0.receiver_plane'")) << e;
  e = error_of(kWaves, "quantity: distance_planes", "quantity: vt_relative_error");
  EXPECT_TRUE(has(e, "key 'cases.0.checks.2.quantity': unknown value 'vt_relative_error'")) << e;
}
