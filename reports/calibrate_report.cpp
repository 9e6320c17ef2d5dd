#include "reports/calibrate_report.hpp"

#include <fmt/core.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reports/document.hpp"
#include "reports/figure.hpp"
#include "results/csv_text.hpp"

namespace grainwave::reports {
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CalibrateFolderError(file.string() + ": cannot open (not a calibration folder?)");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

double to_number(const std::string& text) {
  if (text.empty()) return kNaN;
  std::size_t used = 0;
  try {
    const double v = std::stod(text, &used);
    return used == text.size() ? v : kNaN;
  } catch (const std::exception&) {
    return kNaN;
  }
}

double number_of(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : kNaN;
}

std::string cell(double v, const char* format = "{:.4g}") {
  return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : "—";
}

// The unit a person reads a value of SI unit `si` in, near `reference`: pressures in MPa, or
// GPa from 1 GPa on (a modulus).
struct Display {
  std::string unit;
  double per_si = 1.0;
};
Display display(const std::string& si, double reference) {
  if (si == "Pa") return std::abs(reference) >= 1e9 ? Display{"GPa", 1e-9} : Display{"MPa", 1e-6};
  if (si == "Pa/s") return {"MPa/s", 1e-6};
  return {si == "1" ? "" : si, 1.0};
}

std::string shown(double si, const Display& d) {
  return cell(si * d.per_si, "{:.5g}") + (d.unit.empty() ? "" : " " + d.unit);
}

struct Evaluations {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  }
  std::vector<double> values(int c) const {
    std::vector<double> v;
    for (const auto& r : rows) v.push_back(c >= 0 && c < int(r.size()) ? to_number(r[c]) : kNaN);
    return v;
  }
};

Evaluations read_evaluations(const fs::path& csv) {
  auto rows = results::parse_csv(read_text(csv));
  if (rows.empty() || rows[0].empty() || rows[0][0] != "evaluation")
    throw CalibrateFolderError(csv.string() +
                               ": not a calibration's evaluations (no `evaluation` "
                               "column first)");
  Evaluations e;
  e.header = std::move(rows[0]);
  e.rows.assign(rows.begin() + 1, rows.end());
  if (e.column("chi_square") < 0 || e.column("best_chi_square") < 0)
    throw CalibrateFolderError(csv.string() + ": no chi_square columns");
  return e;
}

Section result_section(const nlohmann::json& j) {
  Section s{"Result", {}};
  std::string text = fmt::format("Status: {} ({}).", j.value("status", "?"), j.value("reason", ""));
  if (j.contains("chi_square"))
    text += fmt::format(
        " χ² = {} with {} degrees of freedom, at {} (of {} evaluations, {} "
        "iterations). Uncertainties (1σ): {}.",
        cell(number_of(j, "chi_square")), j.value("dof", 0), j.value("best_evaluation", "?"),
        j.value("evaluations", 0), j.value("iterations", 0), j.value("covariance_scaling", ""));
  s.blocks.push_back(Paragraph{text});
  Table t{"fitted parameters",
          {"parameter", "start", "min", "max", "fitted", "1σ", "at a bound"},
          {},
          {}};
  for (const nlohmann::json& p : j.value("parameters", nlohmann::json::array())) {
    const Display unit = display(p.value("si_unit", "1"), number_of(p, "max_si"));
    t.rows.push_back({p.value("key", ""), p.value("start", ""), p.value("min", ""),
                      p.value("max", ""), shown(number_of(p, "value_si"), unit),
                      shown(number_of(p, "uncertainty_si"), unit),
                      p.contains("at_bound") ? (p["at_bound"].get<bool>() ? "yes" : "no") : "—"});
  }
  s.blocks.push_back(t);
  return s;
}

Section misfit_section(const nlohmann::json& j) {
  Table t{"at the best point; residual = (model − target)/σ",
          {"target", "model", "target value", "σ", "residual"},
          {},
          {}};
  for (const nlohmann::json& e : j.value("targets", nlohmann::json::array())) {
    const Display unit = display(e.value("si_unit", "1"), number_of(e, "value_si"));
    const double r = number_of(e, "normalised_residual");
    t.rows.push_back({e.value("target", ""), shown(number_of(e, "model_si"), unit),
                      shown(number_of(e, "value_si"), unit), shown(number_of(e, "sigma_si"), unit),
                      cell(r, "{:+.2f}")});
    t.row_classes.push_back(std::isfinite(r) && std::abs(r) <= 2.0 ? "pass" : "fail");
  }
  return Section{"Misfit", {t}};
}

