#include "reports/sweep_report.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "reports/document.hpp"
#include "reports/figure.hpp"
#include "results/csv_text.hpp"

namespace grainwave::reports {
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kSeedKey = "specimen.seed";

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

// Parameters as plotted: pressures in MPa, lengths in mm (SI otherwise).
struct DisplayUnit {
  std::string unit;
  double per_si = 1.0;
};

DisplayUnit display_unit(const std::string& si) {
  if (si == "Pa") return {"MPa", 1e-6};
  if (si == "Pa/s") return {"MPa/s", 1e-6};
  if (si == "m") return {"mm", 1e3};
  if (si == "1") return {"", 1.0};
  return {si, 1.0};
}

// The quantities each figure shows, with their axis labels.
const std::vector<std::pair<std::string, std::string>>& headline_quantities() {
  static const std::vector<std::pair<std::string, std::string>> q{
      {"peak_differential_stress_MPa", "peak differential stress q (MPa)"},
      {"E50_GPa", "E50 (GPa)"},
      {"nu50", "ν50"},
      {"peak_axial_strain", "axial strain at the peak"},
      {"cracks_total", "bond failures (cracks)"},
      {"porosity_genesis", "porosity after genesis"}};
  return q;
}

}  // namespace

int SweepTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

SweepTable read_sweep_table(const fs::path& sweep_csv) {
  std::ifstream in(sweep_csv, std::ios::binary);
  if (!in) throw SweepTableError(sweep_csv.string() + ": cannot open the sweep's table");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  auto rows = results::parse_csv(text);
  if (rows.empty() || rows[0].empty() || rows[0][0] != "run")
    throw SweepTableError(sweep_csv.string() + ": not a sweep's table (no `run` column first)");
  SweepTable t;
  t.header = std::move(rows[0]);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].size() != t.header.size())
      throw SweepTableError(fmt::format("{}:{}: {} cells for {} columns", sweep_csv.string(), i + 1,
                                        rows[i].size(), t.header.size()));
    t.rows.push_back(std::move(rows[i]));
  }
  const int status = t.column("status");
  if (status < 0) throw SweepTableError(sweep_csv.string() + ": no `status` column");
  for (int c = 1; c < status; ++c) {
    const std::string& name = t.header[c];
    if (!t.parameters.empty() && t.parameters.back().si_column < 0 &&
        name.starts_with(t.parameters.back().key + "_")) {
      t.parameters.back().si_column = c;
      t.parameters.back().unit = name.substr(t.parameters.back().key.size() + 1);
      continue;
    }
    t.parameters.push_back({name, "", c, -1});
  }
  return t;
}

