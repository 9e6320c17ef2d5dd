// Sweep specs (verification/sweep_spec.hpp): the runs they make, in which order, with which case
// files, and every mistake refused before anything runs, at the spec's line that makes it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "dem/contact/law_registry.hpp"
#include "verification/config.hpp"
#include "verification/sweep_spec.hpp"

namespace gv = grainwave::verification;
namespace fs = std::filesystem;

namespace {

// A small inline case; `parameters` follows it at the spec's top level (line 8 on).
std::string spec_text(const std::string& parameters) {
  return "sweep: small\n"
         "case:\n"
         "  specimen: {count: 200, porosity: 0.46, seed: 3}\n"
         "  law: {name: li-fjaer, s_c: 200 MPa}\n"
         "  path: {type: triaxial, stress: 1 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,\n"
         "         until_strain: 0.002}\n"
         "  numerics: {strain_measure: plates}\n" +
         parameters;
}

gv::SweepSpec parse(const std::string& parameters) {
  return gv::parse_sweep_spec(spec_text(parameters), "spec.yaml");
}

// The message of the ConfigError that parsing throws ("" if none).
std::string refusal(const std::string& parameters) {
  try {
    parse(parameters);
  } catch (const gv::ConfigError& e) {
    return e.what();
  }
  return "";
}

double s_c_of(const gv::CaseSpec& spec) {
  return std::get<grainwave::dem::LawChoice<grainwave::dem::LiFjaerLaw>>(spec.pair_law).params.s_c;
}

}  // namespace

TEST(SweepSpec, GridTimesSeedsInOrderWithTheOverridesRead) {
  const gv::SweepSpec s = parse("grid:\n  law.s_c: [100 MPa, 300 MPa]\nseeds: 2\n");
  ASSERT_EQ(s.runs.size(), 4u);
  const char* names[] = {"run-0001", "run-0002", "run-0003", "run-0004"};
  const double s_c[] = {100e6, 100e6, 300e6, 300e6};
  const std::uint64_t seeds[] = {3, 4, 3, 4};  // from the case's seed 3, innermost
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(s.runs[i].name, names[i]);
    EXPECT_EQ(s.runs[i].spec.name, names[i]);
    EXPECT_DOUBLE_EQ(s_c_of(s.runs[i].spec), s_c[i]) << names[i];
    EXPECT_EQ(s.runs[i].spec.genesis.seed, seeds[i]) << names[i];
  }
  EXPECT_EQ(s.runs[1].overrides.size(), 2u);
  EXPECT_EQ(s.runs[1].overrides[0].line, 9);  // the grid list's line
  EXPECT_NE(s.runs[2].case_yaml.find("300 MPa"), std::string::npos) << s.runs[2].case_yaml;
  ASSERT_EQ(s.keys.size(), 2u);
  EXPECT_EQ(s.keys[0].key, "law.s_c");
  EXPECT_EQ(s.keys[0].si_unit, "Pa");
  EXPECT_EQ(s.keys[0].base_value, "200 MPa");
  EXPECT_EQ(s.keys[1].key, "specimen.seed");
  EXPECT_EQ(s.keys[1].si_unit, "1");
}

TEST(SweepSpec, SetsCrossTheGridAndKeysTheyLeaveOutKeepTheBase) {
  const gv::SweepSpec s = parse(
      "sets:\n"
      "  - {law.s_t: 2.5 MPa, law.C: 4.5 MPa}\n"
      "  - {law.s_t: 10 MPa}\n"
      "grid:\n"
      "  path.stress: [2 MPa, 5 MPa]\n"
      "  path.stress_rate: [500 MPa/s]\n"
      "seeds: [11, 12]\n");
  ASSERT_EQ(s.runs.size(), 8u);  // 2 sets x 2 x 1 x 2 seeds
  EXPECT_DOUBLE_EQ(s.runs[0].spec.confining_stress, 2e6);
  EXPECT_DOUBLE_EQ(s.runs[2].spec.confining_stress, 5e6);
  EXPECT_EQ(s.runs[7].spec.genesis.seed, 12u);
  EXPECT_EQ(s.runs[7].overrides.size(), 4u);  // law.s_t, path.stress, stress_rate, seed
  const std::vector<std::string> keys{"law.s_t", "law.C", "path.stress", "path.stress_rate",
                                      "specimen.seed"};
  ASSERT_EQ(s.keys.size(), keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) EXPECT_EQ(s.keys[i].key, keys[i]);
  EXPECT_EQ(s.keys[3].si_unit, "Pa/s");
  EXPECT_DOUBLE_EQ(s.keys[3].in_si("500 MPa/s"), 5e8);
  EXPECT_EQ(s.keys[1].base_value, "");  // the reader's default
}