// χ² of every evaluation, and the optimiser's path (the least so far of start and trials).
FigureBlock chi_square_figure(const Evaluations& e, const fs::path& figures) {
  Figure f;
  f.name = "chi_square_history";
  f.title = "χ² per evaluation";
  f.x_label = "evaluation";
  f.y_label = "χ²";
  f.log_y = true;
  Series all{"every evaluation", {}, {}, style::kFlagged, false, {}};
  Series best{"least so far (start and trial steps)", {}, {}, "steps lw 2", false, {}};
  const std::vector<double> chi = e.values(e.column("chi_square")),
                            low = e.values(e.column("best_chi_square"));
  for (std::size_t i = 0; i < chi.size(); ++i) {
    if (std::isfinite(chi[i]) && chi[i] > 0) all.x.push_back(i + 1), all.y.push_back(chi[i]);
    if (std::isfinite(low[i]) && low[i] > 0) best.x.push_back(i + 1), best.y.push_back(low[i]);
  }
  f.series = {all, best};
  return FigureBlock{render_figure(f, figures).svg, f.title};
}

// A parameter's value at every evaluation; `p` is its calibrate.json entry.
FigureBlock parameter_figure(const Evaluations& e, int column, const nlohmann::json& p,
                             const fs::path& figures) {
  const std::string name = p.value("key", e.header[column]);
  const Display d = display(p.value("si_unit", "1"), number_of(p, "max_si"));
  Figure f;
  f.name = "path_" + std::to_string(column);
  f.title = name + " per evaluation";
  f.x_label = "evaluation";
  f.y_label = name + (d.unit.empty() ? "" : " (" + d.unit + ")");
  Series s{name, {}, {}, style::measured(e.rows.size()), false, {}};
  const std::vector<double> v = e.values(column);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (std::isfinite(v[i])) s.x.push_back(i + 1), s.y.push_back(v[i] * d.per_si);
  f.series = {s};
  return FigureBlock{render_figure(f, figures).svg, f.title};
}

Section evaluations_table(const Evaluations& e) {
  Table t{"one row per evaluation (evaluations.csv)", e.header, {}, {}};
  for (const auto& row : e.rows) {
    std::vector<std::string> cells;
    for (const std::string& c : row) {
      const double v = to_number(c);
      cells.push_back(std::isfinite(v) ? cell(v, "{:.6g}") : c);
    }
    t.rows.push_back(std::move(cells));
  }
  return Section{"Evaluations", {t}};
}

}  // namespace

CalibrateReportSummary render_calibrate_report(const fs::path& folder, const fs::path& dir) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text(folder / "calibrate.json"));
  } catch (const nlohmann::json::exception& e) {
    throw CalibrateFolderError((folder / "calibrate.json").string() + ": " + e.what());
  }
  if (!j.is_object() || !j.contains("calibrate"))
    throw CalibrateFolderError((folder / "calibrate.json").string() + ": not a calibration's");
  const Evaluations e = read_evaluations(folder / "evaluations.csv");
  CalibrateReportSummary summary;
  summary.evaluations = static_cast<int>(e.rows.size());
  Document doc;
  doc.title = "Calibration " + j.value("calibrate", std::string("?"));
  const std::string description = j.value("description", "");
  doc.subtitle =
      fmt::format("{}grainwave {} ({}); {}", description.empty() ? "" : description + "; ",
                  j.value("version", ""), j.value("commit", ""), j.value("command_line", ""));
  fs::create_directories(dir / "figures");
  doc.sections.push_back(result_section(j));
  doc.sections.push_back(misfit_section(j));
  Section history{"Chi-square history", {}};
  if (!e.rows.empty()) {
    history.blocks.push_back(chi_square_figure(e, dir / "figures"));
    ++summary.figures;
    // The parameter columns: between `purpose` and the first target's.
    const nlohmann::json parameters = j.value("parameters", nlohmann::json::array());
    for (std::size_t c = 2; c < 2 + parameters.size() && c < e.header.size(); ++c) {
      history.blocks.push_back(
          parameter_figure(e, static_cast<int>(c), parameters[c - 2], dir / "figures"));
      ++summary.figures;
    }
  }
  doc.sections.push_back(std::move(history));
  doc.sections.push_back(evaluations_table(e));
  write_report(doc, dir);
  summary.html = dir / "index.html";
  summary.markdown = dir / "report.md";
  return summary;
}

}  // namespace grainwave::reports
