// Case kind `stress-path`: one DEM case (specimen, law, stress path, stages, probes; the schema of
// `grainwave run` case files, verification/case_file.hpp) run inside a suite, with the
// measurements that the paper's observations are checked on (cross-checks 5 and 6):
//
//   kind: stress-path
//   case:                       # a case file's content, inline
//     specimen: {...}
//     path: {type: hydrostatic, stress: 15 MPa, ...}
//     probes: {every: 1}
//
// Specimens are cached in the suite's folder (DIR/specimens/) and generated in the suite's
// warm-up with every core, so each is generated once.
// Quantities (NaN where the path or the probes do not give them):
//   k_static_below_dynamic_fraction  stages with K_static < K_dynamic / stages with both
//   inv_p_r_squared, inv_p_slope     the linear fit of 1/P (eq 24) against σ_m (GPa, per MPa)
//   inv_p_chord_departure            how far 1/P(σ_m) is from straight (analytic chord_departure)
//   inv_p_stress_exponent            b of 1/P ∝ σ_m^b (1: linear, 0.5: √σ): its curvature
//   coordination_change              last − first stage (contact coordination)
//   cracks_total, cracks_tensile, cracks_compressive, cracks_shear, bonds
//   vp_first, vp_last, vs_first, vs_last  (m/s, reference picker)
//   vp_stress_exponent, vs_stress_exponent  log–log fit of V against σ_m over the probed stages
//   peak_axial_stress_MPa, peak_differential_stress_MPa, E50_GPa, nu50  (last segment)
//   e_static_at_peak_over_max        E_static at the stage nearest the peak (of those that have
//                                    it) over its largest value in the segment
//   e_dynamic_at_peak_over_max       likewise for E_dynamic (the probed stage nearest the peak)
//   e_gap_growth                     (E_dyn − E_stat) at the peak over the same at the first
//                                    stage of the segment with both
//   nu_static_over_dynamic_start, nu_static_over_dynamic_at_peak
//   crack_onset_axial_strain         segment axial strain at which the cracks pass 1 % of bonds
//   crack_onset_axial_strain_total   the same strain counted from the start of the path (the
//                                    hydrostatic approach included: the paper does not say which
//                                    of the two its 0.5 % and 0.7 % are, ¶74)
//   nu_uniaxial_static_below_dynamic_fraction  last-segment stages with ν_static (eq 21) <
//                                    ν_dynamic (eq 20) / those with both (uniaxial strain, §5.3)
//   sigma_h_slope_late_over_early    last segment: slope of the least-squares line of σ_h against
//                                    σ_z over the second half of its stages over that of the first
//                                    half (< 1: the path bends over, Fig 17)
//   unloading_stiffening             mean M_static/M_dynamic over the stages of unloading branches
//                                    over the same ratio at the last virgin-loading stage before
//                                    the first of them; M is K (eqs 14, 15), E (17, 19) or H (22,
//                                    23), whichever the stage has. A stage unloads when its ε_z is
//                                    below the previous stage's; it is virgin when ε_z is at or
//                                    above every earlier stage's (Fjær's memory rule, ¶18;
//                                    cycle_ratios)
//   k_dynamic_affine_deviation       largest |K_dyn/K_affine − 1| over the probed stages with
//                                    K_static (all-stress segments; cross-check 4)
//   g_affine_over_dynamic_min        smallest G_affine/G_dyn over the same stages
//   dynamic_stages_rejected          probed stages whose ν_dynamic is outside [0, 0.5) (failed
//   picks,
//                                    left out of every quantity above)
//   probe_seconds_mean, path_seconds
//   and the quantities of verification/observations.hpp
#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "analytic/fits.hpp"
#include "common/nan.hpp"
#include "results/results_folder.hpp"
#include "results/stage_columns.hpp"
#include "verification/case_file.hpp"
#include "verification/case_kinds.hpp"
#include "verification/case_runner.hpp"
#include "verification/elastic_control.hpp"
#include "verification/observations.hpp"
#include "verification/specimen_cache.hpp"
#include "verification/stress_path_case.hpp"

