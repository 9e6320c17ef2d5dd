// The stages.csv column dictionary (results/column_dictionary.hpp, docs/stages-columns.md):
// the committed document is the generated one, patterns resolve, labels are short, every unit is
// the one its name carries, and a real probed case writes no column the dictionary does not
// describe and every column it should.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "results/column_dictionary.hpp"
#include "results/results_folder.hpp"
#include "results/stage_columns.hpp"
#include "signal/travel_times.hpp"
#include "tests/file_support.hpp"
#include "verification/case_file.hpp"
#include "verification/case_runner.hpp"
#include "verification/config.hpp"

using namespace grainwave::verification;
using namespace grainwave::results;
namespace fs = std::filesystem;

namespace {

using grainwave::testing::read_text;

// The unit a column's name carries ("" for a plain number or a count).
std::string unit_of_name(std::string name) {
  name = name.substr(0, name.find('@'));  // a picker's name after '@'
  const std::pair<const char*, const char*> suffixes[] = {
      {"_per_GPa", "1/GPa"}, {"_MPa", "MPa"}, {"_GPa", "GPa"}, {"_m_s", "m/s"}, {"_Hz", "Hz"},
      {"_seconds", "s"},     {"_J", "J"},     {"_s", "s"},     {"_m", "m"}};
  for (const auto& [suffix, unit] : suffixes)
    if (name.ends_with(suffix)) return unit;
  return "";
}

}  // namespace

// The schema spells the pickers as the signal module names them (the schema cannot ask it: it is
// below that layer), in the same order.
TEST(ColumnDictionary, PickerNamesAreTheSignalModulesMethods) {
  namespace gs = grainwave::signal;
  const auto& names = grainwave::results::columns::kPickerNames;
  ASSERT_EQ(std::size(names), std::size(gs::kAllMethods));
  for (std::size_t i = 0; i < std::size(names); ++i)
    EXPECT_EQ(names[i], gs::method_name(gs::kAllMethods[i])) << i;
}

TEST(ColumnDictionary, TheCommittedDocumentIsTheGeneratedOne) {
  const std::string committed =
      read_text(fs::path(GRAINWAVE_SOURCE_DIR) / "docs/stages-columns.md");
  EXPECT_EQ(committed, stage_columns_markdown())
      << "docs/stages-columns.md is not the column dictionary: run `make docs` and commit it";
}

TEST(ColumnDictionary, EveryUnitIsTheOneItsNameCarriesAndEveryEntryIsComplete) {
  std::set<std::string> names;
  for (const ColumnInfo& c : stage_column_dictionary()) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name << " twice";
    const std::string carried = unit_of_name(c.name);
    if (carried.empty())
      EXPECT_TRUE(c.unit == "1" || c.unit == "count") << c.name << ": " << c.unit;
    else
      EXPECT_EQ(c.unit, carried) << c.name;
    EXPECT_TRUE(c.meaning.ends_with('.')) << c.name << ": " << c.meaning;
    EXPECT_EQ(describe_stage_column(c.name), &c) << c.name;  // a pattern describes itself
    EXPECT_NO_THROW((void)stage_column_presence(c)) << c.name;
  }
  EXPECT_GE(names.size(), 80u);
}

TEST(ColumnDictionary, PatternsResolveToTheirEntry) {
  const std::map<std::string, std::string> resolved{
      {"sigma_m_MPa", "sigma_m_MPa"},
      {"Vp_m_s@first-peak", "Vp_m_s@<picker>"},
      {"Vs_m_s@cross-correlation", "Vs_m_s@<picker>"},
      {"Vp_x_m_s", "Vp_<axis>_m_s"},
      {"Vs_y_m_s", "Vs_<axis>_m_s"},
      {"Vs_zx_m_s", "Vs_<axis><polarization>_m_s"},
      {"Vp_z_admissible", "Vp_<axis>_admissible"},
      {"Vs_xy_admissible", "Vs_<axis><polarization>_admissible"},
      {"wave_strain_S_zx", "wave_strain_<pulse>"},
      {"probe_box_y_m", "probe_box_<axis>_m"},
      {"C33_GPa", "C<ij>_GPa"},
      {"C12_GPa", "C<ij>_GPa"}};
  for (const auto& [name, entry] : resolved) {
    const ColumnInfo* c = describe_stage_column(name);
    ASSERT_NE(c, nullptr) << name;
    EXPECT_EQ(c->name, entry) << name;
  }
  for (const char* unknown : {"", "branch", "Vp_m_s@no-such-picker", "Vp_w_m_s", "C21_GPa",
                              "wave_strain_P_zx", "sigma_m_MPa_x"})
    EXPECT_EQ(describe_stage_column(unknown), nullptr) << unknown;
}

