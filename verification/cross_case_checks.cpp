#include "verification/cross_case_checks.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "analytic/fjaer_model.hpp"
#include "common/nan.hpp"
#include "results/stage_columns.hpp"
#include "verification/case_kinds.hpp"
#include "verification/stress_path_case.hpp"

namespace grainwave::verification {

namespace {

constexpr double kMPa = 1e6, kGPa = 1e9;

// The stage columns a ratio_at_equal comparison may name.
const std::vector<std::string>& comparable_columns() {
  namespace c = results::columns;
  static const std::vector<std::string> names{
      c::kSigmaX,      c::kSigmaY,   c::kSigmaZ,   c::kSigmaMean, c::kEpsX,
      c::kEpsY,        c::kEpsZ,     c::kEpsV,     c::kVp,        c::kVs,
      c::kKDynamic,    c::kGDynamic, c::kEDynamic, c::kNuDynamic, c::kHDynamic,
      c::kKStatic,     c::kEStatic,  c::kHStatic,  c::kNuStatic,  c::kNuStaticUniaxial,
      c::kCoordination};
  return names;
}

// Rows of the last segment.
std::vector<std::size_t> last_segment_rows(const StressPathResult& r) {
  const auto segment = r.stages.column(results::columns::kSegment);
  const double last = double(r.summary.at("segments").size() - 1);
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < segment.size(); ++i)
    if (segment[i] == last) rows.push_back(i);
  return rows;
}

double quantity_of(const StressPathResult& r, const std::string& quantity) {
  const Measurements m = stress_path_measurements(r.stages, r.summary);
  const auto it = m.find(quantity);
  return it == m.end() ? kNaN : it->second;
}

// σ_3 of a triaxial case: the lateral stress at the end of its last segment (servo-held).
double lateral_stress(const StressPathResult& r) {
  const auto& segments = r.summary.at("segments");
  if (segments.empty())
    throw std::runtime_error("summary.json: segments: a triaxial case has some");
  const auto& s = segments.back().at("end_stress_MPa");
  return 0.5 * (s[0].get<double>() + s[1].get<double>()) * kMPa;
}

double linear_interpolation(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const auto hi = std::lower_bound(x.begin(), x.end(), at);
  if (hi == x.begin()) return y.front();
  if (hi == x.end()) return y.back();
  const std::size_t j = std::size_t(hi - x.begin());
  const double t = (at - x[j - 1]) / (x[j] - x[j - 1]);
  return y[j - 1] + t * (y[j] - y[j - 1]);
}

// (x, y) of a case's last segment where both are finite, sorted by x (duplicates dropped).
std::pair<std::vector<double>, std::vector<double>> sorted_pairs(const StressPathResult& r,
                                                                 const std::string& x_column,
                                                                 const std::string& y_column) {
  if (!r.stages.has_column(x_column) || !r.stages.has_column(y_column))
    throw std::runtime_error("stages.csv has no column " +
                             (r.stages.has_column(x_column) ? y_column : x_column));
  const auto xs = r.stages.column(x_column), ys = r.stages.column(y_column);
  const auto nud = r.stages.has_column(results::columns::kNuDynamic)
                       ? r.stages.column(results::columns::kNuDynamic)
                       : std::vector<double>(xs.size(), kNaN);
  std::vector<std::pair<double, double>> p;
  for (std::size_t i : last_segment_rows(r))
    if (std::isfinite(xs[i]) && std::isfinite(ys[i]) && admissible_dynamic(nud[i]))
      p.emplace_back(xs[i], ys[i]);
  std::sort(p.begin(), p.end());
  std::vector<double> x, y;
  for (const auto& [a, b] : p) {
    if (!x.empty() && a <= x.back()) continue;
    x.push_back(a);
    y.push_back(b);
  }
  return {x, y};
}

double ratio_at_equal(const ComparisonSpec& spec, const StressPathResult& a,
                      const StressPathResult& b, std::string& note) {
  const auto [xa, ya] = sorted_pairs(a, spec.at_equal, spec.column);
  const auto [xb, yb] = sorted_pairs(b, spec.at_equal, spec.column);
  if (xa.size() < 2) throw std::runtime_error("fewer than two stages with both columns");
  double sum = 0.0, lo = kNaN, hi = kNaN;
  int n = 0;
  for (std::size_t i = 0; i < xb.size(); ++i) {
    if (xb[i] < xa.front() || xb[i] > xa.back()) continue;
    const double r = yb[i] / linear_interpolation(xa, ya, xb[i]);
    sum += r;
    ++n;
    lo = n == 1 ? r : std::min(lo, r);
    hi = n == 1 ? r : std::max(hi, r);
  }
  if (n == 0) throw std::runtime_error("the two cases share no range of " + spec.at_equal);
  note = fmt::format("{} stages in the common range of {}; ratio from {:.4g} to {:.4g}", n,
                     spec.at_equal, lo, hi);
  return sum / n;
}

analytic::MohrCoulombFit mohr_coulomb(const std::vector<StressPathResult>& cases) {
  std::vector<double> s3, s1;
  for (const StressPathResult& r : cases) {
    s3.push_back(lateral_stress(r));
    s1.push_back(quantity_of(r, "peak_axial_stress_MPa") * kMPa);
    if (!std::isfinite(s1.back())) throw std::runtime_error("a case has no peak axial stress");
  }
  return analytic::fit_mohr_coulomb(s3, s1);
}

// ---- the measures ---------------------------------------------------------------------------

// ratio, difference, rising, falling: one stress-path quantity of each case, in list order.
double quantity_measure(const ComparisonSpec& spec, const std::vector<StressPathResult>& cases,
                        std::string& note, std::optional<results::StageTable>*) {
  const std::string& m = spec.measure;
  std::vector<double> q;
  for (const StressPathResult& r : cases) q.push_back(quantity_of(r, spec.quantity));
  for (std::size_t i = 0; i < q.size(); ++i)
    note += fmt::format("{}{} = {:.5g}", i ? ", " : "", spec.cases[i], q[i]);
  if (m == "ratio") return q[1] / q[0];
  if (m == "difference") return q[1] - q[0];
  double step = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < q.size(); ++i)
    step = std::min(step, m == "rising" ? q[i + 1] - q[i] : q[i] - q[i + 1]);
  return std::all_of(q.begin(), q.end(), [](double v) { return std::isfinite(v); }) ? step : kNaN;
}