namespace grainwave::verification {

namespace {

// Stages of the last segment of a uniaxial-strain path (eq 21 vs eq 20, the σ_h–σ_z path) and of
// unload–reload cycles anywhere on the path.
void measure_uniaxial_and_cycles(const results::StageTable& t,
                                 const std::vector<std::size_t>& last_rows, Measurements& m) {
  namespace c = results::columns;
  const auto nus = t.column_or_nan(c::kNuStaticUniaxial), nud = t.column_or_nan(c::kNuDynamic);
  auto admissible = [&](std::size_t i) { return admissible_dynamic(nud[i]); };
  int both = 0, below = 0;
  for (std::size_t i : last_rows) {
    if (std::isfinite(nus[i]) && std::isfinite(nud[i]) && admissible(i)) {
      ++both;
      below += nus[i] < nud[i];
    }
  }
  m["nu_uniaxial_static_below_dynamic_fraction"] = both > 0 ? double(below) / both : kNaN;

  m["sigma_h_slope_late_over_early"] = kNaN;
  const auto sx = t.column_or_nan(c::kSigmaX), sy = t.column_or_nan(c::kSigmaY),
             sz = t.column_or_nan(c::kSigmaZ);
  std::vector<double> h, z;
  for (std::size_t i : last_rows) {
    if (std::isfinite(sx[i]) && std::isfinite(sy[i]) && std::isfinite(sz[i])) {
      h.push_back(0.5 * (sx[i] + sy[i]));
      z.push_back(sz[i]);
    }
  }
  if (h.size() >= 4) {
    // Halves of the stages; with an odd count the middle stage belongs to both.
    const std::size_t half = (h.size() + 1) / 2, second = h.size() / 2;
    const std::span<const double> zs(z), hs(h);
    const double early = analytic::fit_linear(zs.first(half), hs.first(half)).slope;
    const double late = analytic::fit_linear(zs.subspan(second), hs.subspan(second)).slope;
    m["sigma_h_slope_late_over_early"] = results::finite_ratio(late, early);
  }

  const CycleRatios cycles = cycle_ratios(t);
  m["unloading_stiffening"] = results::finite_ratio(cycles.unloading, cycles.virgin);
}

}  // namespace

StaticOverDynamic::StaticOverDynamic(const results::StageTable& t)
    : nu_dynamic_(t.column_or_nan(results::columns::kNuDynamic)),
      pairs_{{{t.column_or_nan(results::columns::kKStatic),
               t.column_or_nan(results::columns::kKDynamic)},
              {t.column_or_nan(results::columns::kEStatic),
               t.column_or_nan(results::columns::kEDynamic)},
              {t.column_or_nan(results::columns::kHStatic),
               t.column_or_nan(results::columns::kHDynamic)}}} {}

double StaticOverDynamic::operator()(std::size_t i) const {
  if (!admissible_dynamic(nu_dynamic_[i])) return kNaN;
  for (const auto& [s, d] : pairs_)
    if (std::isfinite(s[i]) && std::isfinite(d[i]) && d[i] != 0.0) return s[i] / d[i];
  return kNaN;
}

CycleRatios cycle_ratios(const results::StageTable& t) {
  const auto ez = t.column(results::columns::kEpsZ);
  const StaticOverDynamic ratio(t);
  CycleRatios out;
  double unloading = 0.0, reloading = 0.0, max_strain = -1e300;
  int n_unloading = 0, n_reloading = 0;
  bool unloaded = false;
  for (std::size_t i = 0; i < ez.size(); ++i) {
    const bool unloads = i > 0 && ez[i] < ez[i - 1];
    const bool below_max = ez[i] < max_strain;
    max_strain = std::max(max_strain, ez[i]);
    unloaded = unloaded || unloads;
    const double r = ratio(i);
    if (!std::isfinite(r)) continue;
    if (!unloaded) {
      out.virgin = r;
    } else if (unloads) {
      unloading += r;
      ++n_unloading;
    } else if (below_max) {
      reloading += r;
      ++n_reloading;
    }
  }
  if (n_unloading > 0) out.unloading = unloading / n_unloading;
  if (n_reloading > 0) out.reloading = reloading / n_reloading;
  return out;
}

bool admissible_dynamic(double nu_dynamic) {
  return !std::isfinite(nu_dynamic) || (nu_dynamic >= 0.0 && nu_dynamic < 0.5);
}

namespace {

// The stages.csv columns the measurements read, the dynamic ones of inadmissible probes blanked.
struct PathColumns {
  std::vector<double> sm, ez, ks, es, nus, kd, ed, nud, vp, vs, inv_p, coordination;
  int rejected = 0;  // stages whose dynamic values were left out
};

PathColumns path_columns(const results::StageTable& t) {
  namespace c = results::columns;
  PathColumns p{t.column(c::kSigmaMean),       t.column(c::kEpsZ),
                t.column(c::kKStatic),         t.column(c::kEStatic),
                t.column(c::kNuStatic),        t.column_or_nan(c::kKDynamic),
                t.column_or_nan(c::kEDynamic), t.column_or_nan(c::kNuDynamic),
                t.column_or_nan(c::kVp),       t.column_or_nan(c::kVs),
                t.column_or_nan(c::kInverseP), t.column(c::kCoordination)};
  // A probe whose picks give ν_dynamic outside [0, 0.5) (Vs above Vp/√2; near failure the
  // cracking specimen's own motion can beat the pulse) measured no elastic wave: its dynamic
  // values are left out of every quantity and counted.
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (!admissible_dynamic(p.nud[i])) {
      ++p.rejected;
      p.kd[i] = p.ed[i] = p.nud[i] = p.vp[i] = p.vs[i] = p.inv_p[i] = kNaN;
    }
  }
  return p;
}

// Hydrostatic-type observations (paper §5.1, §6): K_static below K_dynamic, 1/P against σ_m,
// the velocities' stress exponents, the coordination's change.
void measure_hydrostatic(const PathColumns& p, Measurements& m) {
  const std::size_t n = p.sm.size();
  int both = 0, below = 0;
  std::vector<double> p_x, p_y, v_sigma, v_p, v_s;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isfinite(p.ks[i]) && std::isfinite(p.kd[i])) {
      ++both;
      below += p.ks[i] < p.kd[i];
    }
    if (std::isfinite(p.inv_p[i]) && p.inv_p[i] > 0.0) {
      p_x.push_back(p.sm[i]);
      p_y.push_back(p.inv_p[i]);
    }
    if (std::isfinite(p.vp[i]) && std::isfinite(p.vs[i]) && p.sm[i] > 0.0) {
      v_sigma.push_back(p.sm[i]);
      v_p.push_back(p.vp[i]);
      v_s.push_back(p.vs[i]);
    }
  }
  m["k_static_below_dynamic_fraction"] = both > 0 ? double(below) / both : kNaN;
  m["inv_p_r_squared"] = kNaN;
  m["inv_p_slope"] = kNaN;
  m["inv_p_chord_departure"] = analytic::chord_departure(p_x, p_y);
  m["inv_p_stress_exponent"] = kNaN;
  if (p_x.size() >= 3) {
    const analytic::LinearFit f = analytic::fit_linear(p_x, p_y);
    m["inv_p_r_squared"] = f.r_squared;
    m["inv_p_slope"] = f.slope;
    m["inv_p_stress_exponent"] = analytic::fit_power_law(p_x, p_y).exponent;
  }
  m["vp_first"] = v_p.empty() ? kNaN : v_p.front();
  m["vp_last"] = v_p.empty() ? kNaN : v_p.back();
  m["vs_first"] = v_s.empty() ? kNaN : v_s.front();
  m["vs_last"] = v_s.empty() ? kNaN : v_s.back();
  m["vp_stress_exponent"] = kNaN;
  m["vs_stress_exponent"] = kNaN;
  if (v_sigma.size() >= 3) {
    m["vp_stress_exponent"] = analytic::fit_power_law(v_sigma, v_p).exponent;
    m["vs_stress_exponent"] = analytic::fit_power_law(v_sigma, v_s).exponent;
  }
  m["coordination_change"] = n > 0 ? p.coordination.back() - p.coordination.front() : kNaN;
}

