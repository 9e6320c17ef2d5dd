#include "reports/results_report.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "reports/case_figures.hpp"
#include "reports/document.hpp"
#include "reports/figure.hpp"
#include "reports/verdict.hpp"
#include "results/readings_table.hpp"
#include "results/results_folder.hpp"

namespace grainwave::reports {
namespace fs = std::filesystem;

namespace {

using results::read_text_file;

std::string fmt_value(double v) {
  return std::isfinite(v) ? fmt::format("{:.6g}", v) : "—";
}

// Figs 8-9 of the paper: peak axial stress, E_50 and ν_50 of the triaxial cases against their
// confining stress, with the calibration band of each (a check of equals ± tolerance on that
// case and quantity, e.g. the Castlegate targets of docs/theory.md §5.2) as band limits. Empty when
// the folder has fewer than two triaxial cases.
struct TriaxialPoint {
  std::string name;
  double confining, peak, e50, nu50;
};

// What the case's static moduli were fitted on (summary.json's numerics), or nothing.
std::string strain_measure_sentence(const std::optional<nlohmann::json>& summary) {
  if (!summary) return "";
  const nlohmann::json& j = *summary;
  if (!j.contains("numerics") || !j["numerics"].contains("strain_measure")) return "";
  const auto& n = j["numerics"];
  if (n["strain_measure"] == "plates") return " Static moduli on the plates' strain.";
  return fmt::format(
      " Static moduli on the interior strain gauge: {} elements at least {:.2f} mm inside every "
      "plate (the plates' strains are in eps_*_plates).",
      n.value("gauge_elements", 0), n.value("gauge_margin_mm", 0.0));
}

std::optional<Section> confinement_section(const std::vector<CaseContext>& cases,
                                           const std::vector<results::Check>& checks,
                                           const fs::path& figure_dir, ReportSummary& summary) {
  std::vector<TriaxialPoint> points;
  for (const CaseContext& c : cases) {
    if (!c.summary) continue;
    const nlohmann::json& j = *c.summary;
    if (j.value("path", "") != "triaxial" || !j.contains("segments") || j["segments"].empty())
      continue;
    const auto& last = j["segments"].back();
    auto number = [&](const char* key) {
      return last.contains(key) && last[key].is_number() ? last[key].get<double>()
                                                         : std::numeric_limits<double>::quiet_NaN();
    };
    if (!last.contains("end_stress_MPa")) continue;
    const auto& s = last["end_stress_MPa"];
    points.push_back({c.name, 0.5 * (s[0].get<double>() + s[1].get<double>()),
                      number("peak_axial_stress_MPa"), number("E50_GPa"), number("nu50")});
  }
  if (points.size() < 2) return std::nullopt;
  std::sort(points.begin(), points.end(), [](const TriaxialPoint& a, const TriaxialPoint& b) {
    return a.confining < b.confining;
  });
  Section section{"Strength and moduli vs confinement (Figs 8-9)", {}};
  section.blocks.push_back(Paragraph{
      "The triaxial cases' peak axial stress, E_50 and ν_50 against their confining stress; "
      "the band limits are the calibration checks of each case (expected ± tolerance)."});
  struct Panel {
    const char* stem;
    const char* title;
    const char* quantity;
    const char* label;
    double TriaxialPoint::*value;
  };
  const Panel panels[] = {
      {"confinement_peak_stress", "Peak axial stress vs confining stress (Fig 8)",
       "peak_axial_stress_MPa", "peak sigma_z (MPa)", &TriaxialPoint::peak},
      {"confinement_e50", "E_50 vs confining stress (Fig 9)", "E50_GPa", "E_50 (GPa)",
       &TriaxialPoint::e50},
      {"confinement_nu50", "nu_50 vs confining stress (Fig 9)", "nu50", "nu_50",
       &TriaxialPoint::nu50}};
  for (const Panel& panel : panels) {
    Figure f;
    f.name = panel.stem;
    f.title = panel.title;
    f.x_label = "confining stress sigma_3 (MPa)";
    f.y_label = panel.label;
    Series dem{"DEM", {}, {}, style::measured(points.size()), false, {}},
        low{"band low", {}, {}, style::kReference, false, {}},
        high{"band high", {}, {}, style::kReference, false, {}};
    for (const TriaxialPoint& p : points) {
      if (std::isfinite(p.*panel.value)) {
        dem.x.push_back(p.confining);
        dem.y.push_back(p.*panel.value);
      }
      for (const results::Check& c : checks) {
        if (c.case_name != p.name || c.quantity != panel.quantity) continue;
        if (c.kind != results::Check::Kind::absolute && c.kind != results::Check::Kind::relative)
          continue;
        const double half = c.kind == results::Check::Kind::absolute
                                ? c.tolerance
                                : c.tolerance * std::abs(c.expected);
        low.x.push_back(p.confining);
        low.y.push_back(c.expected - half);
        high.x.push_back(p.confining);
        high.y.push_back(c.expected + half);
        break;
      }
    }
    if (dem.x.size() < 2 && low.x.empty()) continue;
    if (!low.x.empty()) {  // the band underneath, the DEM's markers on top
      f.series.push_back(low);
      f.series.push_back(high);
    }
    f.series.push_back(dem);
    const RenderedFigure r = render_figure(f, figure_dir);
    section.blocks.push_back(FigureBlock{r.svg, panel.title});
    summary.figures++;
  }
  Table t{"Triaxial cases",
          {"case", "sigma_3 (MPa)", "peak sigma_z (MPa)", "E_50 (GPa)", "nu_50"},
          {},
          {}};
  for (const TriaxialPoint& p : points)
    t.rows.push_back(
        {p.name, fmt_value(p.confining), fmt_value(p.peak), fmt_value(p.e50), fmt_value(p.nu50)});
  section.blocks.push_back(t);
  return section;
}

// Whether a case folder holds a completed case: a suite's case.json status, else a run's
// summary.json (written last; a `failure` entry when the run failed), else incomplete.
struct CaseStatus {
  std::string word;  // completed, failed, interrupted, skipped, incomplete
  std::string reason;
};

CaseStatus case_status(const fs::path& case_dir) {
  try {
    if (fs::exists(case_dir / "case.json")) {
      const auto record = nlohmann::json::parse(results::read_text_file(case_dir / "case.json"));
      return {record.value("status", "incomplete"), record.value("error", "")};
    }
    if (!fs::exists(case_dir / "summary.json"))
      return {"incomplete", "no summary.json: the run did not finish"};
    const nlohmann::json summary = results::read_summary(case_dir / "summary.json");
    if (summary.contains("failure") && summary["failure"].is_string())
      return {"failed", summary["failure"].get<std::string>()};
    return {"completed", ""};
  } catch (const std::exception& e) {
    return {"incomplete", e.what()};
  }
}

// The curves behind cross-case checks (DIR/comparisons/<check id>.csv, verification/
// cross_case_checks.hpp): each drawn against its first column, e.g. Fjær's predicted E_static
// beside the DEM's (cross-check 8).
// The interpretation study (verification/readings.hpp): each check under each reading, the
// ensemble's value where there is one, so that which reading reproduces which observation reads
// off one table.
std::optional<Section> interpretations_section(const std::vector<results::Check>& checks) {
  const results::ReadingsTable table = results::readings_table(checks);
  if (table.checks.empty()) return std::nullopt;
  Table t{"Each check under each reading", {"check", "tests", "expected"}, {}, {}};
  for (const std::string& r : table.readings) t.header.push_back(r);
  for (const std::string& base : table.checks) {
    const results::Check& any = *table.cell.at(base).begin()->second;
    std::vector<std::string> row{
        base, any.paragraph.empty() ? any.category : any.category + " " + any.paragraph,
        any.expectation()};
    for (const std::string& r : table.readings) {
      const results::Check* c = table.at(base, r);
      row.push_back(c ? fmt_value(c->measured) + (c->pass() ? " pass" : " FAIL") : "");
    }
    t.rows.push_back(std::move(row));
    t.row_classes.push_back("");
  }
  Section s{"Interpretations", {}};
  s.blocks.push_back(Paragraph{fmt::format(
      "The suite ran every case under {} readings of the paper (the suite file says what each "
      "sets); each row is one check, each column one reading: the measured value (the seed "
      "ensemble's mean where there is one) and its verdict. Also in interpretations.csv.",
      table.readings.size())});
  s.blocks.push_back(std::move(t));
  return s;
}

std::optional<Section> comparison_curves_section(const fs::path& dir, const fs::path& figure_dir,
                                                 ReportSummary& summary) {
  if (!fs::is_directory(dir)) return std::nullopt;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".csv")
      files.push_back(entry.path());
  if (files.empty()) return std::nullopt;
  std::sort(files.begin(), files.end());
  Section section{"Curves behind the cross-case checks", {}};
  for (const fs::path& file : files) {
    const results::StageTable table = read_results_table(file);
    const auto& names = table.columns();
    if (names.size() < 2) continue;
    Figure f;
    f.name = "comparison_" + file.stem().string();
    f.title = "Check " + file.stem().string();
    f.x_label = names[0];
    f.y_label = names.size() == 2 ? names[1] : "";
    const auto x = table.column(names[0]);
    for (std::size_t k = 1; k < names.size(); ++k)
      f.series.push_back(
          {names[k], x, table.column(names[k]), style::measured(x.size()), false, {}});
    const RenderedFigure r = render_figure(f, figure_dir);
    section.blocks.push_back(
        FigureBlock{r.svg, f.title + " — comparisons/" + file.filename().string()});
    summary.figures++;
  }
  return section;
}

}  // namespace