// ratio_at_equal, and with relative_to how much less the column's ratio departs from 1 than
// relative_to's does.
double ratio_at_equal_measure(const ComparisonSpec& spec,
                              const std::vector<StressPathResult>& cases, std::string& note,
                              std::optional<results::StageTable>*) {
  if (spec.relative_to.empty()) return ratio_at_equal(spec, cases[0], cases[1], note);
  ComparisonSpec other = spec;
  other.column = spec.relative_to;
  std::string note_other;
  const double r = ratio_at_equal(spec, cases[0], cases[1], note);
  const double r_other = ratio_at_equal(other, cases[0], cases[1], note_other);
  note = fmt::format("{} ratio {:.4g} ({}); {} ratio {:.4g} ({})", spec.column, r, note,
                     spec.relative_to, r_other, note_other);
  return std::abs(r - 1.0) / std::abs(r_other - 1.0);  // "less significant": either sign
}

// The Mohr–Coulomb envelope through the cases' peaks: friction angle (°) or cohesion (MPa).
double mohr_coulomb_measure(const ComparisonSpec& spec, const std::vector<StressPathResult>& cases,
                            std::string& note, std::optional<results::StageTable>*) {
  const analytic::MohrCoulombFit f = mohr_coulomb(cases);
  note = fmt::format(
      "fit over {} peaks: cohesion {:.3g} ± {:.2g} MPa, friction angle {:.3g} ± {:.2g}°, UCS "
      "{:.3g} MPa, N_phi {:.3g}, R² {:.4f}",
      f.n, f.cohesion / kMPa, f.cohesion_error / kMPa, f.friction_angle * 180.0 / std::numbers::pi,
      f.friction_angle_error * 180.0 / std::numbers::pi, f.ucs / kMPa, f.n_phi, f.r_squared);
  return spec.measure == "mohr_coulomb_cohesion_MPa" ? f.cohesion / kMPa
                                                     : f.friction_angle * 180.0 / std::numbers::pi;
}

// Fjær's model fitted on a hydrostatic case: the relative RMS error of the fit.
double fjaer_hydrostatic_measure(const ComparisonSpec&, const std::vector<StressPathResult>& cases,
                                 std::string& note, std::optional<results::StageTable>* curves) {
  const FjaerHydrostaticFit f = fit_fjaer_on_hydrostatic(cases[0]);
  const auto& v = f.fit.values;
  const auto& e = f.fit.errors;
  note = fmt::format(
      "fit ({}, {} iterations) over {} stages: 1/P_0 {:.3g} ± {:.2g} GPa, P_1 {:.4g} ± {:.2g}; "
      "K_static RMS misfit {:.3g} of the DEM's",
      f.fit.status, f.fit.iterations, f.sigma_m.size(), v[0] / kGPa, e[0] / kGPa, v[1], e[1],
      f.k_static_relative_rms);
  if (curves) {
    // K_static: the volumetric strains agree within the line width; their slopes show the misfit.
    results::StageTable t({"sigma_m_MPa", "K_static_DEM_GPa", "K_static_Fjaer_GPa"});
    for (std::size_t i = 0; i < f.sigma_m.size(); ++i)
      t.add_row({f.sigma_m[i] / kMPa, f.k_static_dem[i] / kGPa, f.k_static_model[i] / kGPa});
    *curves = std::move(t);
  }
  return f.relative_rms_error;
}