// Cross-check 4: the probed moduli against the affine estimate of each stage's contact list
// (verification/affine_contacts.hpp), on the stages with K_static (all-stress segments).
void measure_affine_agreement(const results::StageTable& t, const PathColumns& p, Measurements& m) {
  namespace c = results::columns;
  const auto k_aff = t.column_or_nan(c::kKAffine), g_aff = t.column_or_nan(c::kGAffine),
             gd = t.column_or_nan(c::kGDynamic);
  double worst = kNaN, g_min = kNaN;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (!std::isfinite(p.ks[i])) continue;
    const double k_ratio = results::finite_ratio(p.kd[i], k_aff[i]);
    if (std::isfinite(k_ratio) && !(std::abs(k_ratio - 1.0) <= worst))
      worst = std::abs(k_ratio - 1.0);
    const double g_ratio = std::isfinite(p.kd[i]) ? results::finite_ratio(g_aff[i], gd[i]) : kNaN;
    if (std::isfinite(g_ratio) && !(g_ratio >= g_min)) g_min = g_ratio;
  }
  m["k_dynamic_affine_deviation"] = worst;
  m["g_affine_over_dynamic_min"] = g_min;
}

// Deviatoric observations at the last segment's peak (paper §5.2, §5.3): E's decline, the gap
// between static and dynamic, ν's ratio, the crack onset.
void measure_at_peak(const PathColumns& p, const LastSegment& last_seg, Measurements& m) {
  const std::vector<std::size_t>& rows = last_seg.rows;
  const auto &ez = p.ez, &es = p.es, &ed = p.ed, &nus = p.nus, &nud = p.nud;
  m["e_static_at_peak_over_max"] = kNaN;
  m["e_dynamic_at_peak_over_max"] = kNaN;
  m["e_gap_growth"] = kNaN;
  m["nu_static_over_dynamic_start"] = kNaN;
  m["nu_static_over_dynamic_at_peak"] = kNaN;
  m["crack_onset_axial_strain"] = kNaN;
  m["crack_onset_axial_strain_total"] = kNaN;
  const double peak_strain = last_seg.peak_strain;
  if (rows.empty() || !std::isfinite(peak_strain)) return;
  // Segment strains count from the segment's start.
  const double origin = last_seg.origin;
  // The stage nearest the peak among those where `has` holds (probes may skip stages).
  auto nearest_peak = [&](auto has) -> std::optional<std::size_t> {
    std::optional<std::size_t> best;
    for (std::size_t i : rows)
      if (has(i) && (!best || std::abs(ez[i] - origin - peak_strain) <
                                  std::abs(ez[*best] - origin - peak_strain)))
        best = i;
    return best;
  };
  auto all_finite = [&](std::size_t i) {
    return std::isfinite(es[i]) && std::isfinite(ed[i]) && std::isfinite(nus[i]) &&
           std::isfinite(nud[i]);
  };
  double es_max = -1.0, ed_max = -1.0;
  for (std::size_t i : rows) {
    if (std::isfinite(es[i])) es_max = std::max(es_max, es[i]);
    if (std::isfinite(ed[i])) ed_max = std::max(ed_max, ed[i]);
  }
  if (auto i = nearest_peak([&](std::size_t k) { return std::isfinite(es[k]); }); i && es_max > 0)
    m["e_static_at_peak_over_max"] = es[*i] / es_max;
  if (auto i = nearest_peak([&](std::size_t k) { return std::isfinite(ed[k]); }); i && ed_max > 0)
    m["e_dynamic_at_peak_over_max"] = ed[*i] / ed_max;
  if (auto pk = nearest_peak(all_finite)) {
    m["nu_static_over_dynamic_at_peak"] = results::finite_ratio(nus[*pk], nud[*pk]);
    for (std::size_t i : rows)
      if (all_finite(i)) {
        m["e_gap_growth"] = results::finite_ratio(ed[*pk] - es[*pk], ed[i] - es[i]);
        m["nu_static_over_dynamic_start"] = results::finite_ratio(nus[i], nud[i]);
        break;
      }
  }
  if (const auto onset = last_seg.onset) {
    m["crack_onset_axial_strain"] = ez[*onset] - origin;
    m["crack_onset_axial_strain_total"] = ez[*onset];
  }
}

}  // namespace