// The mean of each static/dynamic ratio over the stages of ratios.csv that have it: the case's,
// its elastic control's (the measurement floor), and the case's normalised by the control's.
std::optional<Paragraph> control_ratio_sentence(const results::StageTable& ratios) {
  std::string text;
  for (const char* pair : {"k", "e", "nu", "h", "nu_uniaxial"}) {
    const std::string base = std::string(pair) + "_ratio";
    if (!ratios.has_column(base + "_normalised")) continue;
    const auto raw = ratios.column(base), floor = ratios.column(base + "_control"),
               normalised = ratios.column(base + "_normalised");
    double sums[3] = {0, 0, 0};
    int n = 0;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (!std::isfinite(normalised[i])) continue;
      sums[0] += raw[i];
      sums[1] += floor[i];
      sums[2] += normalised[i];
      ++n;
    }
    if (n == 0) continue;
    text += fmt::format(" {}: {:.3f} raw, {:.3f} elastic control, {:.3f} normalised ({} stages).",
                        base, sums[0] / n, sums[1] / n, sums[2] / n, n);
  }
  if (text.empty()) return std::nullopt;
  return Paragraph{
      "Static/dynamic ratios, mean over the stages (the elastic control is the same "
      "path with the law's plasticity frozen: its ratio is what the measurement gives "
      "an elastic packing)." +
      text};
}