// Fjær's model calibrated on two cases predicting the third's triaxial E_static.
double fjaer_prediction_measure(const ComparisonSpec& spec,
                                const std::vector<StressPathResult>& cases, std::string& note,
                                std::optional<results::StageTable>* curves) {
  const FjaerPrediction p = predict_triaxial_with_fjaer(cases[0], cases[1], cases[2],
                                                        spec.measure == "fjaer_prediction_error"
                                                            ? PredictionModuli::hydrostatic
                                                            : PredictionModuli::own);
  const auto& v = p.fit.values;
  note = fmt::format(
      "fit ({}, {} iterations): 1/P_0 {:.3g} GPa, P_1 {:.4g}, D {:.4g} √MPa, β_d {:.3g}; "
      "predicted peak σ_z {:.4g} MPa vs DEM {:.4g} MPa; {} stages, {} past the model's collapse "
      "(σ_z → 0) counted with E_model = 0; with D set by q = 1 at the calibration peak ({:.4g} "
      "√MPa) instead the error is {:.3g}",
      p.fit.status, p.fit.iterations, v[0] / kGPa, v[1], v[2] / std::sqrt(kMPa), v[3],
      p.peak_axial_stress_model / kMPa, p.peak_axial_stress_dem / kMPa, p.axial_strain.size(),
      p.stages_beyond_model, p.peak_matched_d / std::sqrt(kMPa), p.peak_matched_relative_rms_error);
  if (curves) {
    results::StageTable t({"eps_z_deviatoric", "E_static_DEM_GPa", "E_static_Fjaer_GPa"});
    for (std::size_t i = 0; i < p.axial_strain.size(); ++i)
      t.add_row({p.axial_strain[i], p.e_static_dem[i] / kGPa, p.e_static_model[i] / kGPa});
    *curves = std::move(t);
  }
  return p.relative_rms_error;
}

enum class MeasureReads { quantity, columns, nothing };

// Every comparison measure: its name, how many cases it compares (0: two or more), what its
// spec names, and how it is computed. A new measure is one entry here.
struct ComparisonMeasure {
  const char* name;
  std::size_t cases;
  MeasureReads reads;
  double (*value)(const ComparisonSpec&, const std::vector<StressPathResult>&, std::string& note,
                  std::optional<results::StageTable>* curves);
};

const std::vector<ComparisonMeasure>& comparison_measures() {
  using R = MeasureReads;
  static const std::vector<ComparisonMeasure> table{
      {"ratio", 2, R::quantity, quantity_measure},
      {"difference", 2, R::quantity, quantity_measure},
      {"rising", 0, R::quantity, quantity_measure},
      {"falling", 0, R::quantity, quantity_measure},
      {"ratio_at_equal", 2, R::columns, ratio_at_equal_measure},
      {"mohr_coulomb_friction_angle_deg", 0, R::nothing, mohr_coulomb_measure},
      {"mohr_coulomb_cohesion_MPa", 0, R::nothing, mohr_coulomb_measure},
      {"fjaer_hydrostatic_fit", 1, R::nothing, fjaer_hydrostatic_measure},
      {"fjaer_prediction_error", 3, R::nothing, fjaer_prediction_measure},
      {"fjaer_prediction_error_own_moduli", 3, R::nothing, fjaer_prediction_measure}};
  return table;
}

const ComparisonMeasure& measure_named(const std::string& name) {
  for (const ComparisonMeasure& m : comparison_measures())
    if (name == m.name) return m;
  throw std::logic_error("unknown comparison measure " + name);
}

}  // namespace

const std::vector<std::string>& comparison_measure_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const ComparisonMeasure& m : comparison_measures()) out.emplace_back(m.name);
    return out;
  }();
  return names;
}

// ---- parsing -------------------------------------------------------------------------------