Measurements stress_path_measurements(const results::StageTable& t, const nlohmann::json& summary) {
  Measurements m;
  const PathColumns p = path_columns(t);
  m["dynamic_stages_rejected"] = p.rejected;
  measure_hydrostatic(p, m);
  measure_affine_agreement(t, p, m);
  const nlohmann::json& by_mode = summary["cracks_by_mode"];
  m["cracks_total"] = summary["cracks_total"].get<double>();
  m["cracks_tensile"] = by_mode["tensile"].get<double>();
  m["cracks_compressive"] = by_mode["compressive"].get<double>();
  m["cracks_shear"] = by_mode["shear"].get<double>();
  m["bonds"] = summary["specimen"]["bonds"].get<double>();

  // Deviatoric observations on the last segment (paper §5.2, §5.3).
  const nlohmann::json& last = summary["segments"].back();
  auto value = [&](const char* key) {
    return last.contains(key) && last[key].is_number() ? last[key].get<double>() : kNaN;
  };
  m["peak_axial_stress_MPa"] = value("peak_axial_stress_MPa");
  m["peak_differential_stress_MPa"] = value("peak_differential_stress_MPa");
  m["E50_GPa"] = value("E50_GPa");
  m["nu50"] = value("nu50");
  const LastSegment last_seg = last_segment(t, summary);
  measure_at_peak(p, last_seg, m);
  measure_uniaxial_and_cycles(t, last_seg.rows, m);
  for (const auto& [name, value] : observation_measurements(t, last_seg)) m[name] = value;
  m["probe_seconds_mean"] = summary["probes"]["count"].get<int>() > 0
                                ? summary["probes"]["wall_seconds_mean"].get<double>()
                                : kNaN;
  m["path_seconds"] = summary["path_seconds"].get<double>();
  return m;
}

