// Readings (verification/readings.hpp): a suite's cases and comparisons once per [I] reading,
// the reading's keys merged into each case, and the table of each check under each reading.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>
#include <algorithm>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "verification/readings.hpp"
#include "verification/suite.hpp"

namespace gv = grainwave::verification;
namespace fs = std::filesystem;

namespace {

std::string suite_text(const std::string& readings) {
  return R"(suite: readings
description: one case under several readings
cases:
  - name: pack
    kind: stress-path
    case:
      name: pack
      specimen: {count: 200, porosity: 0.42, seed: 7}
      law: {name: li-fjaer, a_k: 150000 1/m}
      wall_law: {name: linear, normal_stiffness: 1e8 N/m}
      path: {type: hydrostatic, stress: 1 MPa, stress_rate: 1000 MPa/s}
    checks:
      - id: pack.bonds
        category: software
        quantity: bonds
        at_least: 0
        detail: a bond count
  - name: other
    kind: stress-path
    case:
      name: other
      specimen: {count: 200, porosity: 0.42, seed: 8}
      path: {type: hydrostatic, stress: 1 MPa, stress_rate: 1000 MPa/s}
    checks:
      - id: other.bonds
        category: software
        quantity: bonds
        at_least: 0
        detail: a bond count
comparisons:
  - id: both.ratio
    category: software
    measure: ratio
    quantity: bonds
    cases: pack, other
    at_least: 0
    detail: a ratio
)" + readings;
}

gv::Suite parse(const std::string& readings) {
  return gv::parse_suite(gv::ConfigSection::load_string(suite_text(readings), "readings.yaml"));
}

const char* kTwoReadings = R"(readings:
  - name: default
    detail: as shipped
  - name: akb-30
    detail: a_kbroken 0.3 a_k, soft platens
    set:
      law: {a_kbroken: 45000 1/m}
      wall_law: {name: hertz-mindlin}
)";

std::string error_of(const std::string& readings) {
  try {
    parse(readings);
  } catch (const gv::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Readings, EveryCaseAndComparisonRunsOncePerReading) {
  const gv::Suite s = parse(kTwoReadings);
  ASSERT_EQ(s.cases.size(), 4u);
  EXPECT_EQ(s.cases[0].name, "pack.default");
  EXPECT_EQ(s.cases[1].name, "other.default");
  EXPECT_EQ(s.cases[2].name, "pack.akb-30");
  EXPECT_EQ(s.cases[2].reading, "akb-30");
  ASSERT_EQ(s.cases[2].checks.size(), 1u);
  EXPECT_EQ(s.cases[2].checks[0].id, "pack.bonds@akb-30");
  ASSERT_EQ(s.comparisons.size(), 2u);
  EXPECT_EQ(s.comparisons[1].id, "both.ratio@akb-30");
  EXPECT_EQ(s.comparisons[1].reading, "akb-30");
  EXPECT_EQ(s.comparisons[1].cases, (std::vector<std::string>{"pack.akb-30", "other.akb-30"}));
}

TEST(Readings, MapsMergeAndAnotherChoiceReplacesItsMap) {
  const gv::Suite s = parse(kTwoReadings);
  const YAML::Node plain = YAML::Load(s.cases[0].config_text)["case"];
  EXPECT_FALSE(plain["law"]["a_kbroken"]);
  const YAML::Node read = YAML::Load(s.cases[2].config_text)["case"];
  // Merged: the case's own a_k stays beside the reading's a_kbroken.
  EXPECT_EQ(read["law"]["name"].as<std::string>(), "li-fjaer");
  EXPECT_EQ(read["law"]["a_k"].as<std::string>(), "150000 1/m");
  EXPECT_EQ(read["law"]["a_kbroken"].as<std::string>(), "45000 1/m");
  // Replaced: a linear platen's stiffness would not fit a Hertz-Mindlin platen.
  EXPECT_EQ(read["wall_law"]["name"].as<std::string>(), "hertz-mindlin");
  EXPECT_FALSE(read["wall_law"]["normal_stiffness"]);
  // A case without the key gets it.
  const YAML::Node other = YAML::Load(s.cases[3].config_text)["case"];
  EXPECT_EQ(other["law"]["a_kbroken"].as<std::string>(), "45000 1/m");
}

TEST(Readings, SeedEnsemblesOfAReadingKeepItsCheckIds) {
  const gv::Suite s = gv::expand_seed_ensembles(parse(kTwoReadings), 2);
  ASSERT_EQ(s.cases.size(), 8u);
  EXPECT_EQ(s.cases[4].name, "pack.akb-30.seed7");
  EXPECT_EQ(s.cases[4].ensemble_of, "pack.akb-30");
  EXPECT_EQ(s.cases[4].reading, "akb-30");
  EXPECT_EQ(s.cases[4].checks[0].id, "pack.bonds@akb-30");
}

TEST(Readings, BadReadingsAreRefusedBeforeAnythingRuns) {
  EXPECT_NE(error_of("readings:\n  - {name: a.b, detail: d}\n").find("letters, digits"),
            std::string::npos);
  EXPECT_NE(error_of("readings:\n  - {name: a, detail: d}\n  - {name: a, detail: e}\n")
                .find("duplicate reading 'a'"),
            std::string::npos);
  EXPECT_NE(error_of("readings:\n  - {name: a, detail: d, set: 3}\n").find("a map of case keys"),
            std::string::npos);
  // The reading's keys are validated with the case they land on.
  const std::string unknown =
      error_of("readings:\n  - {name: a, detail: d, set: {law: {a_kbrokn: 1}}}\n");
  EXPECT_NE(unknown.find("a_kbrokn"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("set by reading 'a'"), std::string::npos) << unknown;
  // A bad value is reported at the reading's own line in the suite file.
  const std::string reading =
      "readings:\n  - name: a\n    detail: d\n    set: {law: {a_kbroken: 1}}\n";
  const std::string text = suite_text(reading);
  const auto set_line = 1 + std::count(text.begin(), text.begin() + text.rfind("set:"), '\n');
  const std::string bare = error_of(reading);
  EXPECT_NE(bare.find("readings.yaml:" + std::to_string(set_line) +
                      ": key 'case.law.a_kbroken': '1' needs a unit"),
            std::string::npos)
      << bare;
  EXPECT_NE(error_of("readings:\n  - {name: a, detail: d, sett: {}}\n").find("sett"),
            std::string::npos);
}

TEST(Readings, TheTableHasOneRowPerCheckAndAColumnPerReading) {
  const gv::Suite s = parse(kTwoReadings);
  std::vector<grainwave::results::Check> checks;
  for (const char* r : {"default", "akb-30"}) {
    grainwave::results::Check c;
    c.id = std::string("pack.bonds@") + r;
    c.reading = r;
    c.category = "paper";
    c.paragraph = "[74]";
    c.kind = grainwave::results::Check::Kind::at_least;
    c.expected = 1.0;
    c.measured = std::string(r) == "default" ? 2.0 : 0.5;
    checks.push_back(c);
  }
  const fs::path file = fs::temp_directory_path() / "grainwave_readings_table.csv";
  gv::write_readings_table(file, checks, s.readings);
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(),
            "check,category,paragraph,expected,default,default_verdict,akb-30,akb-30_verdict\n"
            "pack.bonds,paper,[74],≥ 1,2,pass,0.5,fail\n");
  fs::remove(file);
}