TEST(SweepSpec, NumericColumnsFollowTheKeysDimension) {
  const gv::SweepSpec s = parse(
      "grid:\n  path.strain_rate: [0.2 /s, 2e-4 /ms]\n  specimen.count: [200, 300]\n"
      "  specimen.radius_min: [0.40 mm]\n  law.gap_plasticity: [loaded_only, literal]\n");
  ASSERT_EQ(s.keys.size(), 4u);
  EXPECT_EQ(s.keys[0].si_unit, "1/s");
  EXPECT_DOUBLE_EQ(s.keys[0].in_si("2e-4 /ms"), 0.2);
  EXPECT_EQ(s.keys[1].si_unit, "1");
  EXPECT_DOUBLE_EQ(s.keys[1].in_si("300"), 300.0);
  EXPECT_EQ(s.keys[2].si_unit, "m");
  EXPECT_DOUBLE_EQ(s.keys[2].in_si("0.40 mm"), 0.4e-3);
  EXPECT_EQ(s.keys[3].si_unit, "");  // a choice: text only
  EXPECT_TRUE(std::isnan(s.keys[3].in_si("literal")));
}

TEST(SweepSpec, UnknownSpecKeyNamesTheAllowedOnes) {
  EXPECT_EQ(refusal("grid: {law.s_c: [1 MPa]}\nseed: 2\n"),
            "spec.yaml:9: key 'seed': unknown key; did you mean 'seeds'? allowed here: case, "
            "description, grid, seeds, sets, sweep");
}

TEST(SweepSpec, UnknownCaseKeyIsReportedAtTheSpecLineWithTheRun) {
  const std::string m = refusal("grid:\n  law.s_cc: [100 MPa]\n");
  EXPECT_EQ(
      m.rfind("spec.yaml:9: key 'law.s_cc': unknown key; did you mean 's_c'? allowed here: ", 0),
      0u)
      << m;
  EXPECT_NE(m.find("a_k"), std::string::npos) << m;  // the law's keys are listed
  EXPECT_TRUE(m.ends_with(" (run-0001: law.s_cc = 100 MPa)")) << m;
  EXPECT_EQ(refusal("grid:\n  lw.s_c: [100 MPa]\n")
                .rfind("spec.yaml:9: key 'lw': unknown key; "
                       "did you mean 'law'?",
                       0),
            0u);
}

TEST(SweepSpec, BadValueIsReportedAtItsOwnListItem) {
  EXPECT_EQ(refusal("grid:\n  law.s_c: [100 MPa,\n            200 mm]\n"),
            "spec.yaml:10: key 'law.s_c': unknown pressure unit 'mm' in '200 mm'; allowed: Pa, "
            "kPa, MPa, GPa, bar, psi, ksi (run-0002: law.s_c = 200 mm)");
  EXPECT_EQ(refusal("sets:\n  - {specimen.count: 200}\n  - {specimen.count: 1}\n"),
            "spec.yaml:10: key 'specimen.count': value 1 must be in [2, 10000000] (run-0002: "
            "specimen.count = 1)");
  EXPECT_EQ(refusal("grid:\n  path.type: [triaxal]\n"),
            "spec.yaml:9: key 'path.type': unknown value 'triaxal'; did you mean 'triaxial'? "
            "allowed: hydrostatic, triaxial, uniaxial-strain, general (run-0001: path.type = "
            "triaxal)");
}

TEST(SweepSpec, SpecMistakesAreRefusedWithTheirLine) {
  EXPECT_EQ(refusal("grid:\n  law.s_c: {a: 1}\n"),
            "spec.yaml:9: key 'grid.law.s_c': give a list of values, e.g. [100 MPa, 200 MPa]");
  EXPECT_EQ(refusal("grid:\n  law.s_c: [[1 MPa]]\n"),
            "spec.yaml:9: key 'grid.law.s_c': a value is one scalar as the case file takes it "
            "(e.g. 200 MPa, 0.45, true, hertz-mindlin), not a list or map");
  EXPECT_EQ(refusal("grid:\n  law..s_c: [1 MPa]\n"),
            "spec.yaml:9: key 'grid.law..s_c': not a case-file key: write its sections and key "
            "joined by '.', e.g. law.s_c, specimen.seed, path.segments.1.until_strain");
  EXPECT_EQ(refusal("grid:\n  name: [a, b]\n"),
            "spec.yaml:9: key 'grid.name': the run's name is its folder (run-0001, ...): not a "
            "sweep key");
  EXPECT_EQ(refusal("sets:\n  - {law.C: 1 MPa}\ngrid:\n  law.C: [2 MPa]\n"),
            "spec.yaml:11: key 'grid.law.C': also given in sets: give each key in grid or in "
            "sets, not both");
  EXPECT_EQ(refusal("grid:\n  specimen.seed: [1, 2]\nseeds: 2\n"),
            "spec.yaml:9: key 'grid.specimen.seed': the seeds are given by `seeds`: give them "
            "there or here, not both");
  EXPECT_EQ(refusal("seeds: [1, x]\n"),
            "spec.yaml:8: key 'seeds': 'x': a seed is a whole number in [0, 4611686018427387904]");
  EXPECT_EQ(refusal("description: nothing varies\n"),
            "spec.yaml:1: a sweep needs parameters: give grid, sets or seeds (allowed keys: "
            "sweep, description, case, grid, sets, seeds)");
  EXPECT_EQ(refusal("grid:\n  law.C: [1 MPa, 2 MPa, 3 MPa, 4 MPa, 5 MPa, 6 MPa, 7 MPa, 8 MPa, 9 "
                    "MPa, 10 MPa]\n  law.f_b: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, "
                    "1.5]\nseeds: 1000\n"),
            "spec.yaml:9: key 'grid': 110000 runs: a sweep has at most 100000");
  EXPECT_EQ(refusal("grid:\n  path.stress.x: [1 MPa]\n"),
            "spec.yaml:9: key 'path.stress.x': 'path.stress' holds a value in the case, not a "
            "section of keys");
}

