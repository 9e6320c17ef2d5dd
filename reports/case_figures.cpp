#include "reports/case_figures.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>
#include <utility>

#include "common/nan.hpp"
#include "reports/figure.hpp"
#include "reports/line_fit.hpp"
#include "reports/results_report.hpp"
#include "results/column_dictionary.hpp"
#include "results/stage_columns.hpp"
#include "results/trace_header.hpp"

namespace grainwave::reports {
namespace fs = std::filesystem;
namespace col = results::columns;

namespace {

// The path types of verification/case_file.cpp a figure is drawn for.
constexpr const char* kHydrostatic = "hydrostatic";
constexpr const char* kTriaxial = "triaxial";
constexpr const char* kUniaxial = "uniaxial-strain";
constexpr const char* kGeneral = "general";

// A figure of the paper, drawn from whichever of its columns a table has.
struct FigureRule {
  const char* stem;
  const char* title;
  const char* x;
  std::vector<const char*> y;
  std::vector<const char*> y2 = {};  // on the right axis
  const char* y_label = "";
  const char* y2_label = "";
  const char* x_label = nullptr;  // unset: the dictionary's label of `x`
  // Set: the rule draws only from the table of this stem, and that table only from such rules
  // (its columns share names with stages.csv, whose figures it would repeat).
  const char* table = nullptr;
  // Set: the figure is drawn only where this column has data (a reference the others are read
  // against: without it the figure would repeat another).
  const char* required = nullptr;
  // The path types it means something for (empty: every one, and tables of no stress path).
  std::vector<const char*> paths = {};
  bool peak_marker = false;       // mark the peak of the first y series (when reached)
  bool fitted_line = false;       // a least-squares line through the first y series
  bool reference_slopes = false;  // log-log: slopes 1/6 (Hertz) and 1/4 (power 2)
  // Set: when every y series is zero in every row, this sentence replaces the figure.
  const char* when_zero = nullptr;
};

// The figures of a stress path's stages.csv (the paper's Figs 10-19).
void add_stage_rules(std::vector<FigureRule>& rules) {
  rules.insert(
      rules.end(),
      {{.stem = "stress_strain",
        .title = "Axial stress vs axial strain (Fig 10)",
        .x = col::kEpsZ,
        .y = {col::kSigmaZ},
        .y_label = "axial stress σ_z (MPa)",
        .peak_marker = true},
       {.stem = "stress_lateral",
        .title = "Axial stress vs lateral strain (Fig 10)",
        .x = col::kEpsX,
        .y = {col::kSigmaZ},
        .y_label = "axial stress σ_z (MPa)",
        .paths = {kTriaxial, kGeneral},
        .peak_marker = true},
       {.stem = "bulk_moduli",
        .title = "Mean stress and bulk moduli vs volumetric strain (Fig 11a)",
        .x = col::kEpsV,
        .y = {col::kKStatic, col::kKDynamic},
        .y2 = {col::kSigmaMean},
        .y_label = "bulk modulus K (GPa)",
        .y2_label = "mean stress σ_m (MPa)",
        .paths = {kHydrostatic, kGeneral}},
       {.stem = "coordination",
        .title = "Coordination number and eps_c,pz vs volumetric strain (Fig 11b)",
        .x = col::kEpsV,
        .y = {col::kCoordination},
        .y2 = {col::kPlasticIndicator},
        .y_label = "coordination number",
        .y2_label = "plastic indicator ε_c,pz"},
       {.stem = "young_moduli",
        .title = "Static and dynamic Young's moduli vs axial strain (Figs 12-15)",
        .x = col::kEpsZ,
        .y = {col::kEStatic, col::kEDynamic},
        .y2 = {col::kSigmaZ},
        .y_label = "Young's modulus E (GPa)",
        .y2_label = "axial stress σ_z (MPa)",
        .paths = {kTriaxial, kGeneral}},
       {.stem = "poisson_ratios",
        .title = "Static and dynamic Poisson ratios vs axial strain (Figs 12-15)",
        .x = col::kEpsZ,
        .y = {col::kNuStatic, col::kNuDynamic},
        .y_label = "Poisson ratio ν",
        .paths = {kTriaxial, kGeneral}},
       {.stem = "uniaxial_moduli",
        .title = "Static and dynamic uniaxial-strain moduli vs axial strain",
        .x = col::kEpsZ,
        .y = {col::kHStatic, col::kHDynamic},
        .y2 = {col::kSigmaZ},
        .y_label = "uniaxial-strain modulus H (GPa)",
        .y2_label = "axial stress σ_z (MPa)",
        .paths = {kUniaxial}},
       {.stem = "cracks",
        .title = "Cracks by mode vs axial strain (Figs 12-15)",
        .x = col::kEpsZ,
        .y = {col::kCracksTensile, col::kCracksCompressive, col::kCracksShear},
        .y2 = {col::kCoordination},
        .y_label = "broken bonds (count)",
        .y2_label = "coordination number",
        .when_zero = "No bond broke on this path: cracks_tensile, cracks_compressive and "
                     "cracks_shear are 0 at every stage (no crack figure)."},
       {.stem = "stress_path",
        .title = "Horizontal vs axial stress (Fig 17)",
        .x = col::kSigmaZ,
        .y = {col::kSigmaX},
        .y_label = "horizontal stress σ_x (MPa)",
        .paths = {kUniaxial, kGeneral}},
       {.stem = "velocities",
        .title = "P and S velocities vs mean stress (Fig 18)",
        .x = col::kSigmaMean,
        .y = {col::kVp, col::kVs},
        .y_label = "velocity (m/s)"},
       // The relaxed elastic reference (lab/elastic_stiffness.hpp) beside the wave moduli
       // (H_dynamic = ρVp², G_dynamic = ρVs²), the static tangents and the affine estimate.
       {.stem = "elastic_reference_bulk",
        .title = "Bulk moduli: static, dynamic (waves), relaxed elastic tangent, affine",
        .x = col::kSigmaMean,
        .y = {col::kKStatic, col::kKDynamic, col::kKElastic, col::kKAffine},
        .y_label = "bulk modulus K (GPa)",
        .required = col::kKElastic},
       {.stem = "elastic_reference_waves",
        .title = "Wave moduli rho Vp^2, rho Vs^2 against the relaxed elastic M and G",
        .x = col::kSigmaMean,
        .y = {col::kHDynamic, col::kMElastic, col::kGDynamic, col::kGElastic},
        .y_label = "modulus (GPa)",
        .required = col::kMElastic},
       {.stem = "inverse_p",
        .title = "1/P vs mean stress (Fig 19)",
        .x = col::kSigmaMean,
        .y = {col::kInverseP},
        .y_label = "1/P (GPa)",
        .paths = {kHydrostatic, kGeneral},
        .fitted_line = true}});
}

// Single-contact loops and exact lattice cases.
void add_exact_case_rules(std::vector<FigureRule>& rules) {
  rules.insert(
      rules.end(),
      {// Single-contact loops of the contact-laws suite (verification/contact_loops_case.cpp).
       {.stem = "normal_force",
        .title = "Normal force vs normal displacement, DEM law and exact (Fig 6)",
        .x = "u_n_um",
        .y = {"F_n_N", "F_n_reference_N"},
        .y_label = "normal force F_n (N)"},
       {.stem = "shear_force",
        .title = "Shear force vs shear displacement, DEM law and exact",
        .x = "u_s_um",
        .y = {"F_s_N", "F_s_reference_N"},
        .y_label = "shear force F_s (N)"},
       // Exact lattice cases (verification/lattice_*_case.cpp); their y columns are their own, so
       // these figures appear only for their tables.
       {.stem = "lattice_log_velocities",
        .title = "log10 V vs log10 sigma_m (lattice scaling; slope = exponent)",
        .x = "log10_sigma_m_MPa",
        .y = {"log10_Vp_m_s", "log10_Vp_exact_m_s", "log10_Vs_m_s", "log10_Vs_exact_m_s"},
        .y_label = "log10 velocity (m/s)",
        .x_label = "log10 mean stress σ_m (MPa)",
        .reference_slopes = true}});
}

// Random packs, the elastic control's ratios and the lattice's pressure.
void add_pack_and_control_rules(std::vector<FigureRule>& rules) {
  rules.insert(
      rules.end(),
      {// Random packs of the scaling suite (verification/pack_scaling_case.cpp): DEM, EMT with the
       // DEM's own Z(σ), φ(σ), and the fitted lines (slope = the DEM exponent).
       {.stem = "pack_log_velocities",
        .title = "log10 V vs log10 sigma_m (random pack: DEM, EMT with the DEM's Z, fitted lines)",
        .x = "log10_sigma_m_MPa",
        .y = {"log10_Vp_m_s", "log10_Vp_fit_m_s", "log10_Vp_emt_m_s", "log10_Vs_m_s",
              "log10_Vs_fit_m_s", "log10_Vs_emt_m_s"},
        .y_label = "log10 velocity (m/s)",
        .x_label = "log10 mean stress σ_m (MPa)",
        .table = "pack_scaling",
        .reference_slopes = true},
       {.stem = "pack_affine_moduli",
        .title = "Dynamic and affine (contact-list) moduli vs mean stress (cross-check 4)",
        .x = col::kSigmaMean,
        .y = {col::kKDynamic, col::kKAffine, col::kGDynamic, col::kGAffine},
        .y2 = {col::kCoordinationInterior},
        .y_label = "modulus (GPa)",
        .y2_label = "coordination number",
        .table = "pack_scaling"},
       // The frozen-plasticity control (verification/elastic_control.hpp): each static/dynamic
       // ratio of the case, of its elastic control at the same stage, and their quotient.
       {.stem = "control_ratios_bulk",
        .title =
            "K_static/K_dynamic: the case, its elastic control (plasticity frozen), normalised",
        .x = col::kSigmaMean,
        .y = {"k_ratio", "k_ratio_control", "k_ratio_normalised"},
        .y_label = "K_static / K_dynamic",
        .table = "ratios"},
       {.stem = "control_ratios_deviatoric",
        .title = "E and nu static/dynamic: the case, its elastic control, normalised",
        .x = col::kEpsZ,
        .y = {"e_ratio", "e_ratio_control", "e_ratio_normalised", "nu_ratio", "nu_ratio_control",
              "nu_ratio_normalised", "h_ratio", "h_ratio_control", "h_ratio_normalised"},
        .y_label = "static / dynamic",
        .table = "ratios"},
       {.stem = "lattice_pressure",
        .title = "Lattice mean stress vs volumetric strain, DEM and exact",
        .x = col::kEpsV,
        .y = {"sigma_m_dem_MPa", "sigma_m_exact_MPa"},
        .y_label = "mean stress σ_m (MPa)"}});
}

const std::vector<FigureRule>& figure_rules() {
  static const std::vector<FigureRule> rules = [] {
    std::vector<FigureRule> r{
        // verify peers: both codes' plate stresses on one figure (verification/peer_codes.hpp).
        {.stem = "plates",
         .title = "Plate stresses of grainwave and the peer code (a colour pair: one plate)",
         .x = "strain",
         .y = {"sigma_z_grainwave_MPa", "sigma_z_peer_MPa", "sigma_x_grainwave_MPa",
               "sigma_x_peer_MPa"},
         .y_label = "plate stress (MPa)",
         .table = "curves"}};
    add_stage_rules(r);
    add_exact_case_rules(r);
    add_pack_and_control_rules(r);
    return r;
  }();
  return rules;
}

int finite_count(const std::vector<double>& v) {
  return static_cast<int>(
      std::count_if(v.begin(), v.end(), [](double x) { return std::isfinite(x); }));
}

// A reference is read against, a measurement is read: exact answers, fits, effective-medium
// predictions, the relaxed elastic tangent and the affine estimate are references.
bool is_reference_column(const std::string& name) {
  for (const char* part : {"_exact", "_reference", "_fit", "_emt", "_affine", "_elastic_"})
    if (name.find(part) != std::string::npos) return true;
  return false;
}

std::string legend(const std::string& column) {
  const results::ColumnInfo* info = results::describe_stage_column(column);
  return info && !info->symbol.empty() ? info->symbol : column;
}

// A column's finite points only, so that a measurement at some stages is still one line;
// styled by the column's role, labelled by its symbol (or by `label` when given).
Series finite_series(const std::string& column, const std::vector<double>& x,
                     const std::vector<double>& y, bool right, const std::string& label = "") {
  Series s{label.empty() ? legend(column) : label, {}, {}, "", right, {}};
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      s.x.push_back(x[i]);
      s.y.push_back(y[i]);
    }
  s.style = is_reference_column(column) ? style::kReference : style::measured(s.x.size());
  return s;
}

bool drawn_for(const FigureRule& rule, const CaseContext& c) {
  if (rule.paths.empty() || c.path_type.empty()) return true;
  return std::any_of(rule.paths.begin(), rule.paths.end(),
                     [&](const char* p) { return c.path_type == p; });
}

// The peak of a series (its largest y), as one marked point.
Series peak_series(const Series& s) {
  const auto top = std::max_element(s.y.begin(), s.y.end());
  const std::size_t i = static_cast<std::size_t>(top - s.y.begin());
  return {fmt::format("peak {:.4g} MPa", *top), {s.x[i]}, {s.y[i]}, style::kMarker, false, {}};
}

// The least-squares line through a series (the fit the 1/P checks use, reports/line_fit.hpp),
// over its x range, its R² in the legend.
Series fitted_line(const Series& s) {
  const LineFit fit = fit_line(s.x, s.y);
  const auto [lo, hi] = std::minmax_element(s.x.begin(), s.x.end());
  return {fmt::format("least-squares line (R² = {:.3f})", fit.r_squared),
          {*lo, *hi},
          {fit.intercept + fit.slope * *lo, fit.intercept + fit.slope * *hi},
          style::kReference,
          false,
          {}};
}

// log V = const + n log σ through the series' first point: the exponents of Hertz (1/6) and of
// the power-2 law (1/4) a log-log velocity curve is read against.
std::vector<Series> reference_slopes(const Series& s) {
  const auto [lo, hi] = std::minmax_element(s.x.begin(), s.x.end());
  std::vector<Series> out;
  // Black, dotted and dash-dotted: guides, not data, and never one of the series' colours.
  for (const auto& [n, name, dash] : {std::tuple{1.0 / 6.0, "slope 1/6 (Hertz)", 3},
                                      std::tuple{1.0 / 4.0, "slope 1/4 (power 2)", 4}})
    out.push_back({name,
                   {*lo, *hi},
                   {s.y.front() + n * (*lo - s.x.front()), s.y.front() + n * (*hi - s.x.front())},
                   fmt::format("lines lw 1.5 dt {} lc rgb '#000000'", dash),
                   false,
                   {}});
  return out;
}

// The reference picker's (or every picker's) inadmissible picks of one wave at the table's
// stages: measured, judged not to be the wave, shown as flagged points, never part of a curve.
std::optional<Series> inadmissible_series(const CaseContext& c, const results::StageTable& t,
                                          char wave, bool any_picker = false) {
  if (!t.has_column(col::kStage) || !t.has_column(col::kSigmaMean)) return std::nullopt;
  std::map<int, double> stress;
  const auto stages = t.column(col::kStage), sigma = t.column(col::kSigmaMean);
  for (std::size_t i = 0; i < stages.size(); ++i) stress[static_cast<int>(stages[i])] = sigma[i];
  Series s{fmt::format("V{} inadmissible ({})", wave == 'P' ? 'p' : 's',
                       any_picker ? "any picker" : c.reference_picker),
           {},
           {},
           style::kFlagged,
           false,
           {}};
  for (const PickRow& p : c.picks) {
    if (p.admissible || (!any_picker && p.picker != c.reference_picker) || p.pulse.empty() ||
        p.pulse[0] != wave || !std::isfinite(p.velocity) || !stress.count(p.stage))
      continue;
    s.x.push_back(stress[p.stage]);
    s.y.push_back(p.velocity);
  }
  if (s.x.empty()) return std::nullopt;
  return s;
}

// Flagged points are drawn on the measurement's scale: a pick at ten times the wave speed would
// otherwise squeeze every admissible curve onto the axis. Those outside are counted in the
// legend ("3 off scale") and stay in the figure's .csv.
void scale_to_the_measured(Figure& f) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series& s : f.series)
    if (!s.right_axis && s.style != style::kFlagged)
      for (double y : s.y) lo = std::min(lo, y), hi = std::max(hi, y);
  if (!(hi > lo)) return;
  const double pad = 0.1 * (hi - lo);
  f.y_range = std::pair{lo - pad, hi + pad};
  for (Series& s : f.series) {
    if (s.style != style::kFlagged) continue;
    const auto off = std::count_if(s.y.begin(), s.y.end(), [&](double y) {
      return y < f.y_range->first || y > f.y_range->second;
    });
    if (off > 0) s.label += fmt::format(", {} off scale", off);
  }
}