std::vector<ComparisonSpec> parse_comparisons(
    const ConfigSection& root, const std::map<std::string, std::string>& case_kinds) {
  std::vector<ComparisonSpec> out;
  if (!root.has("comparisons")) return out;
  const std::vector<std::string>& quantities = stress_path_case_kind().quantities;
  std::vector<std::string> ids;
  for (const ConfigSection& c : root.sections("comparisons")) {
    ComparisonSpec s;
    s.id = c.text("id");
    if (std::find(ids.begin(), ids.end(), s.id) != ids.end())
      c.fail("id", "duplicate comparison id '" + s.id + "'");
    ids.push_back(s.id);
    s.category = read_check_category(c);
    s.measure = c.choice("measure", comparison_measure_names());
    const ComparisonMeasure& measure = measure_named(s.measure);
    s.detail = c.text("detail");
    s.cases = split_names(c.text("cases"));
    for (const std::string& name : s.cases) {
      const auto it = case_kinds.find(name);
      if (it == case_kinds.end()) {
        std::string all;
        for (const auto& [n, k] : case_kinds) all += (all.empty() ? "" : ", ") + n;
        c.fail("cases", "unknown case '" + name + "'; the suite's cases: " + all);
      }
      if (it->second != "stress-path")
        c.fail("cases", "case '" + name + "' is of kind " + it->second +
                            "; comparisons take stress-path cases");
    }
    const std::size_t need = measure.cases;
    if (need > 0 && s.cases.size() != need)
      c.fail("cases",
             fmt::format("measure {} compares exactly {} cases (\"cases: a, b\"), {} given",
                         s.measure, need, s.cases.size()));
    if (need == 0 && s.cases.size() < 2)
      c.fail("cases", "measure " + s.measure + " needs two or more cases (\"cases: a, b, c\")");
    if (measure.reads == MeasureReads::quantity) s.quantity = c.choice("quantity", quantities);
    if (measure.reads == MeasureReads::columns) {
      s.column = c.choice("column", comparable_columns());
      s.at_equal = c.choice("at_equal", comparable_columns());
      if (c.has("relative_to")) s.relative_to = c.choice("relative_to", comparable_columns());
    }
    const bool eq = c.has("equals"), lo = c.has("at_least"), hi = c.has("at_most");
    if (int(eq) + int(lo) + int(hi) != 1)
      c.fail("", "comparison '" + s.id + "' needs exactly one of equals, at_least, at_most");
    if (eq) {
      s.expected = c.quantity("equals", Dimension::dimensionless);
      const bool rel = c.has("relative"), abs = c.has("absolute");
      if (rel == abs) c.fail("equals", "give exactly one tolerance: relative or absolute");
      s.kind = rel ? results::Check::Kind::relative : results::Check::Kind::absolute;
      s.tolerance = c.quantity(rel ? "relative" : "absolute", Dimension::dimensionless,
                               Bounds::non_negative());
    } else {
      s.kind = lo ? results::Check::Kind::at_least : results::Check::Kind::at_most;
      s.expected = c.quantity(lo ? "at_least" : "at_most", Dimension::dimensionless);
    }
    c.reject_unknown_keys();
    out.push_back(std::move(s));
  }
  return out;
}

// ---- evaluation ----------------------------------------------------------------------------

StressPathResult StressPathResult::read(const std::filesystem::path& case_dir) {
  nlohmann::json summary = results::read_summary(case_dir / "summary.json");
  return {results::StageTable::read(case_dir / "stages.csv"), std::move(summary)};
}

double comparison_value(const ComparisonSpec& spec, const std::vector<StressPathResult>& cases,
                        std::string& note, std::optional<results::StageTable>* curves) {
  return measure_named(spec.measure).value(spec, cases, note, curves);
}

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  std::string name;
  std::istringstream in(text);
  while (in >> name) {
    while (!name.empty() && name.back() == ',') name.pop_back();
    if (!name.empty()) out.push_back(name);
  }
  return out;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::vector<results::Check> evaluate_comparisons(const std::vector<ComparisonSpec>& comparisons,
                                                 const std::filesystem::path& results_dir,
                                                 const std::map<std::string, std::string>& failed) {
  std::vector<results::Check> out;
  std::map<std::string, StressPathResult> loaded;
  for (const ComparisonSpec& spec : comparisons) {
    results::Check c;
    c.id = spec.id;
    c.case_name = join_names(spec.cases);
    c.quantity = spec.quantity.empty()              ? spec.measure
                 : spec.measure == "ratio_at_equal" ? spec.measure
                                                    : spec.quantity + " (" + spec.measure + ")";
    if (spec.measure == "ratio_at_equal")
      c.quantity = spec.column + " ratio at equal " + spec.at_equal;
    if (!spec.relative_to.empty())
      c.quantity = "|" + spec.column + " ratio − 1|/|" + spec.relative_to +
                   " ratio − 1| at equal " + spec.at_equal;
    c.expected = spec.expected;
    c.kind = spec.kind;
    c.tolerance = spec.tolerance;
    c.measured = kNaN;
    c.detail = spec.detail;
    spec.category.apply_to(c);
    c.reading = spec.reading;
    std::string problem;
    for (const std::string& name : spec.cases) {
      if (const auto f = failed.find(name); f != failed.end()) {
        problem = "case " + name + " did not complete: " + f->second;
        break;
      }
    }
    if (problem.empty()) {
      try {
        std::vector<StressPathResult> cases;
        for (const std::string& name : spec.cases) {
          auto it = loaded.find(name);
          if (it == loaded.end())
            it = loaded.emplace(name, StressPathResult::read(results_dir / name)).first;
          cases.push_back(it->second);
        }
        std::string note;
        std::optional<results::StageTable> curves;
        c.measured = comparison_value(spec, cases, note, &curves);
        if (!note.empty()) c.detail += " [" + note + "]";
        if (curves) {
          std::filesystem::create_directories(results_dir / "comparisons");
          curves->write(results_dir / "comparisons" / (spec.id + spec.member + ".csv"));
        }
      } catch (const std::exception& e) {
        problem = e.what();
      }
    }
    if (!problem.empty()) c.detail += " (not measured: " + problem + ")";
    out.push_back(std::move(c));
  }
  return out;
}