TEST(ColumnDictionary, AxisLabelsAreShortWithTheirUnit) {
  EXPECT_EQ(axis_label("sigma_m_MPa"), "mean stress σ_m (MPa)");
  EXPECT_EQ(axis_label("eps_z"), "axial strain ε_z");
  EXPECT_EQ(axis_label("Vp_m_s"), "P velocity Vp (m/s)");
  EXPECT_EQ(axis_label("Vp_m_s@first-peak"), "first-peak P velocity Vp (m/s)");
  EXPECT_EQ(axis_label("Vs_zx_m_s"), "S velocity Vs_zx (m/s)");
  EXPECT_EQ(axis_label("C44_GPa"), "relaxed stiffness C_44 (GPa)");
  EXPECT_EQ(axis_label("P_per_GPa"), "non-elastic compliance P (1/GPa)");
  EXPECT_EQ(axis_label("cracks_total"), "cracks");
  EXPECT_EQ(axis_label("wave_strain_S_zx"), "wave strain of S_zx");
  EXPECT_EQ(axis_label("Vs_zy_admissible"), "S pick admissible, zy");
  EXPECT_EQ(axis_label("branch"), "branch");  // unknown: the name itself
  for (const ColumnInfo& c : stage_column_dictionary())
    EXPECT_LE(axis_label(c.name).size(), 64u) << c.name << ": " << axis_label(c.name);
}

// The dictionary entries describing the columns of the stages.csv that `case_text` writes (in
// `dir`); a column the dictionary does not describe fails the test.
std::set<const ColumnInfo*> entries_written(const std::string& case_text, const fs::path& dir) {
  RunOptions options;
  options.out = dir / "out";
  options.cache = dir / "cache";
  options.threads = 1;
  run_case(read_case(ConfigSection::load_string(case_text, "columns.yaml")), options);
  const StageTable t = StageTable::read(options.out / "stages.csv");
  std::set<const ColumnInfo*> written;
  for (const std::string& name : t.columns()) {
    const ColumnInfo* c = describe_stage_column(name);
    EXPECT_NE(c, nullptr) << "stages.csv column '" << name << "' is not in the dictionary";
    if (c) written.insert(c);
  }
  return written;
}

// A 120-element hydrostatic case, first unprobed, then probed along z and x at every stage (P of
// eq 24 needs K_static at a probed stage) with the relaxed elastic tangent (a boundary layer
// thin enough to leave this small specimen an interior): every column of both stages.csv is
// described, the unprobed one has exactly the entries of every path, the probed one every entry.
TEST(ColumnDictionary, EveryColumnOfARealCaseIsDescribedAndNoneIsMissing) {
  const fs::path dir = fs::temp_directory_path() / "grainwave-test-column-dictionary";
  fs::remove_all(dir);
  const std::string plain = R"(name: columns
specimen: {count: 200, porosity: 0.45, seed: 11, genesis: {unbalanced_force_ratio: 0.02}}
path: {type: hydrostatic, stress: 2 MPa, stress_rate: 1000 MPa/s}
stages: {every_stress: 1 MPa}
numerics: {scaled_timestep: 1 us, strain_measure: plates}
paraview: {every_stages: 0}
)";
  const auto unprobed = entries_written(plain, dir);
  const auto probed = entries_written(
      plain + "probes: {every: 1, axes: zx, elastic_boundary_layer: 0.5 mm}\n", dir);
  for (const ColumnInfo& c : stage_column_dictionary()) {
    const bool always = stage_column_presence(c) == ColumnPresence::always;
    EXPECT_EQ(unprobed.count(&c), always ? 1u : 0u) << c.name << " in the unprobed case";
    EXPECT_EQ(probed.count(&c), 1u) << c.name << " is in the dictionary, not in stages.csv";
  }
  fs::remove_all(dir);
}