// The case folders in the suite's order (manifest.json: the paper's cases in the paper's order),
// any the manifest does not list after them by name.
void order_as_the_suite(std::vector<fs::path>& cases, const nlohmann::json& manifest) {
  std::map<std::string, std::size_t> rank;
  if (manifest.is_object() && manifest.contains("cases") && manifest["cases"].is_array())
    for (const auto& c : manifest["cases"])
      if (c.is_object() && c.contains("name") && c["name"].is_string())
        rank.emplace(c["name"].get<std::string>(), rank.size());
  auto key = [&](const fs::path& p) {
    const auto it = rank.find(p.filename().string());
    return std::pair(it == rank.end() ? rank.size() : it->second, p.filename().string());
  };
  std::sort(cases.begin(), cases.end(),
            [&](const fs::path& a, const fs::path& b) { return key(a) < key(b); });
}

namespace {

// manifest.json's run description, put in the document's title and subtitle; empty if absent.
nlohmann::json read_manifest(const fs::path& dir, Document& doc) {
  const fs::path manifest_file = dir / "manifest.json";
  nlohmann::json manifest;
  if (!fs::exists(manifest_file)) return manifest;
  try {
    manifest = nlohmann::json::parse(results::read_text_file(manifest_file));
  } catch (const nlohmann::json::exception& e) {
    throw ResultsFolderError(manifest_file.string() + ": not valid JSON: " + e.what());
  }
  std::vector<std::string> parts;
  for (const char* key : {"suite", "version", "commit", "threads", "seed", "started"}) {
    if (manifest.contains(key)) {
      const auto& v = manifest[key];
      parts.push_back(std::string(key) + " " + (v.is_string() ? v.get<std::string>() : v.dump()));
    }
  }
  for (std::size_t i = 0; i < parts.size(); ++i) doc.subtitle += (i ? ", " : "") + parts[i];
  if (manifest.contains("suite") && manifest["suite"].is_string()) {
    doc.title += ": " + manifest["suite"].get<std::string>();
  }
  return manifest;
}

// The checks sorted into the report's tables: gating checks, diagnostics, declared deviations,
// seed-ensemble members.
struct CheckTables {
  Table gating{"Cross-checks",
               {"check", "tests", "case", "quantity", "measured", "expected", "result", "meaning"},
               {},
               {}};
  // Reported beside the checks, never deciding the run (category diagnostic).
  Table diagnostics{"Diagnostics (reported, not gating)",
                    {"check", "case", "quantity", "measured", "reference", "within", "meaning"},
                    {},
                    {}};
  // Declared deviations (check_category.hpp): failures traced to a limit of the law, first.
  Table deviations{"Declared deviations",
                   {"check", "case", "measured", "expected", "status", "reason", "evidence"},
                   {},
                   {}};
  // The members of seed ensembles: each specimen's own value, reported, not deciding.
  Table members{"Seed-ensemble members (not gating: the ensemble checks above decide)",
                {"check", "member", "measured", "expected", "alone"},
                {},
                {}};
  std::map<std::string, int> by_category;  // gating checks
};

CheckTables sort_checks(const std::vector<results::Check>& checks, ReportSummary& summary) {
  CheckTables t;
  for (const auto& c : checks) {
    const bool ok = c.pass();
    if (!c.gating && c.category == "diagnostic") {
      t.diagnostics.rows.push_back({c.id, c.case_name, c.quantity, fmt_value(c.measured),
                                    c.expectation(), ok ? "yes" : "no", c.detail});
      t.diagnostics.row_classes.push_back("");
    } else if (c.gating && !c.deviation_reason.empty()) {
      t.deviations.rows.push_back({c.id, c.case_name, fmt_value(c.measured), c.expectation(),
                                   ok ? "PASSES: remove the declaration" : "deviates",
                                   c.deviation_reason, c.deviation_evidence});
      t.deviations.row_classes.push_back(ok ? "fail" : "");
    } else if (!c.gating) {
      t.members.rows.push_back(
          {c.id, c.case_name, fmt_value(c.measured), c.expectation(), ok ? "pass" : "fail"});
      t.members.row_classes.push_back(ok ? "pass" : "fail");
    } else {
      summary.checks++;
      if (!ok) summary.failed_checks++;
      t.by_category[c.category]++;
      const std::string measured =
          fmt_value(c.measured) + (c.ensemble ? " (" + c.ensemble_summary() + ")" : "");
      t.gating.rows.push_back(
          {c.id, c.paragraph.empty() ? c.category : c.category + " " + c.paragraph, c.case_name,
           c.quantity, measured, c.expectation(), ok ? "pass" : "FAIL", c.detail});
      t.gating.row_classes.push_back(ok ? "pass" : "fail");
    }
  }
  return t;
}

// The checks' sections: the summary with every table, the declared deviations, the readings.
void add_check_sections(const std::vector<results::Check>& checks, Document& doc,
                        ReportSummary& summary) {
  CheckTables t = sort_checks(checks, summary);
  Section s{"Summary", {}};
  std::string tests;
  for (const char* category : {"paper", "calibration", "software"})
    if (t.by_category.count(category))
      tests += fmt::format("{}{} {}", tests.empty() ? "" : ", ", t.by_category[category], category);
  s.blocks.push_back(Paragraph{fmt::format(
      "{} checks, {} passed, {} failed{}. A check tests an observation of the paper (its "
      "paragraph named), a band the parameters were calibrated to, or a property of the "
      "code (software); diagnostics are reported below and decide nothing.",
      summary.checks, summary.checks - summary.failed_checks, summary.failed_checks,
      tests.empty() ? "" : " (" + tests + ")")});
  s.blocks.push_back(t.gating);
  if (!t.diagnostics.rows.empty()) s.blocks.push_back(t.diagnostics);
  if (!t.deviations.rows.empty()) {
    const std::size_t n = t.deviations.rows.size();
    Section d{"Declared deviations", {}};
    d.blocks.push_back(Paragraph{fmt::format(
        "{} of the paper {} for a reason a study traced to the law as the paper "
        "writes it; each is declared in the suite file with that reason and its evidence, "
        "and does not fail the run. One that passes is flagged: its declaration should go.",
        n == 1 ? "1 check" : fmt::format("{} checks", n), n == 1 ? "fails" : "fail")});
    d.blocks.push_back(t.deviations);
    doc.sections.push_back(std::move(d));
  }
  if (!t.members.rows.empty()) s.blocks.push_back(t.members);
  doc.sections.push_back(std::move(s));
  if (auto i = interpretations_section(checks)) doc.sections.push_back(std::move(*i));
}

// The case folders (a case.json or a stages.csv), in the suite's order. A `grainwave run` folder
// is its one case; a suite's folder holds one folder per case.
std::vector<fs::path> case_folders(const fs::path& dir, const nlohmann::json& manifest) {
  std::vector<fs::path> cases;
  const bool one_run = fs::exists(dir / "stages.csv");
  if (one_run) cases.push_back(fs::canonical(dir));  // named, even when given as "x/"
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!one_run && entry.is_directory() &&
        (fs::exists(entry.path() / "stages.csv") || fs::exists(entry.path() / "case.json")))
      cases.push_back(entry.path());
  }
  order_as_the_suite(cases, manifest);
  return cases;
}