// ---- cross-check 8 ---------------------------------------------------------------------------

namespace {

struct Deviatoric {
  double confining;                       // Pa
  std::vector<double> eps_z, eps_h;       // from the segment's start
  std::vector<double> sigma_z, e_static;  // Pa
  double peak_strain, peak_stress;
};

// The deviatoric (last) segment of a triaxial case up to and including its peak.
Deviatoric deviatoric_to_peak(const StressPathResult& r) {
  namespace c = results::columns;
  const auto& segments = r.summary.at("segments");
  if (segments.size() < 2) throw std::runtime_error("not a triaxial case (one segment)");
  const auto& last = segments.back();
  if (!last.contains("peak_axial_strain"))
    throw std::runtime_error("the last segment has no peak (not strain-driven)");
  const auto& origin = segments[segments.size() - 2].at("end_strain");
  const double oz = origin[2].get<double>(),
               oh = 0.5 * (origin[0].get<double>() + origin[1].get<double>());
  Deviatoric d;
  d.confining = lateral_stress(r);
  d.peak_strain = last.at("peak_axial_strain").get<double>();
  d.peak_stress = last.at("peak_axial_stress_MPa").get<double>() * kMPa;
  const auto ez = r.stages.column(c::kEpsZ), ex = r.stages.column(c::kEpsX),
             ey = r.stages.column(c::kEpsY), sz = r.stages.column(c::kSigmaZ),
             es = r.stages.column(c::kEStatic);
  for (std::size_t i : last_segment_rows(r)) {
    const double strain = ez[i] - oz;
    if (strain <= 0.0 || strain > d.peak_strain * (1.0 + 1e-9)) continue;
    if (!d.eps_z.empty() && strain <= d.eps_z.back()) continue;
    d.eps_z.push_back(strain);
    d.eps_h.push_back(0.5 * (ex[i] + ey[i]) - oh);
    d.sigma_z.push_back(sz[i] * kMPa);
    d.e_static.push_back(es[i] * kGPa);
  }
  if (d.eps_z.size() < 3) throw std::runtime_error("fewer than three stages before the peak");
  return d;
}

double largest_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// E_d(σ), ν_d(σ) of a case's probed stages among `rows` (in order): the admissible picks, σ (the
// stage column `stress`) rising. `which` names the case in the errors ("the hydrostatic case"),
// `too_few` is the error when fewer than three stages remain.
analytic::DynamicModuli probed_moduli(const StressPathResult& r,
                                      const std::vector<std::size_t>& rows, const char* stress,
                                      analytic::TableStress variable, const std::string& which,
                                      const std::string& too_few) {
  namespace c = results::columns;
  if (!r.stages.has_column(c::kEDynamic) || !r.stages.has_column(c::kNuDynamic))
    throw std::runtime_error(which + " has no dynamic moduli (no probes)");
  const auto sigma = r.stages.column(stress), ed = r.stages.column(c::kEDynamic),
             nud = r.stages.column(c::kNuDynamic);
  std::vector<double> table_s, table_e, table_nu;
  for (std::size_t i : rows) {
    if (!std::isfinite(ed[i]) || !std::isfinite(nud[i]) || !admissible_dynamic(nud[i])) continue;
    if (!table_s.empty() && sigma[i] * kMPa <= table_s.back()) continue;
    table_s.push_back(sigma[i] * kMPa);
    table_e.push_back(ed[i] * kGPa);
    table_nu.push_back(nud[i]);
  }
  if (table_s.size() < 3) throw std::runtime_error(too_few);
  return analytic::DynamicModuli::table(table_s, table_e, table_nu, variable);
}

// Dynamic moduli: the hydrostatic test's probes, interpolated in σ_m — what a laboratory would
// have measured before the triaxial tests.
analytic::DynamicModuli hydrostatic_dynamic_moduli(const StressPathResult& hydrostatic) {
  std::vector<std::size_t> rows(hydrostatic.stages.rows());
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
  return probed_moduli(hydrostatic, rows, results::columns::kSigmaMean, analytic::TableStress::mean,
                       "the hydrostatic case", "fewer than three probed hydrostatic stages");
}

// The predicted test's own dynamic moduli against σ_z: its probed stages of the last segment up to
// the peak.
analytic::DynamicModuli own_dynamic_moduli(const StressPathResult& r) {
  const auto ez = r.stages.column(results::columns::kEpsZ);
  const auto& segments = r.summary.at("segments");
  const double origin =
      segments.size() > 1 ? segments[segments.size() - 2].at("end_strain")[2].get<double>() : 0.0;
  const double peak = segments.back().value("peak_axial_strain", 1e300);
  std::vector<std::size_t> rows;
  for (std::size_t i : last_segment_rows(r)) {
    if (ez[i] - origin > peak * (1.0 + 1e-9)) break;
    rows.push_back(i);
  }
  return probed_moduli(r, rows, results::columns::kSigmaZ, analytic::TableStress::axial,
                       "the predicted case", "fewer than three probed stages before the peak");
}

// The hydrostatic test as a calibration record: strains from its first stage over its loading
// stages (a monotonic record), observed as the mean strain ε_v / 3 at σ_m. The model is
// isotropic: under hydrostatic stress its ε_z = ε_h = ε_v / 3. The plates' strains are not (their
// ε_z is about 2/3 of ε_h: the wall layers weigh twice on the short axes), and a fit on both would
// split the difference between two strains the model cannot tell apart (on the paper suite's
// hydrostatic test: ε_v 13 % low, K_static 16 % off, against 0.4 % and 3.7 % on ε_v); the interior
// gauge's are nearly isotropic (ε_x, ε_y, ε_z within 2 %), and ε_v serves both measures.
analytic::FjaerRecord hydrostatic_record(const StressPathResult& hydrostatic,
                                         std::vector<std::size_t>* rows = nullptr) {
  namespace c = results::columns;
  namespace ga = analytic;
  const auto sm = hydrostatic.stages.column(c::kSigmaMean);
  const auto ez = hydrostatic.stages.column(c::kEpsZ), ex = hydrostatic.stages.column(c::kEpsX),
             ey = hydrostatic.stages.column(c::kEpsY);
  ga::FjaerRecord hydro;
  const double s0 = sm.front() * kMPa;
  std::vector<double> means;
  double last = s0;
  for (std::size_t i = 1; i < sm.size(); ++i) {
    if (sm[i] * kMPa <= last) continue;
    last = sm[i] * kMPa;
    const double mean = (ez[i] - ez.front() + ex[i] - ex.front() + ey[i] - ey.front()) / 3.0;
    hydro.observations.push_back({0, last, mean, kNaN});
    means.push_back(mean);
    if (rows) rows->push_back(i);
  }
  if (hydro.observations.size() < 3)
    throw std::runtime_error("fewer than three hydrostatic stages");
  hydro.path = ga::FjaerPath{{s0, std::nullopt}, {ga::Leg{ga::LegKind::hydrostatic, last}}};
  // Weight: 1 % of the response's range, so that both tests count where a triaxial record joins.
  hydro.noise_1 = 0.01 * largest_abs(means);
  hydro.noise_2 = 1.0;  // unused: no second response
  return hydro;
}

// Starting values for the calibration from the data themselves, so that the model neither
// collapses (σ_z → 0, outside its domain) before the calibration test's peak nor starts far from
// the DEM's compliance: 1/P_0, P_1 from the line of eq (24)'s 1/P against σ_m over the
// hydrostatic stages (docs/theory.md §4.2), D from q = D γ / sqrt(σ_m) = 1 at the calibration peak.
analytic::FjaerParameters hydrostatic_initial_parameters(const StressPathResult& hydrostatic) {
  namespace c = results::columns;
  analytic::FjaerParameters p;
  const auto sm = hydrostatic.stages.column(c::kSigmaMean);
  const auto ks = hydrostatic.stages.column(c::kKStatic);
  if (hydrostatic.stages.has_column(c::kKDynamic)) {
    const auto kd = hydrostatic.stages.column(c::kKDynamic);
    std::vector<double> x, y;
    for (std::size_t i = 0; i < sm.size(); ++i) {
      if (!std::isfinite(ks[i]) || !std::isfinite(kd[i]) || !(kd[i] > ks[i]) || !(ks[i] > 0))
        continue;
      x.push_back(sm[i] * kMPa);
      y.push_back(analytic::inverse_p_from_moduli(ks[i] * kGPa, kd[i] * kGPa));
    }
    if (x.size() >= 3) {
      const analytic::LinearFit f = analytic::fit_linear(x, y);
      p.p1 = std::max(f.slope, 1.0);
      p.inv_p0 = f.intercept > 0.0 ? f.intercept : 0.1 * *std::min_element(y.begin(), y.end());
    }
  }
  return p;
}

analytic::FjaerParameters initial_parameters(const StressPathResult& hydrostatic,
                                             const StressPathResult& calibration) {
  analytic::FjaerParameters p = hydrostatic_initial_parameters(hydrostatic);
  const Deviatoric d = deviatoric_to_peak(calibration);
  const double gamma = d.eps_z.back() - d.eps_h.back();
  const double mean = (d.sigma_z.back() + 2.0 * d.confining) / 3.0;
  if (gamma > 0.0 && mean > 0.0) p.d = std::sqrt(mean) / gamma;
  return p;
}

}  // namespace