bool all_zero(const Figure& f, std::size_t series) {
  for (std::size_t k = 0; k < series; ++k)
    for (double v : f.series[k].y)
      if (v != 0.0) return false;
  return true;
}

// One rule on one table: the figure, a sentence instead of it, or nothing.
std::optional<Block> rule_figure(const FigureRule& rule, const CaseContext& c,
                                 const results::StageTable& table, const std::string& stem,
                                 const fs::path& figure_dir, int& figures) {
  if (!table.has_column(rule.x) || !drawn_for(rule, c)) return std::nullopt;
  if (rule.required &&
      (!table.has_column(rule.required) || finite_count(table.column(rule.required)) < 2))
    return std::nullopt;
  const auto x = table.column(rule.x);
  Figure f;
  f.name = stem == "stages" ? c.name + "_" + rule.stem : c.name + "_" + stem + "_" + rule.stem;
  f.title = rule.title;
  f.x_label = rule.x_label ? rule.x_label : results::axis_label(rule.x);
  f.y_label = rule.y_label;
  f.y2_label = rule.y2_label;
  for (const char* column : rule.y)
    if (table.has_column(column) && finite_count(table.column(column)) >= 2)
      f.series.push_back(finite_series(column, x, table.column(column), false));
  if (f.series.empty()) return std::nullopt;  // the right axis alone does not make the figure
  const std::size_t left = f.series.size();
  if (rule.when_zero && all_zero(f, left)) return Paragraph{rule.when_zero};
  // References first: drawn underneath, the measurement's markers on top.
  std::stable_partition(f.series.begin(), f.series.end(),
                        [](const Series& s) { return s.style == style::kReference; });
  // A copy: the series added below may move the vector's elements.
  const auto measured = std::find_if(f.series.begin(), f.series.end(),
                                     [](const Series& s) { return s.style != style::kReference; });
  const Series first = measured == f.series.end() ? f.series.front() : *measured;
  if (rule.peak_marker && c.peak_reached) f.series.push_back(peak_series(first));
  if (rule.fitted_line && first.x.size() >= 3)
    f.series.insert(f.series.begin(), fitted_line(first));
  if (rule.reference_slopes)
    for (Series& s : reference_slopes(first)) f.series.push_back(std::move(s));
  if (rule.stem == std::string("velocities") && stem == "stages") {
    for (char wave : {'P', 'S'})
      if (auto s = inadmissible_series(c, table, wave)) f.series.push_back(std::move(*s));
    scale_to_the_measured(f);
  }
  for (const char* column : rule.y2)
    if (table.has_column(column) && finite_count(table.column(column)) >= 2)
      f.series.push_back(finite_series(column, x, table.column(column), true));
  const RenderedFigure r = render_figure(f, figure_dir);
  figures++;
  return FigureBlock{r.svg, f.title + " — " + c.name + "/" + stem + ".csv"};
}

