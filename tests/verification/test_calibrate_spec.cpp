// The calibration spec (verification/calibrate_spec.hpp): parameters in SI with the unit the
// case-file reader reads their key in, targets per test and quantity, the optimiser's settings,
// each evaluation's runs with the parameters written exactly; and every mistake refused before
// anything runs, at its file, line and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "verification/calibrate_spec.hpp"

namespace gv = grainwave::verification;
namespace fs = std::filesystem;

namespace {

const std::string kCase =
    "    case:\n"
    "      specimen: {count: 200, porosity: 0.46, seed: 5}\n"
    "      law: {name: li-fjaer}\n"
    "      path: {type: triaxial, stress: 1 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,\n"
    "             until_strain: 0.003}\n"
    "      numerics: {strain_measure: plates}\n";

// Lines: 1 calibrate, 2 parameters, 3 law.C, 4 law.f_b, 5 targets, 6 low, 7-12 case,
// 13 overrides, 14 peak, 15 E50, 16 high, 17-22 case, 23 overrides, 24 peak.
std::string spec_text(const std::string& extra = "",
                      const std::string& peak_low = "peak_axial_stress") {
  return "calibrate: tiny\n"
         "parameters:\n"
         "  law.C: {start: 6 MPa, min: 2 MPa, max: 20 MPa}\n"
         "  law.f_b: {start: 0.8, min: 0.3, max: 1.5}\n"
         "targets:\n"
         "  low:\n" +
         kCase +
         "    overrides: {path.stress: 2 MPa}\n"
         "    " +
         peak_low +
         ": {value: 23 MPa, sigma: 2.5 MPa}\n"
         "    E50: {value: 5.5 GPa, sigma: 1.5 GPa}\n"
         "  high:\n" +
         kCase +
         "    overrides: {path.stress: 15 MPa}\n"
         "    peak_axial_stress: {value: 60 MPa, sigma: 8 MPa}\n" +
         extra;
}

std::string error_of(const std::string& text, const std::string& file = "cal.yaml") {
  try {
    (void)gv::parse_calibrate_spec(text, file);
  } catch (const gv::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(CalibrateSpec, ReadsParametersTargetsAndOptimiser) {
  const gv::CalibrateSpec s = gv::parse_calibrate_spec(
      spec_text("optimiser: {method: dogleg, max_evaluations: 30, fd_step: 0.1}\n"), "cal.yaml");
  EXPECT_EQ(s.name, "tiny");
  ASSERT_EQ(s.parameters.size(), 2u);
  EXPECT_EQ(s.parameters[0].key.key, "law.C");
  EXPECT_EQ(s.parameters[0].key.si_unit, "Pa");
  EXPECT_EQ(s.parameters[0].start, 6e6);
  EXPECT_EQ(s.parameters[0].lo, 2e6);
  EXPECT_EQ(s.parameters[0].hi, 20e6);
  EXPECT_EQ(s.parameters[1].key.si_unit, "1");
  EXPECT_EQ(s.parameters[1].start, 0.8);
  ASSERT_EQ(s.tests.size(), 2u);
  EXPECT_EQ(s.tests[0].name, "low");
  ASSERT_EQ(s.targets.size(), 3u);
  EXPECT_EQ(s.targets[0].label, "low.peak_axial_stress");
  EXPECT_EQ(s.targets[0].value, 23e6);
  EXPECT_EQ(s.targets[0].sigma, 2.5e6);
  EXPECT_EQ(s.targets[0].si_unit, "Pa");
  EXPECT_EQ(s.targets[1].label, "low.E50");
  EXPECT_EQ(s.targets[1].value, 5.5e9);
  EXPECT_EQ(s.targets[2].label, "high.peak_axial_stress");
  EXPECT_EQ(s.targets[2].test, 1u);
  EXPECT_EQ(s.method_name, "dogleg");
  EXPECT_EQ(s.optimiser.max_evaluations, 30);
  EXPECT_EQ(s.optimiser.fd_step, 0.1);
  EXPECT_EQ(s.optimiser.xtol, 1e-3);  // the default
}

// The values go into each test's case in SI with every digit: the run's case reads back the
// very double the optimiser asked for.
TEST(CalibrateSpec, RunsCarryTheParametersExactly) {
  const gv::CalibrateSpec s = gv::parse_calibrate_spec(spec_text(), "cal.yaml");
  const double c = 4500000.000000001, fb = 0.1 + 0.2;  // neither short in decimal
  const auto runs = s.runs_at({c, fb}, "eval-0007");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].name, "eval-0007/low");
  EXPECT_EQ(runs[1].name, "eval-0007/high");
  EXPECT_NE(runs[0].case_yaml.find("name: low"), std::string::npos) << runs[0].case_yaml;
  EXPECT_NE(runs[0].case_yaml.find("stress: 2 MPa"), std::string::npos) << runs[0].case_yaml;
  EXPECT_NE(runs[1].case_yaml.find("stress: 15 MPa"), std::string::npos) << runs[1].case_yaml;
  EXPECT_EQ(s.parameters[0].key.in_si(s.parameters[0].case_value(c)), c);
  EXPECT_EQ(s.parameters[1].key.in_si(s.parameters[1].case_value(fb)), fb);
  EXPECT_NE(runs[0].case_yaml.find("C: " + s.parameters[0].case_value(c)), std::string::npos)
      << runs[0].case_yaml;
}

TEST(CalibrateSpec, UnknownQuantityListsTheAllowedNames) {
  const std::string e = error_of(spec_text("", "peak_stress"));
  EXPECT_NE(e.find("cal.yaml:14: key 'targets.low.peak_stress': not a quantity"), std::string::npos)
      << e;
  EXPECT_NE(e.find("allowed quantities: peak_axial_stress, peak_differential_stress, "
                   "peak_axial_strain, E50, nu50, cracks_total"),
            std::string::npos)
      << e;
}

TEST(CalibrateSpec, RefusesBadValuesAtTheirLines) {
  auto with_c = [](const std::string& c) {
    std::string t = spec_text();
    t.replace(t.find("  law.C: {start: 6 MPa, min: 2 MPa, max: 20 MPa}"),
              std::string("  law.C: {start: 6 MPa, min: 2 MPa, max: 20 MPa}").size(), c);
    return t;
  };
  std::string e = error_of(with_c("  law.C: {start: 6 mm, min: 2 MPa, max: 20 MPa}"));
  EXPECT_NE(e.find("cal.yaml:3: key 'law.C': unknown pressure unit 'mm'"), std::string::npos) << e;
  e = error_of(with_c("  law.C: {start: 1 MPa, min: 2 MPa, max: 20 MPa}"));
  EXPECT_NE(e.find("cal.yaml:3: key 'parameters.law.C': needs min < start < max"),
            std::string::npos)
      << e;
  e = error_of(with_c("  law.C: {start: 6 MPa, min: -2 MPa, max: 20 MPa}"));
  EXPECT_NE(e.find("cal.yaml:3: key 'law.C': "), std::string::npos) << e;  // the reader's bound
  e = error_of(with_c("  law.name: {start: a, min: b, max: c}"));
  EXPECT_NE(e.find("cal.yaml:3: key 'law.name': "), std::string::npos) << e;
  e = error_of(with_c("  law.C: {start: 6 MPa, min: 2 MPa}"));
  EXPECT_NE(e.find("cal.yaml:3: key 'parameters.law.C.max': "), std::string::npos) << e;
  e = error_of(with_c("  law.C: {start: 6 MPa, min: 2 MPa, max: 20 MPa, step: 1 MPa}"));
  EXPECT_NE(e.find("cal.yaml:3: key 'parameters.law.C.step': unknown key"), std::string::npos) << e;
  e =
      error_of(with_c("  numerics.local_damping: {start: 0.7, min: 0.1, max: 0.9}\n"
                      "  law.s_c: {start: 150 MPa, min: 50 MPa, max: 400 MPa}\n"
                      "  law.C: {start: 6 MPa, min: 2 MPa, max: 20 MPa}"));
  EXPECT_NE(e.find("3 targets cannot determine 4 parameters"), std::string::npos) << e;
}

TEST(CalibrateSpec, RefusesBadTargetsAndOptimiserSettings) {
  std::string t = spec_text();
  t.replace(t.find("sigma: 2.5 MPa"), 14, "sigma: 0 MPa");
  std::string e = error_of(t);
  EXPECT_NE(e.find("cal.yaml:14: key 'targets.low.peak_axial_stress.sigma': "), std::string::npos)
      << e;
  t = spec_text();
  t.replace(t.find("{path.stress: 2 MPa}"), 20, "{law.C: 9 MPa}");
  e = error_of(t);
  EXPECT_NE(e.find("cal.yaml:13: key 'targets.low.overrides.law.C': a fitted parameter"),
            std::string::npos)
      << e;
  t = spec_text();
  t.replace(t.find("{path.stress: 2 MPa}"), 20, "{path.stress: 2 mm}");
  e = error_of(t);
  EXPECT_NE(e.find("cal.yaml:13: key 'path.stress': "), std::string::npos) << e;
  e = error_of(spec_text("optimiser: {method: simplex}\n"));
  EXPECT_NE(e.find("cal.yaml:25: key 'optimiser.method': "), std::string::npos) << e;
  EXPECT_NE(e.find("levenberg-marquardt"), std::string::npos) << e;
  e = error_of(spec_text("optimiser: {max_evaluations: 2}\n"));
  EXPECT_NE(e.find("cal.yaml:25: key 'optimiser.max_evaluations': 2 cannot hold"),
            std::string::npos)
      << e;
  e = error_of(spec_text("optimiser: {fd_step: 0.7}\n"));
  EXPECT_NE(e.find("cal.yaml:25: key 'optimiser.fd_step': "), std::string::npos) << e;
  e = error_of(spec_text("optimizer: {fd_step: 0.1}\n"));
  EXPECT_NE(e.find("cal.yaml:25: key 'optimizer': unknown key; did you mean 'optimiser'?"),
            std::string::npos)
      << e;
}

// Targets in their own file, relative to the spec: its errors at its own lines.
TEST(CalibrateSpec, TargetsFromAFileAreReportedAtThatFilesLines) {
  const fs::path dir = fs::temp_directory_path() / "grainwave_calibrate_spec_targets";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string spec = spec_text();
  const std::string targets = spec.substr(spec.find("targets:\n"));
  spec = spec.substr(0, spec.find("targets:\n")) + "targets: targets.yaml\n";
  std::ofstream(dir / "targets.yaml") << targets;
  std::ofstream(dir / "cal.yaml") << spec;
  const gv::CalibrateSpec s = gv::load_calibrate_spec((dir / "cal.yaml").string());
  EXPECT_EQ(s.targets.size(), 3u);
  EXPECT_EQ(s.targets_file, (dir / "targets.yaml").string());
  std::string bad = targets;
  bad.replace(bad.find("E50:"), 4, "E_50:");
  std::ofstream(dir / "targets.yaml") << bad;
  const std::string e = error_of(spec, (dir / "cal.yaml").string());
  EXPECT_NE(
      e.find((dir / "targets.yaml").string() + ":11: key 'targets.low.E_50': not a "
                                               "quantity of the summary; did you mean 'E50'?"),
      std::string::npos)
      << e;
  spec.replace(spec.find("targets.yaml"), 12, "missing.yaml");
  EXPECT_NE(error_of(spec, (dir / "cal.yaml").string()).find("no such targets file"),
            std::string::npos);
  fs::remove_all(dir);
}
