// Case files and suites: values with units and bounds, and every mistake reported with file,
// line, key, value and what is allowed.
#include <gtest/gtest.h>

#include <string>

#include "verification/config.hpp"

namespace gv = grainwave::verification;
using gv::Bounds;
using gv::ConfigError;
using gv::ConfigSection;
using gv::Dimension;

namespace {

const char* kCase = R"(specimen:
  elements: 4509
  radius_min: 0.40 mm
  radius_max: 0.60 mm
  porosity: 0.39
path:
  kind: triaxial
  confining: [2 MPa, 5 MPa, 15 MPa]
  stages:
    - strain_step: 1e-4
    - strain_step: 2e-4
probes: true
)";

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Config, ReadsQuantitiesListsSectionsAndChoices) {
  const ConfigSection root = ConfigSection::load_string(kCase, "case.yaml");
  const ConfigSection spec = root.section("specimen");
  EXPECT_EQ(spec.integer("elements", 1, 10'000'000), 4509);
  EXPECT_DOUBLE_EQ(spec.quantity("radius_min", Dimension::length), 0.4e-3);
  EXPECT_DOUBLE_EQ(spec.quantity("porosity", Dimension::dimensionless, Bounds::open_unit()), 0.39);
  EXPECT_DOUBLE_EQ(spec.quantity("density", Dimension::density, 3310.0), 3310.0);  // default
  const ConfigSection path = root.section("path");
  EXPECT_EQ(path.choice("kind", {"hydrostatic", "triaxial", "uniaxial-strain"}), "triaxial");
  const auto confining = path.quantity_list("confining", Dimension::pressure, Bounds::positive());
  ASSERT_EQ(confining.size(), 3u);
  EXPECT_DOUBLE_EQ(confining[2], 15e6);
  const auto stages = path.sections("stages");
  ASSERT_EQ(stages.size(), 2u);
  EXPECT_DOUBLE_EQ(stages[1].quantity("strain_step", Dimension::dimensionless), 2e-4);
  EXPECT_TRUE(root.flag("probes", false));
  EXPECT_EQ(root.line("path"), 7);  // the section's first entry
}

TEST(Config, UnknownKeyNamesFileLineKeyAndTheAllowedKeys) {
  const ConfigSection root = ConfigSection::load_string(kCase, "case.yaml");
  const ConfigSection spec = root.section("specimen");
  spec.integer("elements", 1, 10'000'000);
  spec.quantity("radius_min", Dimension::length);
  spec.quantity("radius_max", Dimension::length);
  const std::string m = message_of([&] { spec.reject_unknown_keys(); });
  EXPECT_NE(m.find("case.yaml:5: key 'specimen.porosity': unknown key; allowed here: elements, "
                   "radius_max, radius_min"),
            std::string::npos)
      << m;
}

TEST(Config, BadValuesAreRefusedWithWhatIsAllowed) {
  const auto root = ConfigSection::load_string(
      "a: -0.5 mm\nb: 20 mm\nc: sideways\nd: 1.5\ne: [1 MPa, x]\nf: maybe\ng: 2.5\n", "bad.yaml");
  std::string m = message_of([&] { root.quantity("a", Dimension::length, Bounds::positive()); });
  EXPECT_NE(m.find("bad.yaml:1: key 'a': value '-0.5 mm' must be > 0"), std::string::npos) << m;
  m = message_of([&] { root.quantity("b", Dimension::pressure); });
  EXPECT_NE(m.find("bad.yaml:2: key 'b'"), std::string::npos) << m;
  EXPECT_NE(m.find("MPa"), std::string::npos) << m;
  m = message_of([&] { root.choice("c", {"hydrostatic", "triaxial"}); });
  EXPECT_NE(m.find("bad.yaml:3: key 'c': unknown value 'sideways'; allowed: hydrostatic, triaxial"),
            std::string::npos)
      << m;
  m = message_of([&] { root.quantity("d", Dimension::dimensionless, Bounds::open_unit()); });
  EXPECT_NE(m.find("must be in (0, 1)"), std::string::npos) << m;
  m = message_of([&] { root.quantity_list("e", Dimension::pressure); });
  EXPECT_NE(m.find("bad.yaml:5: key 'e[1]'"), std::string::npos) << m;
  m = message_of([&] { root.flag("f", false); });
  EXPECT_NE(m.find("allowed: true, false"), std::string::npos) << m;
  m = message_of([&] { root.integer("g", 0, 10); });
  EXPECT_NE(m.find("not a whole number"), std::string::npos) << m;
  m = message_of([&] { root.quantity("missing", Dimension::length); });
  EXPECT_NE(m.find("key 'missing': missing (required)"), std::string::npos) << m;
}

TEST(Config, YamlSyntaxErrorsCarryTheLine) {
  const std::string m =
      message_of([] { ConfigSection::load_string("a: 1\nb: [unclosed\nc: 2\n", "syntax.yaml"); });
  EXPECT_NE(m.find("syntax.yaml:"), std::string::npos) << m;
  EXPECT_NE(m.find("YAML syntax error"), std::string::npos) << m;
  EXPECT_NE(message_of([] { ConfigSection::load_file("/no/such/case.yaml"); }).find("cannot open"),
            std::string::npos);
}

// A key given twice (the first would win silently) is refused with both lines, at the top, in a
// nested map and in a map inside a list.
TEST(Config, DuplicateKeysAreRefusedWithBothLines) {
  const std::string top = message_of(
      [] { ConfigSection::load_string("stress: 1 MPa\nrate: 2\nstress: 5 MPa\n", "dup.yaml"); });
  EXPECT_NE(top.find("dup.yaml:3: key 'stress'"), std::string::npos) << top;
  EXPECT_NE(top.find("lines 1 and 3"), std::string::npos) << top;
  const std::string nested = message_of([] {
    ConfigSection::load_string("path:\n  type: triaxial\n  type: hydrostatic\n", "dup.yaml");
  });
  EXPECT_NE(nested.find("key 'path.type'"), std::string::npos) << nested;
  EXPECT_NE(nested.find("lines 2 and 3"), std::string::npos) << nested;
  const std::string listed = message_of(
      [] { ConfigSection::load_string("cases:\n  - name: a\n    name: b\n", "dup.yaml"); });
  EXPECT_NE(listed.find("key 'cases.0.name'"), std::string::npos) << listed;
  // Equal values in different maps are not duplicates.
  EXPECT_NO_THROW(ConfigSection::load_string("x: {a: 1}\ny: {a: 1}\n", "ok.yaml"));
}

// A folder or a device given as a case or suite file is refused as such (it read as "empty file"
// or "expected a map").
TEST(Config, AFolderOrDeviceIsNotACaseFile) {
  for (const std::string& path : {std::string(::testing::TempDir()), std::string("/dev/zero")}) {
    const std::string m = message_of([&] { ConfigSection::load_file(path); });
    EXPECT_NE(m.find("not a regular file"), std::string::npos) << path << ": " << m;
  }
}

// An empty value is refused on its own key's line (issue 25: it reported the next line as "a
// list or map").
TEST(Config, EmptyValueIsRefusedAtItsKeysLine) {
  const std::string m = message_of([] {
    const ConfigSection root =
        ConfigSection::load_string("path:\n  stress:\n  rate: 2\n", "empty.yaml");
    (void)root.section("path").quantity("stress", Dimension::pressure);
  });
  EXPECT_NE(m.find("empty.yaml:2: key 'path.stress': has no value"), std::string::npos) << m;
}