// Fig 16: the local volumetric strain over the mid ZOX slice of a segment, one point per cell
// (DIR/<case>/strain_slice_<segment>_<name>.csv, lab/strain_field.hpp), at the segment's end.
std::optional<Block> strain_slice_figure(const results::StageTable& table, const CaseContext& c,
                                         const std::string& stem, const fs::path& figure_dir,
                                         int& figures) {
  if (!table.has_column("x_m") || !table.has_column("z_m") || !table.has_column(col::kEpsV))
    return std::nullopt;
  Series map{col::kEpsV, table.column("x_m"),     table.column("z_m"), "points pt 5 ps 0.9 palette",
             false,      table.column(col::kEpsV)};
  for (double& v : map.x) v *= 1e3;
  for (double& v : map.y) v *= 1e3;
  if (finite_count(map.colour) < 2) return std::nullopt;
  Figure f;
  f.name = c.name + "_" + stem;
  f.title = "Local volumetric strain in the mid ZOX slice (Fig 16): " + stem;
  f.x_label = "x (mm)";
  f.y_label = "z (mm)";
  f.colour_label = "volumetric strain ε_v";
  f.equal_axes = true;
  f.series.push_back(std::move(map));
  const RenderedFigure r = render_figure(f, figure_dir);
  figures++;
  return FigureBlock{r.svg, f.title + " — " + c.name + "/" + stem + ".csv"};
}