namespace {

using Parameter = SweepTable::Parameter;

std::vector<std::size_t> completed_rows(const SweepTable& t) {
  std::vector<std::size_t> out;
  const int status = t.column("status");
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (t.rows[i][status] == "completed") out.push_back(i);
  return out;
}

// The parameters a figure's x axis can be: numeric, and with two values or more among the
// completed runs. The seed only when nothing else varies.
std::vector<const Parameter*> x_parameters(const SweepTable& t,
                                           const std::vector<std::size_t>& rows) {
  std::vector<const Parameter*> out;
  const Parameter* seed = nullptr;
  for (const Parameter& p : t.parameters) {
    if (p.si_column < 0) continue;
    std::set<double> values;
    for (std::size_t r : rows)
      if (const double v = to_number(t.rows[r][p.si_column]); std::isfinite(v)) values.insert(v);
    if (values.size() < 2) continue;
    if (p.key == kSeedKey)
      seed = &p;
    else
      out.push_back(&p);
  }
  if (out.empty() && seed) out.push_back(seed);
  return out;
}

// The runs of one series: the same values of every parameter but x and the seed.
std::map<std::string, std::vector<std::size_t>> series_groups(const SweepTable& t,
                                                              const std::vector<std::size_t>& rows,
                                                              const Parameter& x) {
  std::map<std::string, std::vector<std::size_t>> groups;
  for (std::size_t r : rows) {
    std::string label;
    for (const Parameter& p : t.parameters)
      if (&p != &x && p.key != kSeedKey)
        label += (label.empty() ? "" : ", ") + p.key + " = " + t.rows[r][p.text_column];
    groups[label].push_back(r);
  }
  return groups;
}

// The series of one group: each run's point, and where several runs share an x (seeds) their
// mean joined by a line and their min and max as dotted lines.
void add_group_series(Figure& f, const SweepTable& t, const std::vector<std::size_t>& runs,
                      const Parameter& x, int y_column, const std::string& label) {
  const DisplayUnit unit = display_unit(x.unit);
  std::map<double, std::vector<double>> by_x;
  for (std::size_t r : runs) {
    const double xv = to_number(t.rows[r][x.si_column]), yv = to_number(t.rows[r][y_column]);
    if (std::isfinite(xv) && std::isfinite(yv)) by_x[xv * unit.per_si].push_back(yv);
  }
  if (by_x.empty()) return;
  const bool ensemble =
      std::any_of(by_x.begin(), by_x.end(), [](auto& b) { return b.second.size() > 1; });
  const std::string prefix = label.empty() ? "" : label + ": ";
  if (!ensemble) {
    Series s{prefix.empty() ? "runs" : label, {}, {}, style::measured(by_x.size()), false, {}};
    for (const auto& [xv, ys] : by_x) s.x.push_back(xv), s.y.push_back(ys.front());
    f.series.push_back(std::move(s));
    return;
  }
  Series members{prefix + "each run", {}, {}, "points pt 7 ps 0.7", false, {}};
  Series mean{prefix + "mean over seeds", {}, {}, "linespoints lw 2 pt 9 ps 1.2", false, {}};
  Series lo{prefix + "min over seeds", {}, {}, "lines dt 3", false, {}};
  Series hi{prefix + "max over seeds", {}, {}, "lines dt 3", false, {}};
  for (const auto& [xv, ys] : by_x) {
    for (double y : ys) members.x.push_back(xv), members.y.push_back(y);
    double sum = 0.0;
    for (double y : ys) sum += y;
    mean.x.push_back(xv), mean.y.push_back(sum / ys.size());
    lo.x.push_back(xv), lo.y.push_back(*std::min_element(ys.begin(), ys.end()));
    hi.x.push_back(xv), hi.y.push_back(*std::max_element(ys.begin(), ys.end()));
  }
  for (Series* s : {&lo, &hi, &members, &mean}) f.series.push_back(std::move(*s));
}

std::string file_stem(const std::string& text) {
  std::string out;
  for (char ch : text) out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return out;
}

// Quantity against x, one figure per headline quantity the completed runs have.
Section parameter_section(const SweepTable& t, const std::vector<std::size_t>& rows,
                          const Parameter& x, const fs::path& figures, int& count) {
  const DisplayUnit unit = display_unit(x.unit);
  Section section{"Against " + x.key, {}};
  const auto groups = series_groups(t, rows, x);
  for (const auto& [quantity, label] : headline_quantities()) {
    const int y = t.column(quantity);
    if (y < 0) continue;
    Figure f;
    f.name = file_stem(quantity + "_vs_" + x.key);
    f.title = label + " against " + x.key;
    f.x_label = x.key + (unit.unit.empty() ? "" : " (" + unit.unit + ")");
    f.y_label = label;
    for (const auto& [group, runs] : groups) add_group_series(f, t, runs, x, y, group);
    if (f.series.empty()) continue;
    const RenderedFigure r = render_figure(f, figures);
    section.blocks.push_back(FigureBlock{r.svg, f.title});
    ++count;
  }
  return section;
}

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? kNaN : sum / v.size();
}

std::string cell(double v) {
  return std::isfinite(v) ? fmt::format("{:.4g}", v) : "—";
}

