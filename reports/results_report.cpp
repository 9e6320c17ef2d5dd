#include "reports/results_report.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "reports/document.hpp"
#include "reports/figure.hpp"
#include "verification/results.hpp"
#include "verification/stage_columns.hpp"

namespace grainwave::reports {
namespace fs = std::filesystem;
namespace col = verification::columns;

namespace {

// A figure of the paper, drawn from whichever of its columns a case has.
struct FigureRule {
  const char* stem;
  const char* title;
  const char* x;
  std::vector<const char*> y;
  std::vector<const char*> y2;  // on the right axis
  const char* y_label;
  const char* y2_label;
};

const std::vector<FigureRule>& figure_rules() {
  static const std::vector<FigureRule> rules{
      {"stress_strain",
       "Axial stress vs axial and lateral strain (Fig 10)",
       col::kEpsZ,
       {col::kSigmaZ},
       {},
       "sigma_z (MPa)",
       ""},
      {"stress_lateral",
       "Axial stress vs lateral strain (Fig 10)",
       col::kEpsX,
       {col::kSigmaZ},
       {},
       "sigma_z (MPa)",
       ""},
      {"bulk_moduli",
       "Mean stress and bulk moduli vs volumetric strain (Fig 11a)",
       col::kEpsV,
       {col::kKStatic, col::kKDynamic},
       {col::kSigmaMean},
       "K (GPa)",
       "sigma_m (MPa)"},
      {"coordination",
       "Coordination number and eps_c,pz vs volumetric strain (Fig 11b)",
       col::kEpsV,
       {col::kCoordination},
       {col::kPlasticIndicator},
       "coordination number",
       "eps_c,pz"},
      {"young_moduli",
       "Static and dynamic Young's moduli vs axial strain (Figs 12-15)",
       col::kEpsZ,
       {col::kEStatic, col::kEDynamic},
       {col::kSigmaZ},
       "E (GPa)",
       "sigma_z (MPa)"},
      {"poisson_ratios",
       "Static and dynamic Poisson ratios vs axial strain (Figs 12-15)",
       col::kEpsZ,
       {col::kNuStatic, col::kNuDynamic},
       {},
       "Poisson ratio",
       ""},
      {"cracks",
       "Cracks by mode vs axial strain (Figs 12-15)",
       col::kEpsZ,
       {col::kCracksTensile, col::kCracksCompressive, col::kCracksShear},
       {col::kCoordination},
       "cracks",
       "coordination number"},
      {"stress_path",
       "Horizontal vs axial stress (Fig 17)",
       col::kSigmaZ,
       {col::kSigmaX},
       {},
       "sigma_h (MPa)",
       ""},
      {"velocities",
       "P and S velocities vs mean stress (Fig 18)",
       col::kSigmaMean,
       {col::kVp, col::kVs},
       {},
       "velocity (m/s)",
       ""},
      {"inverse_p",
       "1/P vs mean stress (Fig 19)",
       col::kSigmaMean,
       {col::kInverseP},
       {},
       "1/P (GPa)",
       ""},
      // Single-contact loops of the contact-laws suite (verification/contact_loops_case.cpp).
      {"normal_force",
       "Normal force vs normal displacement, DEM law and exact (Fig 6)",
       "u_n_um",
       {"F_n_N", "F_n_reference_N"},
       {},
       "F_n (N)",
       ""},
      {"shear_force",
       "Shear force vs shear displacement, DEM law and exact",
       "u_s_um",
       {"F_s_N", "F_s_reference_N"},
       {},
       "F_s (N)",
       ""},
      // Exact lattice cases (verification/lattice_*_case.cpp); their y columns are their own, so
      // these figures appear only for their tables.
      {"lattice_log_velocities",
       "log10 V vs log10 sigma_m (lattice scaling; slope = exponent)",
       "log10_sigma_m_MPa",
       {"log10_Vp_m_s", "log10_Vp_exact_m_s", "log10_Vs_m_s", "log10_Vs_exact_m_s"},
       {},
       "log10 V (m/s)",
       ""},
      {"lattice_pressure",
       "Lattice mean stress vs volumetric strain, DEM and exact",
       col::kEpsV,
       {"sigma_m_dem_MPa", "sigma_m_exact_MPa"},
       {},
       "sigma_m (MPa)",
       ""},
  };
  return rules;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int finite_count(const std::vector<double>& v) {
  return static_cast<int>(
      std::count_if(v.begin(), v.end(), [](double x) { return std::isfinite(x); }));
}

std::string fmt_value(double v) {
  return std::isfinite(v) ? fmt::format("{:.6g}", v) : "—";
}

}  // namespace

ReportSummary render_results_report(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw ResultsFolderError(dir.string() + ": not a folder");
  const fs::path report_dir = dir / "report";
  const fs::path figure_dir = report_dir / "figures";
  ReportSummary summary;

  Document doc;
  doc.title = "grainwave report";
  const fs::path manifest_file = dir / "manifest.json";
  nlohmann::json manifest;
  if (fs::exists(manifest_file)) {
    try {
      manifest = nlohmann::json::parse(slurp(manifest_file));
    } catch (const nlohmann::json::parse_error& e) {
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
  }

  // Checks first: what was expected, what came out.
  const fs::path checks_file = dir / "checks.json";
  if (fs::exists(checks_file)) {
    std::vector<verification::Check> checks;
    try {
      checks = verification::read_checks(checks_file);
    } catch (const std::runtime_error& e) {
      throw ResultsFolderError(e.what());
    }
    Table t{"Cross-checks",
            {"check", "case", "quantity", "measured", "expected", "result", "meaning"},
            {},
            {}};
    for (const auto& c : checks) {
      const bool ok = c.pass();
      summary.checks++;
      if (!ok) summary.failed_checks++;
      t.rows.push_back({c.id, c.case_name, c.quantity, fmt_value(c.measured), c.expectation(),
                        ok ? "pass" : "FAIL", c.detail});
      t.row_classes.push_back(ok ? "pass" : "fail");
    }
    Section s{"Summary", {}};
    s.blocks.push_back(
        Paragraph{fmt::format("{} checks, {} passed, {} failed.", summary.checks,
                              summary.checks - summary.failed_checks, summary.failed_checks)});
    s.blocks.push_back(t);
    doc.sections.push_back(std::move(s));
  }

  // One section per case folder (a case.json or a stages.csv), in name order; every table in
  // it (stages.csv first) gets the figures whose columns it has.
  std::vector<fs::path> cases;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_directory() &&
        (fs::exists(entry.path() / "stages.csv") || fs::exists(entry.path() / "case.json"))) {
      cases.push_back(entry.path());
    }
  }
  std::sort(cases.begin(), cases.end());
  for (const fs::path& case_dir : cases) {
    const std::string name = case_dir.filename().string();
    Section s{"Case " + name, {}};
    std::vector<fs::path> tables;
    for (const auto& entry : fs::directory_iterator(case_dir)) {
      if (entry.is_regular_file() && entry.path().extension() == ".csv")
        tables.push_back(entry.path());
    }
    std::sort(tables.begin(), tables.end(), [](const fs::path& a, const fs::path& b) {
      const bool sa = a.filename() == "stages.csv", sb = b.filename() == "stages.csv";
      return sa != sb ? sa : a < b;
    });
    if (fs::exists(case_dir / "case.json")) {
      try {
        const auto record = nlohmann::json::parse(slurp(case_dir / "case.json"));
        std::string text = fmt::format("Kind {}, seed {}, {}, {:.1f} s.", record.value("kind", "?"),
                                       record.value("seed", 0), record.value("status", "?"),
                                       record.value("seconds", 0.0));
        if (!record.value("error", "").empty()) text += " Error: " + record.value("error", "");
        s.blocks.push_back(Paragraph{text});
      } catch (const nlohmann::json::exception& e) {
        throw ResultsFolderError((case_dir / "case.json").string() + ": " + e.what());
      }
    }
    for (const fs::path& file : tables) {
      const verification::StageTable table = [&] {
        try {
          return verification::StageTable::read(file);
        } catch (const std::exception& e) {
          throw ResultsFolderError(e.what());
        }
      }();
      const std::string stem = file.stem().string();
      s.blocks.push_back(
          Paragraph{fmt::format("{}/{}: {} rows.", name, file.filename().string(), table.rows())});
      for (const FigureRule& rule : figure_rules()) {
        if (!table.has_column(rule.x)) continue;
        const auto x = table.column(rule.x);
        Figure f;
        f.name = stem == "stages" ? name + "_" + rule.stem : name + "_" + stem + "_" + rule.stem;
        f.title = rule.title;
        f.x_label = rule.x;
        f.y_label = rule.y_label;
        f.y2_label = rule.y2_label;
        auto add = [&](const char* column, bool right) {
          if (!table.has_column(column)) return;
          const auto y = table.column(column);
          if (finite_count(y) < 2) return;
          f.series.push_back({column, x, y, "lines", right});
        };
        for (const char* c : rule.y) add(c, false);
        if (f.series.empty()) continue;  // the right axis alone does not make the figure
        for (const char* c : rule.y2) add(c, true);
        const RenderedFigure r = render_figure(f, figure_dir);
        s.blocks.push_back(FigureBlock{
            r.svg, std::string(rule.title) + " — " + name + "/" + file.filename().string()});
        summary.figures++;
      }
    }
    doc.sections.push_back(std::move(s));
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