// Every picker's velocity side by side against the mean stress (stages.csv columns
// Vp_m_s@<picker>, Vs_m_s@<picker>) and every picker's inadmissible picks flagged: where the
// methods agree, and which one the reference is.
std::vector<Block> picker_figures(const results::StageTable& table, const CaseContext& c,
                                  const fs::path& figure_dir, int& figures) {
  std::vector<Block> out;
  if (!table.has_column(col::kSigmaMean)) return out;
  const auto x = table.column(col::kSigmaMean);
  for (const auto& [velocity, wave] : {std::pair{col::kVp, 'P'}, std::pair{col::kVs, 'S'}}) {
    const std::string prefix = col::velocity_by_picker(velocity, "");
    Figure f;
    f.name = fmt::format("{}_pickers_{}", c.name, wave);
    f.title = fmt::format("{} velocity by picker vs mean stress", wave);
    f.x_label = results::axis_label(col::kSigmaMean);
    f.y_label = fmt::format("V{} (m/s)", wave == 'P' ? 'p' : 's');
    for (const std::string& name : table.columns()) {
      if (name.rfind(prefix, 0) != 0 || finite_count(table.column(name)) < 1) continue;
      f.series.push_back(
          finite_series(name, x, table.column(name), false, name.substr(prefix.size())));
    }
    if (f.series.size() < 2) continue;
    if (auto s = inadmissible_series(c, table, wave, /*any_picker=*/true))
      f.series.push_back(std::move(*s));
    scale_to_the_measured(f);
    const RenderedFigure r = render_figure(f, figure_dir);
    figures++;
    out.push_back(FigureBlock{r.svg, f.title + " — " + c.name + "/stages.csv"});
  }
  return out;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

std::vector<PickRow> read_pick_rows(const fs::path& file) {
  std::istringstream in(results::read_text_file(file));
  std::string line;
  std::getline(in, line);  // the header
  std::vector<PickRow> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv_line(line);
    if (f.size() != 8 || (f[6] != "0" && f[6] != "1"))
      throw ResultsFolderError(fmt::format("{}:{}: expected 8 fields {} (admissible 0 or 1)",
                                           file.string(), number, col::kPicksHeader));
    try {
      rows.push_back(
          {std::stoi(f[0]), f[1], f[2], f[3].empty() ? kNaN : std::stod(f[3]), f[6] == "1", f[7]});
    } catch (const std::logic_error&) {
      throw ResultsFolderError(fmt::format("{}:{}: stage '{}' or velocity_m_s '{}' is no number",
                                           file.string(), number, f[0], f[3]));
    }
  }
  return rows;
}