analytic::FjaerParameters feasible_start(analytic::FjaerParameters p,
                                         const analytic::DynamicModuli& dynamic,
                                         const std::vector<analytic::FjaerRecord>& records) {
  auto runs = [&](const analytic::FjaerParameters& q) {
    try {
      const analytic::FjaerModel model(q, dynamic);
      for (const analytic::FjaerRecord& r : records) model.run(analytic::observation_path(r));
      return true;
    } catch (const std::exception&) {
      return false;
    }
  };
  for (int k = 0; k < 30 && !runs(p); ++k) p.d *= 0.8;
  return p;
}

FjaerHydrostaticFit fit_fjaer_on_hydrostatic(const StressPathResult& hydrostatic) {
  namespace c = results::columns;
  namespace ga = analytic;
  const ga::DynamicModuli dynamic = hydrostatic_dynamic_moduli(hydrostatic);
  std::vector<std::size_t> rows;  // the stage of each observation
  const ga::FjaerRecord record = hydrostatic_record(hydrostatic, &rows);
  FjaerHydrostaticFit f;
  // Only 1/P_0 and P_1: a hydrostatic path has no deviatoric strain to fit D or β_d on.
  const std::array<ga::FjaerRecord, 1> records{record};
  f.fit = ga::fit_fjaer(records, hydrostatic_initial_parameters(hydrostatic), dynamic,
                        {true, true, false, false});
  const ga::FjaerResult result =
      ga::FjaerModel(f.fit.parameters, dynamic).run(ga::observation_path(record));
  std::vector<double> model_eps_v, model_k;
  for (const ga::FjaerSample& sample : result.samples)
    if (sample.event == ga::FjaerEvent::none) {
      model_eps_v.push_back(sample.eps_v);
      model_k.push_back(sample.k_static);
    }
  if (model_eps_v.size() != record.observations.size())
    throw std::runtime_error(fmt::format("the fitted model gives {} of the {} stages",
                                         model_eps_v.size(), record.observations.size()));
  // The DEM's K_static at the same stages (eq 14).
  const auto ks = hydrostatic.stages.column(c::kKStatic);
  double largest = 0.0, sum = 0.0, k_sum = 0.0;
  int k_n = 0;
  for (std::size_t i = 0; i < record.observations.size(); ++i) {
    const auto& o = record.observations[i];
    const double dem = 3.0 * o.response_1;  // ε_v
    const double k_dem = ks[rows[i]] * kGPa;
    f.sigma_m.push_back(o.control);
    f.k_static_dem.push_back(k_dem);
    f.k_static_model.push_back(model_k[i]);
    largest = std::max(largest, std::abs(dem));
    sum += (model_eps_v[i] - dem) * (model_eps_v[i] - dem);
    if (std::isfinite(k_dem) && k_dem > 0.0) {
      k_sum += (model_k[i] / k_dem - 1.0) * (model_k[i] / k_dem - 1.0);
      ++k_n;
    }
  }
  if (!(largest > 0.0)) throw std::runtime_error("the hydrostatic test does not compact");
  f.relative_rms_error = std::sqrt(sum / double(f.sigma_m.size())) / largest;
  f.k_static_relative_rms = k_n > 0 ? std::sqrt(k_sum / k_n) : kNaN;
  return f;
}