namespace {
std::filesystem::path suite_specimen_cache(const CaseContext& ctx) {
  return (ctx.out_dir / "..").lexically_normal() / "specimens";
}
}  // namespace

lab::Specimen suite_specimen(const CaseSpec& spec, const CaseContext& ctx) {
  lab::GenesisParams g = spec.genesis;
  g.threads = ctx.threads;
  g.progress = [&ctx](const std::string& message) { ctx.report(message); };
  return cached_specimen(suite_specimen_cache(ctx), spec.specimen_hash, spec.specimen_description,
                         g, nullptr, [&ctx](const std::string& message) { ctx.note(message); });
}

nlohmann::json run_case_in_suite(const CaseSpec& spec, const CaseContext& ctx,
                                 const std::filesystem::path& out) {
  RunOptions options;
  options.out = out.empty() ? ctx.out_dir : out;
  options.cache = suite_specimen_cache(ctx);
  options.threads = ctx.threads;
  options.log = [&ctx](const std::string& message) { ctx.report(message); };
  options.announce = [&ctx](const std::string& message) { ctx.note(message); };
  options.config_key = ctx.config_key;  // stage checkpoints, and --resume from them
  options.resume = ctx.resume;
  options.stop_after_stage = ctx.stop_after_stage;
  return run_case(spec, options);
}

