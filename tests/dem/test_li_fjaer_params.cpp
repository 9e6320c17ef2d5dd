// The parameter table of the Li–Fjær law: Table 1 of the paper ([P]) and docs/theory.md's derived
// defaults ([I], §0, §2.4, §2.5), each declared once with its unit; the table reads and writes
// the same members the law uses.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "dem/laws/li_fjaer_law.hpp"

namespace {

using grainwave::dem::LiFjaerLaw;
using Params = LiFjaerLaw::Params;
using Info = grainwave::dem::ParameterInfo<Params>;

const Info& row(const std::string& name) {
  for (const Info& info : LiFjaerLaw::parameters()) {
    if (name == info.name) return info;
  }
  throw std::out_of_range(name);
}

}  // namespace

// Table 1 [P] and docs/theory.md §0 [I]: value, SI unit and tag of every real parameter.
TEST(LiFjaerParams, Table1AndDerivedDefaultsWithUnits) {
  struct Expected {
    double value;
    const char* unit;
    const char* tag;
  };
  const std::map<std::string, Expected> expected = {
      {"a_k", {1.5e5, "1/m", "I"}},  {"a_kbroken", {1.5e5, "1/m", "I"}},
      {"G_s", {41e9, "Pa", "P"}},    {"nu_s", {0.1, "-", "P"}},
      {"E_b", {4e9, "Pa", "P"}},     {"b_ub", {5.0, "-", "P"}},
      {"b_b", {2.0, "-", "P"}},      {"b_broken", {8.0, "-", "P"}},
      {"p_a", {0.9, "-", "P"}},      {"p_b", {0.3, "-", "P"}},
      {"p_c", {0.15, "1/N", "P"}},   {"h_p", {0.1, "-", "P"}},
      {"h_w", {0.1, "-", "P"}},      {"f_ub", {0.3, "-", "P"}},
      {"f_broken", {0.1, "-", "P"}}, {"s_t", {5e6, "Pa", "I"}},
      {"s_c", {200e6, "Pa", "I"}},   {"C", {9e6, "Pa", "I"}},
      {"f_b", {1.0, "-", "I"}},
  };
  const Params defaults;
  for (const auto& [name, e] : expected) {
    const Info& info = row(name);
    ASSERT_EQ(info.kind, Info::Kind::real) << name;
    EXPECT_EQ(defaults.*info.real, e.value) << name;
    EXPECT_STREQ(info.unit, e.unit) << name;
    EXPECT_STREQ(info.tag, e.tag) << name;
  }
}

// Every [I] switch of docs/theory.md §1 with its recommended default (the first value), plus
// freeze_plasticity (off by default; the engine turns it on for wave probes).
TEST(LiFjaerParams, SwitchesWithRecommendedDefaults) {
  const std::map<std::string, std::set<std::string>> switches = {
      {"plastic_fraction_reading", {"difference", "product"}},
      {"gap_plasticity", {"loaded_only", "literal"}},
      {"bonded_plasticity_condition", {"magnitude_increasing", "literal"}},
      {"moment_at_failure", {"reset", "keep"}},
      {"bending_law", {"consistent", "literal"}},
      {"plastic_strain_projection", {"single", "squared"}},
  };
  const Params defaults;
  for (const auto& [name, values] : switches) {
    const Info& info = row(name);
    ASSERT_EQ(info.kind, Info::Kind::choice) << name;
    EXPECT_EQ(std::set<std::string>(info.choices.begin(), info.choices.end()), values) << name;
    EXPECT_EQ(info.get_choice(defaults), 0) << name;
    EXPECT_STREQ(info.tag, "I") << name;
  }
  EXPECT_STREQ(row("plastic_fraction_reading").choices[0], "difference");
  EXPECT_STREQ(row("moment_at_failure").choices[0], "reset");
  const Info& freeze = row("freeze_plasticity");
  ASSERT_EQ(freeze.kind, Info::Kind::flag);
  EXPECT_FALSE(defaults.*freeze.flag);
}

// One declaration, one row each: names unique, every row documented, and the table writes the
// members the law reads.
TEST(LiFjaerParams, TableRowsAreUniqueDocumentedAndBoundToTheMembers) {
  std::set<std::string> names;
  for (const Info& info : LiFjaerLaw::parameters()) {
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    EXPECT_GT(std::string(info.meaning).size(), 10u) << info.name;
    EXPECT_TRUE(std::string(info.tag) == "P" || std::string(info.tag) == "I") << info.name;
  }
  EXPECT_EQ(names.size(), 26u);

  Params p;
  p.*row("s_t").real = 7e6;
  EXPECT_EQ(p.s_t, 7e6);
  row("moment_at_failure").set_choice(p, 1);
  EXPECT_EQ(p.moment_at_failure, grainwave::dem::MomentAtFailure::keep);
  p.*row("freeze_plasticity").flag = true;
  EXPECT_TRUE(p.freeze_plasticity);
}