// Per group of runs that differ only in their seed: n, and mean, min and max of each headline
// quantity. Empty when no seed is swept.
std::optional<Section> ensemble_section(const SweepTable& t, const std::vector<std::size_t>& rows) {
  const auto seed = std::find_if(t.parameters.begin(), t.parameters.end(),
                                 [](const Parameter& p) { return p.key == kSeedKey; });
  if (seed == t.parameters.end()) return std::nullopt;
  std::map<std::string, std::vector<std::size_t>> groups;
  for (std::size_t r : rows) {
    std::string label;
    for (const Parameter& p : t.parameters)
      if (p.key != kSeedKey)
        label += (label.empty() ? "" : ", ") + p.key + " = " + t.rows[r][p.text_column];
    groups[label.empty() ? "all runs" : label].push_back(r);
  }
  Table table{"mean [min, max] over the seeds of each parameter set", {"parameters", "n"}, {}, {}};
  for (const auto& q : headline_quantities())
    if (t.column(q.first) >= 0) table.header.push_back(q.first);
  for (const auto& [label, runs] : groups) {
    std::vector<std::string> row{label, std::to_string(runs.size())};
    for (const auto& q : headline_quantities()) {
      const int c = t.column(q.first);
      if (c < 0) continue;
      std::vector<double> v;
      for (std::size_t r : runs)
        if (const double x = to_number(t.rows[r][c]); std::isfinite(x)) v.push_back(x);
      row.push_back(v.empty() ? "—"
                              : fmt::format("{} [{}, {}]", cell(mean_of(v)),
                                            cell(*std::min_element(v.begin(), v.end())),
                                            cell(*std::max_element(v.begin(), v.end()))));
    }
    table.rows.push_back(std::move(row));
  }
  return Section{"Seed ensembles", {table}};
}

// Every run: its parameters, status and headline quantities (all columns are in sweep.csv).
Section runs_section(const SweepTable& t) {
  Table table{"one row per run (sweep.csv has every column)", {"run"}, {}, {}};
  std::vector<int> columns;
  for (const Parameter& p : t.parameters) columns.push_back(p.text_column);
  columns.push_back(t.column("status"));
  for (const auto& q : headline_quantities()) columns.push_back(t.column(q.first));
  columns.push_back(t.column("error"));
  columns.erase(std::remove(columns.begin(), columns.end(), -1), columns.end());
  for (int c : columns) table.header.push_back(t.header[c]);
  for (const auto& row : t.rows) {
    std::vector<std::string> cells{row[0]};
    for (int c : columns) {
      const double v = to_number(row[c]);
      cells.push_back(std::isfinite(v) && t.header[c] != kSeedKey ? cell(v) : row[c]);
    }
    table.rows.push_back(std::move(cells));
    table.row_classes.push_back(row[t.column("status")] == "completed" ? "pass" : "fail");
  }
  return Section{"Runs", {table}};
}

}  // namespace

SweepReportSummary render_sweep_report(const fs::path& sweep_csv, const fs::path& dir) {
  const SweepTable t = read_sweep_table(sweep_csv);
  const std::vector<std::size_t> rows = completed_rows(t);
  SweepReportSummary summary;
  summary.runs = static_cast<int>(t.rows.size());
  summary.completed = static_cast<int>(rows.size());
  Document doc;
  doc.title = "Sweep " + fs::absolute(sweep_csv).parent_path().filename().string();
  std::string keys;
  for (const Parameter& p : t.parameters) keys += (keys.empty() ? "" : ", ") + p.key;
  doc.subtitle = fmt::format("{} runs, {} completed; parameters: {}; from {}", summary.runs,
                             summary.completed, keys, sweep_csv.filename().string());
  fs::create_directories(dir / "figures");
  for (const Parameter* x : x_parameters(t, rows))
    doc.sections.push_back(parameter_section(t, rows, *x, dir / "figures", summary.figures));
  if (auto e = ensemble_section(t, rows)) doc.sections.push_back(std::move(*e));
  doc.sections.push_back(runs_section(t));
  write_report(doc, dir);
  summary.html = dir / "index.html";
  summary.markdown = dir / "report.md";
  return summary;
}

}  // namespace grainwave::reports