namespace {
// The boundary's share of the measured strains (the platens' compliance and the looser layer of
// spheres along flat plates), from the two strain measures of stages.csv:
//   plates_over_interior_volumetric_strain  ε_v of the plates over the interior gauge's at the
//       last stage of the first all-stress segment (the hydrostatic loading or approach)
//   uniaxial_lateral_over_axial  |Δε_lateral / Δε_axial| of the interior over every segment whose
//       lateral plates are fixed (the larger lateral axis; increments from the segment's start,
//       taken at its last stage: the secant of the whole compaction); the worst such segment
Measurements boundary_measurements(const results::StageTable& t, const CaseSpec& spec) {
  namespace c = results::columns;
  Measurements m;
  m["plates_over_interior_volumetric_strain"] = kNaN;
  m["uniaxial_lateral_over_axial"] = kNaN;
  const std::size_t n = t.rows();
  if (n == 0 || !t.has_column(c::kEpsXInterior)) return m;
  const auto segment = t.column(c::kSegment);
  std::array<std::vector<double>, 3> plates{t.column(c::kEpsXPlates), t.column(c::kEpsYPlates),
                                            t.column(c::kEpsZPlates)};
  std::array<std::vector<double>, 3> gauge{t.column(c::kEpsXInterior), t.column(c::kEpsYInterior),
                                           t.column(c::kEpsZInterior)};
  auto last_row_of = [&](std::size_t k) -> std::optional<std::size_t> {
    std::optional<std::size_t> last;
    for (std::size_t i = 0; i < n; ++i)
      if (segment[i] == double(k)) last = i;
    return last;
  };
  auto all_stress = [&](const lab::Segment& seg) {
    return std::all_of(seg.axes.begin(), seg.axes.end(),
                       [](const lab::AxisProgram& a) { return a.mode == lab::AxisMode::stress; });
  };
  for (std::size_t k = 0; k < spec.segments.size(); ++k) {
    if (!all_stress(spec.segments[k])) continue;
    if (const auto i = last_row_of(k)) {
      const double ev_plates = plates[0][*i] + plates[1][*i] + plates[2][*i];
      const double ev_gauge = gauge[0][*i] + gauge[1][*i] + gauge[2][*i];
      m["plates_over_interior_volumetric_strain"] = results::finite_ratio(ev_plates, ev_gauge);
    }
    break;
  }
  double worst = kNaN;
  for (std::size_t k = 0; k < spec.segments.size(); ++k) {
    const lab::Segment& seg = spec.segments[k];
    const int a = seg.drive_axis;
    bool lateral_fixed = !stress_axis(seg, a);
    for (int b = 0; b < 3; ++b)
      if (b != a) lateral_fixed &= !stress_axis(seg, b) && seg.axes[b].strain_rate == 0.0;
    const auto end = last_row_of(k);
    if (!lateral_fixed || !end) continue;
    const auto start = k > 0 ? last_row_of(k - 1) : std::optional<std::size_t>();
    auto increment = [&](int b) { return gauge[b][*end] - (start ? gauge[b][*start] : 0.0); };
    double lateral = 0.0;
    for (int b = 0; b < 3; ++b)
      if (b != a) lateral = std::max(lateral, std::abs(increment(b)));
    const double r = std::abs(results::finite_ratio(lateral, increment(a)));
    if (std::isfinite(r) && !(r <= worst)) worst = r;
  }
  m["uniaxial_lateral_over_axial"] = worst;
  return m;
}

// The case's frozen-plasticity control in DIR/<case>/elastic-control/ (its own checkpoints under
// its own configuration key), and DIR/<case>/ratios.csv of the case against it.
Measurements run_elastic_control_in_suite(const CaseSpec& spec, const results::StageTable& stages,
                                          const CaseContext& ctx) {
  CaseContext control_ctx = ctx;
  if (!ctx.config_key.empty()) control_ctx.config_key = ctx.config_key + "/elastic-control";
  const std::filesystem::path out = ctx.out_dir / kElasticControlFolder;
  ctx.report("elastic control (plasticity frozen)");
  Measurements m{{"elastic_control_failed", 0.0}};
  try {
    run_case_in_suite(elastic_control_spec(spec), control_ctx, out);
  } catch (const dem::SimulationFailure& e) {
    // Bonds still fail in the control (eq 9), and without plastic relief they fail violently
    // past the peak: its stages up to the failure (run_case wrote them) still give the floor.
    ctx.note(fmt::format("the elastic control failed ({}); its ratios end there", e.what()));
    m["elastic_control_failed"] = 1.0;
  }
  const results::StageTable control = results::StageTable::read(out / "stages.csv");
  const results::StageTable ratios = control_ratios(stages, control);
  ratios.write(ctx.out_dir / "ratios.csv");
  for (const auto& [name, value] : control_ratio_measurements(ratios, stages)) m[name] = value;
  m["unloading_gap_closed"] = unloading_gap_closed(stages, control);
  return m;
}
}  // namespace

