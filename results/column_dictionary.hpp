#pragma once
// The column dictionary of DIR/<case>/stages.csv (docs/stages-columns.md, `grainwave columns`):
// one entry per column the writer (verification/case_runner.cpp) can emit, or per family of
// columns named by a pattern ("Vp_m_s@<picker>", "C<ij>_GPa"), with its unit, symbol and meaning.
// Every name is made from the constants and name functions of results/stage_columns.hpp,
// which the writer uses too; tests/verification/test_column_dictionary.cpp runs a case and fails
// when its stages.csv has a column the dictionary does not describe, or lacks one it should have.
#include <string>
#include <string_view>
#include <vector>

namespace grainwave::results {

struct ColumnInfo {
  std::string name;     // the column's name, or a pattern with <placeholders>
  std::string unit;     // as written in the name ("MPa", "m/s"); "1" a plain number; "count"
  std::string symbol;   // "σ_m", "Vp"; empty where the quantity has none
  std::string meaning;  // one sentence, with the paper's equation number where there is one
};

// Every column, in the order stages.csv has them (a pattern stands where its family starts).
const std::vector<ColumnInfo>& stage_column_dictionary();

// The entry describing a column name, patterns resolved (Vp_m_s@first-peak -> the
// Vp_m_s@<picker> entry); nullptr if none.
const ColumnInfo* describe_stage_column(std::string_view name);

// A human axis label with unit, e.g. "mean stress σ_m (MPa)", "axial strain ε_z", "P velocity
// Vp (m/s)"; the name itself when unknown.
std::string axis_label(std::string_view name);

// When a column is in stages.csv: on every path, or only with probes and what they measure.
enum class ColumnPresence {
  always,
  probed,             // probes.every > 0: filled at the probed stages
  probed_shear,       // ... with S pulses (probes.shear_waves, the default)
  probed_other_axes,  // ... along the probed axes other than the primary one (probes.axes)
  probed_k_static,    // ... at a probed stage that also has K_static (an all-stress segment)
  elastic_tangent,    // ... with the relaxed elastic tangent (probes.elastic_tangent, the
                      // default, on a specimen with an interior beyond the clamped layer)
};
// The presence of an entry of stage_column_dictionary().
ColumnPresence stage_column_presence(const ColumnInfo& entry);

// The dictionary as a Markdown document (docs/stages-columns.md): a table per presence.
std::string stage_columns_markdown();

}  // namespace grainwave::results