// "Cases not completed", named at the top (their tables below are partial); returns them.
std::vector<std::string> add_unfinished_section(const std::vector<CaseContext>& contexts,
                                                const std::vector<CaseStatus>& statuses,
                                                Document& doc) {
  std::vector<std::string> unfinished;
  for (std::size_t i = 0; i < contexts.size(); ++i)
    if (const CaseStatus& st = statuses[i]; st.word != "completed")
      unfinished.push_back(contexts[i].name + " (" + st.word +
                           (st.reason.empty() ? "" : ": " + st.reason) + ")");
  if (unfinished.empty()) return unfinished;
  std::string text = fmt::format(
      "{} of {} cases did not complete; their results below are "
      "partial or missing:",
      unfinished.size(), contexts.size());
  for (const std::string& u : unfinished) text += " " + u + ";";
  text.back() = '.';
  doc.sections.insert(doc.sections.begin(), Section{"Cases not completed", {Paragraph{text}}});
  return unfinished;
}

// The case's CSV tables, stages.csv first, then by name.
std::vector<fs::path> case_tables(const fs::path& case_dir) {
  std::vector<fs::path> tables;
  for (const auto& entry : fs::directory_iterator(case_dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".csv")
      tables.push_back(entry.path());
  }
  std::sort(tables.begin(), tables.end(), [](const fs::path& a, const fs::path& b) {
    const bool sa = a.filename() == "stages.csv", sb = b.filename() == "stages.csv";
    return sa != sb ? sa : a < b;
  });
  return tables;
}