CaseKind stress_path_case_kind() {
  CaseKind kind;
  kind.name = "stress-path";
  kind.summary = "a DEM case (specimen, law, stress path, stages, probes) with the paper's checks";
  kind.quantities = {"k_static_below_dynamic_fraction",
                     "inv_p_r_squared",
                     "inv_p_slope",
                     "inv_p_chord_departure",
                     "inv_p_stress_exponent",
                     "coordination_change",
                     "k_dynamic_affine_deviation",
                     "g_affine_over_dynamic_min",
                     "cracks_total",
                     "cracks_tensile",
                     "cracks_compressive",
                     "cracks_shear",
                     "bonds",
                     "vp_first",
                     "vp_last",
                     "vs_first",
                     "vs_last",
                     "vp_stress_exponent",
                     "vs_stress_exponent",
                     "peak_axial_stress_MPa",
                     "peak_differential_stress_MPa",
                     "E50_GPa",
                     "nu50",
                     "e_static_at_peak_over_max",
                     "e_dynamic_at_peak_over_max",
                     "e_gap_growth",
                     "nu_static_over_dynamic_start",
                     "nu_static_over_dynamic_at_peak",
                     "crack_onset_axial_strain",
                     "crack_onset_axial_strain_total",
                     "nu_uniaxial_static_below_dynamic_fraction",
                     "sigma_h_slope_late_over_early",
                     "unloading_stiffening",
                     "dynamic_stages_rejected",
                     "probe_seconds_mean",
                     "path_seconds",
                     "plates_over_interior_volumetric_strain",
                     "uniaxial_lateral_over_axial"};
  for (const std::string& q : observation_quantities()) kind.quantities.push_back(q);
  for (const std::string& q : control_ratio_quantities()) kind.quantities.push_back(q);
  kind.quantities.push_back("elastic_control_failed");
  kind.expected_seconds = 60.0;
  kind.warms_up = true;  // genesis of shared specimens with every core
  kind.prepare = [](const ConfigSection& c) -> CaseRun {
    const CaseSpec spec = read_case(c.section("case"), CaseUse::suite);
    return [spec](const CaseContext& ctx) -> Measurements {
      if (ctx.warm_up) {  // the specimen, once for every case of the suite that uses it
        if (spec.source == CaseSpec::Source::generate) suite_specimen(spec, ctx);
        return {};
      }
      const nlohmann::json summary = run_case_in_suite(spec, ctx);
      const results::StageTable stages = results::StageTable::read(ctx.out_dir / "stages.csv");
      Measurements m = stress_path_measurements(stages, summary);
      for (const auto& [name, value] : boundary_measurements(stages, spec)) m[name] = value;
      for (const auto& [name, value] : slice_measurements(ctx.out_dir)) m[name] = value;
      if (spec.control == CaseSpec::Control::elastic) {
        for (const auto& [name, value] : run_elastic_control_in_suite(spec, stages, ctx))
          m[name] = value;
      }
      return m;
    };
  };
  return kind;
}

}  // namespace grainwave::verification