// The receiver's value at time t (linear between samples).
double value_at(const std::vector<double>& time, const std::vector<double>& v, double t) {
  const auto it = std::lower_bound(time.begin(), time.end(), t);
  if (it == time.begin()) return v.front();
  if (it == time.end()) return v.back();
  const std::size_t i = static_cast<std::size_t>(it - time.begin());
  const double w = (t - time[i - 1]) / (time[i] - time[i - 1]);
  return v[i - 1] + w * (v[i] - v[i - 1]);
}

// Each picker's arrival on the receiver trace, as the stage picked and judged it (the trace's
// header, results/trace_header.hpp): filled where admissible, open where not.
std::vector<Series> pick_markers(const fs::path& file, const std::vector<double>& time_us,
                                 const std::vector<double>& receiver) {
  std::vector<Series> out;
  for (const results::TracePick& pick : results::trace_picks(file)) {
    const double t = pick.arrival_s * 1e6;
    out.push_back({fmt::format("{} pick{}", pick.picker, pick.admissible ? "" : " (inadmissible)"),
                   {t},
                   {value_at(time_us, receiver, t)},
                   pick.admissible ? "points pt 7 ps 1.4" : style::kFlagged,
                   true,
                   {}});
  }
  return out;
}

}  // namespace

std::optional<nlohmann::json> read_case_summary(const fs::path& case_dir) {
  const fs::path file = case_dir / "summary.json";
  if (!fs::exists(file)) return std::nullopt;
  try {
    return results::read_summary(file);
  } catch (const std::runtime_error& e) {
    throw ResultsFolderError(e.what());
  }
}