// The sentence of a case.json (a case kind's own record), if the folder has one.
std::optional<Paragraph> case_record_sentence(const fs::path& case_dir,
                                              const CaseContext& context) {
  if (!fs::exists(case_dir / "case.json")) return std::nullopt;
  try {
    const auto record = nlohmann::json::parse(results::read_text_file(case_dir / "case.json"));
    std::string text = fmt::format("Kind {}, seed {}, {}, {:.1f} s.", record.value("kind", "?"),
                                   record.value("seed", 0), record.value("status", "?"),
                                   record.value("seconds", 0.0));
    if (!record.value("error", "").empty()) text += " Error: " + record.value("error", "");
    text += strain_measure_sentence(context.summary);
    return Paragraph{text};
  } catch (const nlohmann::json::exception& e) {
    throw ResultsFolderError((case_dir / "case.json").string() + ": " + e.what());
  }
}

// One case's section: its status, record, every table with the figures its columns allow, and
// the probe traces.
Section case_section(const fs::path& case_dir, const CaseContext& context, const CaseStatus& status,
                     const fs::path& figure_dir, ReportSummary& summary) {
  const std::string& name = context.name;
  Section s{case_section_title(name), {}};
  if (status.word != "completed") {
    s.blocks.push_back(Paragraph{fmt::format(
        "This case did not complete ({}{}): what follows is what it wrote before it stopped.",
        status.word, status.reason.empty() ? "" : ": " + status.reason)});
  }
  if (auto p = case_record_sentence(case_dir, context)) s.blocks.push_back(std::move(*p));
  for (const fs::path& file : case_tables(case_dir)) {
    if (is_verdict_file(file)) {
      s.blocks.push_back(Paragraph{picks_sentence(context)});
      continue;
    }
    const results::StageTable table = read_results_table(file);
    const std::string stem = file.stem().string();
    s.blocks.push_back(
        Paragraph{fmt::format("{}/{}: {} rows.", name, file.filename().string(), table.rows())});
    if (stem == "ratios")
      if (auto p = control_ratio_sentence(table)) s.blocks.push_back(std::move(*p));
    for (Block& b : table_figures(context, table, stem, figure_dir, summary.figures))
      s.blocks.push_back(std::move(b));
  }
  for (Block& b : trace_figures(context, figure_dir, summary.figures))
    s.blocks.push_back(std::move(b));
  return s;
}

}  // namespace

