#pragma once
// The figures of one case folder: the paper's figures drawn from the columns each table has,
// chosen by the case's path type, with the marks a reader checks a curve against (reference
// lines, fitted lines, reference slopes, the peak, the picks on a trace, inadmissible picks as
// flagged points).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "reports/document.hpp"
#include "results/results_folder.hpp"

namespace grainwave::reports {

// One row of a stress-path case's picks.csv (verification/case_runner.cpp): the verdict on one
// picker's pick of one pulse at one stage.
struct PickRow {
  int stage = 0;
  std::string pulse, picker;  // "P_zz", "first-peak"
  double velocity = 0.0;      // m/s; NaN when the picker found nothing
  bool admissible = false;
  std::string reason;  // "ok" or the broken rules joined by '+'
};

// What a case folder says about itself, read once for all its figures.
struct CaseContext {
  std::string name;
  std::filesystem::path dir;
  std::string path_type;                        // summary.json: hydrostatic, triaxial, ...; or ""
  std::string reference_picker = "first-peak";  // the picker of Vp_m_s, Vs_m_s
  bool peak_reached = false;                    // the last segment reached its peak
  std::vector<PickRow> picks;                   // empty without a verdict picks.csv
  std::optional<nlohmann::json> summary;        // summary.json, its shape checked; or none
};

// The case's summary.json, its shape checked; nothing if the case has none. Throws
// ResultsFolderError naming the file when it is malformed.
std::optional<nlohmann::json> read_case_summary(const std::filesystem::path& case_dir);

// A results table (results::StageTable::read); one that does not parse makes the folder
// not a results folder (ResultsFolderError).
results::StageTable read_results_table(const std::filesystem::path& file);

// Throws ResultsFolderError naming file and line for a malformed summary.json or picks.csv.
CaseContext read_case_context(const std::filesystem::path& case_dir);

// Whether the file is a stress-path case's verdict picks.csv (text columns: no numeric table).
bool is_verdict_file(const std::filesystem::path& file);

// picks.csv in one sentence: how many picks were admissible, how often each rule rejected one.
std::string picks_sentence(const CaseContext& c);

// The figures (and the sentences that replace an empty one) of one table of the case:
// stages.csv, record.csv, a strain slice, a loop, ... `figures` counts those rendered.
std::vector<Block> table_figures(const CaseContext& c, const results::StageTable& table,
                                 const std::string& stem, const std::filesystem::path& figure_dir,
                                 int& figures);

// The P traces of the first and last probed stages with every picker's arrival marked.
std::vector<Block> trace_figures(const CaseContext& c, const std::filesystem::path& figure_dir,
                                 int& figures);

}  // namespace grainwave::reports