results::StageTable read_results_table(const fs::path& file) {
  try {
    return results::StageTable::read(file);
  } catch (const std::exception& e) {
    throw ResultsFolderError(e.what());
  }
}

CaseContext read_case_context(const fs::path& case_dir) {
  CaseContext c;
  c.dir = case_dir;
  c.name = case_dir.filename().string();
  c.summary = read_case_summary(case_dir);
  if (c.summary) {
    const nlohmann::json& j = *c.summary;  // its shape checked: path a text, segments maps
    c.path_type = j.value("path", "");
    const auto probes = j.find("probes");
    if (probes != j.end() && probes->is_object() && probes->contains("reference_picker") &&
        (*probes)["reference_picker"].is_string())
      c.reference_picker = (*probes)["reference_picker"].get<std::string>();
    if (j.contains("segments") && !j["segments"].empty()) {
      const nlohmann::json& last = j["segments"].back();
      c.peak_reached = last.contains("peak_reached") && last["peak_reached"].is_boolean() &&
                       last["peak_reached"].get<bool>();
    }
  }
  const fs::path picks = case_dir / col::kPicksFile;
  if (is_verdict_file(picks)) c.picks = read_pick_rows(picks);
  return c;
}

// The header of a stress-path case's picks.csv (verification/case_runner.cpp); a lattice case's
// picks.csv is a numeric table of its own.
bool is_verdict_file(const fs::path& file) {
  if (file.filename() != col::kPicksFile || !fs::exists(file)) return false;
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  return header == col::kPicksHeader;
}