FjaerPrediction predict_triaxial_with_fjaer(const StressPathResult& hydrostatic,
                                            const StressPathResult& calibration,
                                            const StressPathResult& target,
                                            PredictionModuli moduli) {
  namespace c = results::columns;
  namespace ga = analytic;
  const ga::DynamicModuli dynamic = hydrostatic_dynamic_moduli(hydrostatic);
  // Calibration record 1: the hydrostatic test.
  const ga::FjaerRecord hydro = hydrostatic_record(hydrostatic);
  // Calibration record 2: the calibration triaxial test to its peak, (σ_z, ε_h) at ε_z.
  ga::FjaerRecord triax;
  {
    const Deviatoric d = deviatoric_to_peak(calibration);
    // Axial response only: the lateral strain would pull D and β_d towards whatever reproduces
    // the DEM's early ν_static, far below ν_dynamic (¶72; the model's own early ν_static is
    // ν_d E_s/E_d, docs/theory.md §4.2), at the cost of the σ_z–ε_z curve that is predicted here.
    for (std::size_t i = 0; i < d.eps_z.size(); ++i)
      triax.observations.push_back({0, d.eps_z[i], d.sigma_z[i], kNaN});
    triax.path = ga::FjaerPath{{d.confining, std::nullopt},
                               {ga::Leg{ga::LegKind::triaxial, d.eps_z.back()}}};
    triax.noise_1 = 0.01 * largest_abs(d.sigma_z);
    triax.noise_2 = 1.0;  // unused: no lateral observations
  }
  if (!(hydro.noise_1 > 0.0 && hydro.noise_2 > 0.0 && triax.noise_1 > 0.0))
    throw std::runtime_error("a calibration record does not move");
  const std::vector<ga::FjaerRecord> records{hydro, triax};
  FjaerPrediction p;
  // 1/P_0, P_1, D free; β_d (lateral/axial ratio of term b) stays at docs/theory.md §4.5's 1.5.
  p.fit = ga::fit_fjaer(
      records, feasible_start(initial_parameters(hydrostatic, calibration), dynamic, records),
      dynamic, {true, true, true, false});

  // Prediction: the target test's E_static at its stages up to the peak.
  const Deviatoric d = deviatoric_to_peak(target);
  const ga::DynamicModuli predicting =
      moduli == PredictionModuli::own ? own_dynamic_moduli(target) : dynamic;
  struct Curve {
    std::vector<double> e;  // at d.eps_z
    int beyond = 0;
  };
  // The model softens without bound past its peak; if it peaks well before the DEM its axial
  // stress reaches zero (its domain ends) before the DEM's last stages. Those stages count with
  // E_model = 0 (the model specimen has failed), and the detail says how many.
  auto predict = [&](const ga::FjaerParameters& parameters) {
    const ga::FjaerModel model(parameters, predicting);
    Curve c;
    for (std::size_t reach = d.eps_z.size(); reach > 0 && c.e.empty(); --reach) {
      ga::Leg leg{ga::LegKind::triaxial, d.eps_z[reach - 1]};
      leg.output_at.assign(d.eps_z.begin(), d.eps_z.begin() + std::ptrdiff_t(reach));
      try {
        const ga::FjaerResult result = model.run(ga::FjaerPath{{d.confining, std::nullopt}, {leg}});
        for (const ga::FjaerSample& s : result.samples)
          if (s.event == ga::FjaerEvent::none) c.e.push_back(s.e_static);
      } catch (const std::domain_error&) {
        c.e.clear();
      }
    }
    if (c.e.empty()) throw std::runtime_error("the calibrated model fails at the first stage");
    c.beyond = int(d.eps_z.size() - c.e.size());
    c.e.resize(d.eps_z.size(), 0.0);
    return c;
  };
  double largest = 0.0;
  for (double e : d.e_static)
    if (std::isfinite(e)) largest = std::max(largest, e);
  if (!(largest > 0.0))
    throw std::runtime_error("the predicted test has no positive E_static before its peak");
  auto rms = [&](const Curve& c) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < d.eps_z.size(); ++i)
      if (std::isfinite(d.e_static[i])) {
        sum += (c.e[i] - d.e_static[i]) * (c.e[i] - d.e_static[i]);
        ++n;
      }
    return std::sqrt(sum / n) / largest;
  };
  const Curve fitted = predict(p.fit.parameters);
  for (std::size_t i = 0; i < d.eps_z.size(); ++i) {
    if (!std::isfinite(d.e_static[i])) continue;
    p.axial_strain.push_back(d.eps_z[i]);
    p.e_static_dem.push_back(d.e_static[i]);
    p.e_static_model.push_back(fitted.e[i]);
  }
  p.stages_beyond_model = fitted.beyond;
  p.relative_rms_error = rms(fitted);
  p.peak_axial_stress_dem = d.peak_stress;
  const ga::TriaxialSummary t =
      ga::triaxial_summary(ga::FjaerModel(p.fit.parameters, predicting), d.confining, 0.05);
  p.peak_axial_stress_model = t.peak_found ? t.peak.sigma_z : kNaN;
  // The alternative a laboratory would also try: D set by q = 1 at the calibration test's peak
  // (its starting value), 1/P_0 and P_1 as fitted.
  ga::FjaerParameters peak_matched = p.fit.parameters;
  peak_matched.d = initial_parameters(hydrostatic, calibration).d;
  p.peak_matched_d = peak_matched.d;
  try {
    p.peak_matched_relative_rms_error = rms(predict(peak_matched));
  } catch (const std::exception&) {
    p.peak_matched_relative_rms_error = kNaN;
  }
  return p;
}

}  // namespace grainwave::verification
