// The case-file key reference (verification/key_reference.hpp, docs/case-keys.md): generated from
// the reader, so it cannot drift; this checks that the committed document is the generated one,
// that it reaches every key a shipped case uses, and that every dimensional quantity is bounded.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include "tests/file_support.hpp"
#include "verification/case_file.hpp"
#include "verification/key_reference.hpp"
#include "verification/suite.hpp"

using namespace grainwave::verification;
using namespace grainwave::results;
namespace fs = std::filesystem;

namespace {

using grainwave::testing::read_text;

std::set<std::string> reference_keys() {
  std::set<std::string> keys;
  for (const KeyEntry& k : case_key_reference()) keys.insert(k.use.path);
  return keys;
}

// Every case file the project ships: verification/cases/ and the test data, and each case of the
// embedded suites that `grainwave run` would read (kind stress-path).
std::vector<std::pair<std::string, std::string>> shipped_cases() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const char* dir : {"verification/cases", "tests/verification/data"})
    for (const auto& e : fs::directory_iterator(fs::path(GRAINWAVE_SOURCE_DIR) / dir))
      if (e.path().extension() == ".yaml") out.emplace_back(e.path().string(), read_text(e.path()));
  for (const std::string& name : embedded_suite_names()) {
    const YAML::Node suite = YAML::Load(embedded_suite_text(name));
    for (const YAML::Node& c : suite["cases"])
      if (c["kind"] && c["kind"].Scalar() == "stress-path" && c["case"])
        out.emplace_back(name + ": " + c["name"].Scalar(), YAML::Dump(c["case"]));
  }
  return out;
}

}  // namespace

TEST(KeyReference, TheCommittedDocumentIsTheGeneratedOne) {
  const std::string committed = read_text(fs::path(GRAINWAVE_SOURCE_DIR) / "docs/case-keys.md");
  EXPECT_EQ(committed, case_key_reference_markdown())
      << "docs/case-keys.md is not what the reader does: run `make docs` and commit it";
}

TEST(KeyReference, EveryKeyOfEveryShippedCaseIsInIt) {
  const std::set<std::string> known = reference_keys();
  const auto cases = shipped_cases();
  EXPECT_GE(cases.size(), 8u);
  for (const auto& [name, text] : cases)
    for (const std::string& key : keys_in_case_text(text, name))
      EXPECT_TRUE(known.count(key)) << name << ": key '" << key << "' not in the reference";
}

// Issue 25: every dimensional quantity has physical bounds, stated in the reference.
TEST(KeyReference, EveryDimensionalQuantityIsBoundedOnBothSides) {
  int quantities = 0;
  for (const KeyEntry& k : case_key_reference()) {
    const std::string& v = k.use.value;
    bool dimensional = false;
    for (const char* kind : {"length", "pressure", "time", "frequency", "density", "velocity",
                             "stiffness", "stress rate", "strain rate"})
      dimensional =
          dimensional || v.rfind(kind, 0) == 0 || v.rfind(std::string("list of ") + kind, 0) == 0;
    if (!dimensional) continue;
    ++quantities;
    EXPECT_TRUE(k.use.bounds.rfind("in [", 0) == 0 || k.use.bounds.rfind("in (", 0) == 0)
        << k.use.path << " (" << v << "): bounds '" << k.use.bounds << "'";
  }
  EXPECT_GE(quantities, 30);
}

// What the reader asks is what the reference lists: a key it lists for one path type only is
// refused for another (issue 25: until_time in a triaxial path was accepted and ignored).
TEST(KeyReference, AKeyOfAnotherBranchIsRefused) {
  const std::string base =
      "specimen: {count: 200}\npath: {type: triaxial, stress: 2 MPa, stress_rate: 500 MPa/s, "
      "strain_rate: 0.2 /s, until_strain: 0.01, ";
  for (const char* key : {"until_time: 1 s", "until_steps: 100", "segments: []"}) {
    try {
      (void)read_case(ConfigSection::load_string(base + key + "}\n", "t.yaml"));
      ADD_FAILURE() << key << " accepted in a triaxial path";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
    }
  }
}