std::string picks_sentence(const CaseContext& c) {
  int rejected = 0;
  std::map<std::string, int> by_reason;
  for (const PickRow& p : c.picks) {
    if (p.admissible) continue;
    ++rejected;
    std::istringstream reasons(p.reason);
    for (std::string r; std::getline(reasons, r, '+');) ++by_reason[r];
  }
  std::string list;
  for (const auto& [reason, count] : by_reason)
    list += fmt::format("{}{} {}", list.empty() ? "" : ", ", reason, count);
  return fmt::format("{}/{}: {} picks, {} inadmissible{}", c.name, col::kPicksFile, c.picks.size(),
                     rejected, list.empty() ? "." : " (" + list + ").");
}

std::vector<Block> table_figures(const CaseContext& c, const results::StageTable& table,
                                 const std::string& stem, const fs::path& figure_dir,
                                 int& figures) {
  std::vector<Block> out;
  if (stem.rfind("strain_slice_", 0) == 0) {
    if (auto b = strain_slice_figure(table, c, stem, figure_dir, figures))
      out.push_back(std::move(*b));
    return out;
  }
  if (stem == "stages") out = picker_figures(table, c, figure_dir, figures);
  const bool claimed =
      std::any_of(figure_rules().begin(), figure_rules().end(),
                  [&](const FigureRule& r) { return r.table != nullptr && stem == r.table; });
  for (const FigureRule& rule : figure_rules()) {
    if (rule.table ? stem != rule.table : claimed) continue;
    if (auto b = rule_figure(rule, c, table, stem, figure_dir, figures))
      out.push_back(std::move(*b));
  }
  return out;
}