ReportSummary render_results_report(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw ResultsFolderError(dir.string() + ": not a folder");
  const fs::path report_dir = dir / "report";
  const fs::path figure_dir = report_dir / "figures";
  ReportSummary summary;
  Document doc;
  doc.title = "grainwave report";
  const nlohmann::json manifest = read_manifest(dir, doc);

  // Checks first: what was expected, what came out.
  const fs::path checks_file = dir / "checks.json";
  std::vector<results::Check> checks;
  if (fs::exists(checks_file)) {
    try {
      checks = results::read_checks(checks_file);
    } catch (const std::runtime_error& e) {
      throw ResultsFolderError(e.what());
    }
    add_check_sections(checks, doc, summary);
  }

  // One section per case folder; every table in it gets the figures whose columns it has.
  const std::vector<fs::path> cases = case_folders(dir, manifest);
  std::vector<CaseContext> contexts;  // what each case folder says of itself, read once
  std::vector<CaseStatus> statuses;
  for (const fs::path& case_dir : cases) {
    contexts.push_back(read_case_context(case_dir));
    statuses.push_back(case_status(case_dir));
  }
  if (auto s = confinement_section(contexts, checks, figure_dir, summary))
    doc.sections.push_back(std::move(*s));
  if (auto s = comparison_curves_section(dir / "comparisons", figure_dir, summary))
    doc.sections.push_back(std::move(*s));
  const std::vector<std::string> unfinished = add_unfinished_section(contexts, statuses, doc);
  if (!checks.empty()) {
    std::vector<std::string> case_names;
    for (const CaseContext& c : contexts) case_names.push_back(c.name);
    doc.sections.insert(doc.sections.begin(), verdict_section(checks, unfinished, case_names));
    doc.contents_after = 1;
  }
  for (std::size_t i = 0; i < cases.size(); ++i) {
    doc.sections.push_back(case_section(cases[i], contexts[i], statuses[i], figure_dir, summary));
    summary.cases++;
  }
  if (summary.cases == 0 && summary.checks == 0) {
    throw ResultsFolderError(dir.string() +
                             ": not a results folder (no checks.json and no <case>/stages.csv)");
  }
  write_report(doc, report_dir);
  summary.html = report_dir / "index.html";
  summary.markdown = report_dir / "report.md";
  return summary;
}

}  // namespace grainwave::reports