TEST(SweepSpec, NameMustBeAFolderName) {
  std::string text = spec_text("seeds: 2\n");
  text.replace(0, text.find('\n'), "sweep: ../up");
  try {
    gv::parse_sweep_spec(text, "spec.yaml");
    FAIL() << "a name climbing out of results/ was accepted";
  } catch (const gv::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "spec.yaml:1: key 'sweep': the sweep's name names its results folder: '../up': a "
              "case name is a folder name: letters, digits, '.', '_' and '-' only, not starting "
              "with '.' or '-'");
  }
}

TEST(SweepSpec, ListItemsAreReachedByTheirIndex) {
  const std::string general =
      "sweep: general\n"
      "case:\n"
      "  specimen: {count: 200, porosity: 0.46}\n"
      "  path:\n"
      "    type: general\n"
      "    segments:\n"
      "      - {x: hold, y: hold, z: {strain_rate: 0.1 /s}, until_strain: 0.001}\n"
      "grid:\n"
      "  path.segments.0.until_strain: [0.002, 0.003]\n"
      "  path.segments.1.until_strain: [0.004]\n";
  try {
    gv::parse_sweep_spec(general, "g.yaml");
    FAIL() << "an index past the list was accepted";
  } catch (const gv::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "g.yaml:10: key 'path.segments.1.until_strain': 'path.segments' is a list of 1 "
              "items in the case: give an index from 0 to 0");
  }
  const std::string ok = general.substr(0, general.rfind("  path.segments.1"));
  const gv::SweepSpec s = gv::parse_sweep_spec(ok, "g.yaml");
  ASSERT_EQ(s.runs.size(), 2u);
  EXPECT_DOUBLE_EQ(s.runs[1].spec.segments[0].until_strain, 0.003);
  EXPECT_EQ(s.keys[0].si_unit, "1");
}

// A base case file: relative to the spec, read on its own first (its own mistakes at its lines).
TEST(SweepSpec, BaseCaseFileIsReadRelativeToTheSpec) {
  const fs::path dir = fs::temp_directory_path() / "grainwave_sweep_spec_base";
  fs::remove_all(dir);
  fs::create_directories(dir / "cases");
  std::ofstream(dir / "cases" / "base.yaml")
      << "specimen: {count: 200, porosity: 0.46}\n"
         "law: {name: li-fjaer}\n"
         "path: {type: hydrostatic, stress: 1 MPa, stress_rate: 1000 MPa/s}\n";
  std::ofstream(dir / "spec.yaml")
      << "case: cases/base.yaml\ngrid:\n  path.stress: [1 MPa, 2 MPa]\n";
  const gv::SweepSpec s = gv::load_sweep_spec((dir / "spec.yaml").string());
  EXPECT_EQ(s.name, "spec");
  EXPECT_EQ(s.case_file, (dir / "cases" / "base.yaml").string());
  ASSERT_EQ(s.runs.size(), 2u);
  EXPECT_DOUBLE_EQ(s.runs[1].spec.segments[0].axes[2].stress, 2e6);
  EXPECT_EQ(s.keys[0].base_value, "1 MPa");

  std::ofstream(dir / "cases" / "base.yaml", std::ios::app) << "stage: {every_stress: 1 MPa}\n";
  try {
    gv::load_sweep_spec((dir / "spec.yaml").string());
    FAIL() << "the base case's unknown key was accepted";
  } catch (const gv::ConfigError& e) {
    EXPECT_EQ(e.file(), (dir / "cases" / "base.yaml").string());
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.key(), "stage");
  }
  std::ofstream(dir / "spec.yaml") << "case: cases/none.yaml\nseeds: 2\n";
  try {
    gv::load_sweep_spec((dir / "spec.yaml").string());
    FAIL() << "a missing base case was accepted";
  } catch (const gv::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "spec.yaml").string() +
                                         ":1: key 'case': 'cases/none.yaml': no such case file (" +
                                         (dir / "cases" / "none.yaml").string() + ")");
  }
  fs::remove_all(dir);
}

TEST(SweepSpec, RunNamesWidenPastTenThousand) {
  EXPECT_EQ(gv::sweep_run_name(0, 4), "run-0001");
  EXPECT_EQ(gv::sweep_run_name(9999, 12000), "run-10000");
  EXPECT_EQ(gv::sweep_run_name(41, 12000), "run-00042");
}