std::vector<Block> trace_figures(const CaseContext& c, const fs::path& figure_dir, int& figures) {
  std::vector<Block> out;
  const fs::path folder = c.dir / "traces";
  if (!fs::is_directory(folder)) return out;
  std::vector<fs::path> p_traces;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && entry.path().extension() == ".csv" &&
        name.find("_P_") != std::string::npos)
      p_traces.push_back(entry.path());
  }
  if (p_traces.empty()) return out;
  std::sort(p_traces.begin(), p_traces.end());
  std::vector<fs::path> shown{p_traces.front()};
  if (p_traces.size() > 1) shown.push_back(p_traces.back());
  for (const fs::path& file : shown) {
    const results::StageTable table = read_results_table(file);
    if (!table.has_column("time_s") || !table.has_column("receiver_m_s")) continue;
    auto x = table.column("time_s");
    for (double& t : x) t *= 1e6;
    Figure f;
    f.name = c.name + "_trace_" + file.stem().string();
    f.title = "Probe traces, " + file.stem().string() + ", with each picker's arrival";
    f.x_label = "time (µs)";
    f.y_label = "source and transmitter velocity (m/s)";
    f.y2_label = "receiver velocity (m/s)";
    for (const char* column : {"source_m_s", "transmitter_m_s"})
      if (table.has_column(column))
        f.series.push_back({column, x, table.column(column), "lines", false, {}});
    const std::vector<double> receiver = table.column("receiver_m_s");
    f.series.push_back({"receiver_m_s", x, receiver, "lines", true, {}});
    std::string caption = f.title + " — " + c.name + "/traces/" + file.filename().string();
    if (table.has_column("source_m_s")) {
      try {
        for (Series& s : pick_markers(file, x, receiver)) f.series.push_back(std::move(s));
      } catch (const std::exception& e) {
        caption += fmt::format(" (picks not marked: {})", e.what());
      }
    }
    const RenderedFigure r = render_figure(f, figure_dir);
    figures++;
    out.push_back(FigureBlock{r.svg, caption});
  }
  return out;
}

}  // namespace grainwave::reports
