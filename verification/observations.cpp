#include "verification/observations.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <span>

#include "analytic/fits.hpp"
#include "common/nan.hpp"
#include "results/stage_columns.hpp"
#include "verification/stress_path_case.hpp"

namespace grainwave::verification {
namespace {

// The rows of one segment, in order.
std::vector<std::size_t> rows_of_segment(const results::StageTable& t, double segment) {
  const auto s = t.column(results::columns::kSegment);
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s[i] == segment) rows.push_back(i);
  return rows;
}

// Hydrostatic-type observations over every stage with both bulk moduli (¶67, ¶68 vs ¶80) and
// the plastic indicator of the first segment (¶81).
void measure_bulk_moduli(const results::StageTable& t, Measurements& m) {
  namespace c = results::columns;
  const auto ks = t.column_or_nan(c::kKStatic), kd = t.column_or_nan(c::kKDynamic),
             nud = t.column_or_nan(c::kNuDynamic);
  std::optional<std::size_t> first, last;
  for (std::size_t i = 0; i < t.rows(); ++i)
    if (std::isfinite(ks[i]) && std::isfinite(kd[i]) && admissible_dynamic(nud[i])) {
      if (!first) first = i;
      last = i;
    }
  m["k_ratio_trend"] = m["k_gap_growth"] = kNaN;
  if (first && last && *last != *first) {
    m["k_ratio_trend"] = results::finite_ratio(ks[*last] / kd[*last], ks[*first] / kd[*first]);
    m["k_gap_growth"] = results::finite_ratio(kd[*last] - ks[*last], kd[*first] - ks[*first]);
  }
  const auto pz = t.column_or_nan(c::kPlasticIndicator);
  const auto segment0 = rows_of_segment(t, 0.0);
  m["plastic_at_first_stage"] =
      segment0.empty() ? kNaN : results::finite_ratio(pz[segment0.front()], pz[segment0.back()]);
}

// When E_static and ν_static change (¶71, ¶72) and how that lines up with the onset (¶73).
// ν_static is read up to the peak (`to_peak`): past it a localising specimen's lateral strain
// is no longer a material's.
void measure_modulus_changes(const results::StageTable& t, const std::vector<std::size_t>& rows,
                             const std::vector<std::size_t>& to_peak,
                             std::optional<std::size_t> onset, Measurements& m) {
  namespace c = results::columns;
  const auto ez = t.column(c::kEpsZ), es = t.column_or_nan(c::kEStatic),
             nus = t.column_or_nan(c::kNuStatic);
  for (const char* k : {"e_static_drop_strain", "nu_static_rise_strain", "nu_static_rise",
                        "e_static_drop_after_onset", "nu_static_rise_after_onset"})
    m[k] = kNaN;
  std::optional<std::size_t> e_max, nu_first, nu_max;
  for (std::size_t i : rows)
    if (std::isfinite(es[i]) && (!e_max || es[i] > es[*e_max])) e_max = i;
  for (std::size_t i : to_peak) {
    if (!std::isfinite(nus[i])) continue;
    if (!nu_first) nu_first = i;
    if (!nu_max || nus[i] > nus[*nu_max]) nu_max = i;
  }
  if (e_max)
    for (std::size_t i : rows)
      if (i > *e_max && std::isfinite(es[i]) && es[i] <= 0.5 * es[*e_max]) {
        m["e_static_drop_strain"] = ez[i];
        break;
      }
  if (nu_first && nu_max && *nu_max != *nu_first) {
    m["nu_static_rise"] = nus[*nu_max] - nus[*nu_first];
    // The knee of the rise: the stage farthest below the chord from the first value to the
    // largest (a rise that steepens lies below its chord; its knee is where it turns up).
    const double x0 = ez[*nu_first], y0 = nus[*nu_first];
    const double slope = (nus[*nu_max] - y0) / (ez[*nu_max] - x0);
    double deepest = 0.0;
    for (std::size_t i : to_peak) {
      if (i < *nu_first || i > *nu_max || !std::isfinite(nus[i])) continue;
      const double below = y0 + slope * (ez[i] - x0) - nus[i];
      if (below > deepest) {
        deepest = below;
        m["nu_static_rise_strain"] = ez[i];
      }
    }
  }
  if (onset) {
    m["e_static_drop_after_onset"] = m["e_static_drop_strain"] - ez[*onset];
    m["nu_static_rise_after_onset"] = m["nu_static_rise_strain"] - ez[*onset];
  }
}

// From the onset on: ν_s/ν_d at its largest (¶72), coordination and ε_c,pz (Figs 12c, 13c), and
// ν_static of eq 21 in uniaxial compaction (¶76).
void measure_after_onset(const results::StageTable& t, const std::vector<std::size_t>& rows,
                         std::optional<std::size_t> onset, Measurements& m) {
  namespace c = results::columns;
  const auto nus = t.column_or_nan(c::kNuStatic), nud = t.column_or_nan(c::kNuDynamic),
             nuu = t.column_or_nan(c::kNuStaticUniaxial), z = t.column_or_nan(c::kCoordination),
             pz = t.column_or_nan(c::kPlasticIndicator);
  for (const char* k : {"nu_static_over_dynamic_max", "coordination_change_after_onset",
                        "plastic_growth_after_onset", "nu_uniaxial_after_over_before_onset"})
    m[k] = kNaN;
  if (!onset) return;
  double largest = kNaN, after = 0.0, before = 0.0;
  int n_after = 0, n_before = 0;
  for (std::size_t i : rows) {
    if (i >= *onset && std::isfinite(nus[i]) && std::isfinite(nud[i]) && nud[i] > 0.0 &&
        admissible_dynamic(nud[i]) && !(nus[i] / nud[i] <= largest))
      largest = nus[i] / nud[i];
    if (!std::isfinite(nuu[i])) continue;
    (i >= *onset ? after : before) += nuu[i];
    ++(i >= *onset ? n_after : n_before);
  }
  m["nu_static_over_dynamic_max"] = largest;
  m["coordination_change_after_onset"] = z[rows.back()] - z[*onset];
  m["plastic_growth_after_onset"] = results::finite_ratio(pz[rows.back()], pz[*onset]);
  if (n_after > 0 && n_before > 0)
    m["nu_uniaxial_after_over_before_onset"] = (after / n_after) / (before / n_before);
}

// dσ_h/dσ_z over the first half of the last segment (¶77) and Vp's anisotropy up to the peak
// (¶69; probes along x and y give Vp_x_m_s, Vp_y_m_s).
void measure_path_and_anisotropy(const results::StageTable& t, const std::vector<std::size_t>& rows,
                                 double peak_strain, double origin, Measurements& m) {
  namespace c = results::columns;
  const auto sx = t.column_or_nan(c::kSigmaX), sy = t.column_or_nan(c::kSigmaY),
             sz = t.column_or_nan(c::kSigmaZ), ez = t.column(c::kEpsZ);
  std::vector<double> h, z;
  for (std::size_t i : rows) {
    h.push_back(0.5 * (sx[i] + sy[i]));
    z.push_back(sz[i]);
  }
  m["sigma_h_slope_early"] = kNaN;
  if (h.size() >= 4 && std::all_of(h.begin(), h.end(), [](double v) { return std::isfinite(v); })) {
    const std::size_t half = (h.size() + 1) / 2;
    m["sigma_h_slope_early"] = analytic::fit_linear(std::span<const double>(z).first(half),
                                                    std::span<const double>(h).first(half))
                                   .slope;
  }
  const auto vz = t.column_or_nan(c::kVp), vx = t.column_or_nan(c::velocity_along(c::kVp, "x")),
             vy = t.column_or_nan(c::velocity_along(c::kVp, "y")),
             nud = t.column_or_nan(c::kNuDynamic);
  double largest = kNaN;
  for (std::size_t i : rows) {
    if (std::isfinite(peak_strain) && ez[i] - origin > peak_strain) break;
    const double lateral = 0.5 * (vx[i] + vy[i]);
    const double r = admissible_dynamic(nud[i]) ? results::finite_ratio(vz[i], lateral) : kNaN;
    if (std::isfinite(r) && !(r <= largest)) largest = r;
  }
  m["vp_axial_over_lateral"] = largest;
}

// The share of Σ|ε_v − mean| carried by the tenth of the cells that deviate most.
double top_decile_share(const results::StageTable& slice) {
  const auto ev = slice.column("eps_v"), count = slice.column("count");
  std::vector<double> dev;
  double mean = 0.0;
  for (std::size_t i = 0; i < ev.size(); ++i)
    if (std::isfinite(ev[i]) && count[i] > 0) {
      dev.push_back(ev[i]);
      mean += ev[i];
    }
  if (dev.size() < 10) return kNaN;
  mean /= double(dev.size());
  for (double& d : dev) d = std::abs(d - mean);
  std::sort(dev.begin(), dev.end(), std::greater<>());
  double top = 0.0, all = 0.0;
  for (std::size_t i = 0; i < dev.size(); ++i) {
    all += dev[i];
    if (i < dev.size() / 10) top += dev[i];
  }
  return results::finite_ratio(top, all);
}

}  // namespace

Measurements slice_measurements(const std::filesystem::path& case_dir) {
  Measurements m{{"slice_localisation", kNaN}, {"slice_localisation_growth", kNaN}};
  std::map<int, std::filesystem::path> slices;  // by segment
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(case_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".csv" || name.rfind("strain_slice_", 0) != 0) continue;
    try {
      slices[std::stoi(name.substr(13))] = entry.path();
    } catch (const std::exception&) {
    }
  }
  if (slices.size() < 2) return m;
  const double first = top_decile_share(results::StageTable::read(slices.begin()->second));
  const double last = top_decile_share(results::StageTable::read(slices.rbegin()->second));
  m["slice_localisation"] = last;
  m["slice_localisation_growth"] = results::finite_ratio(last, first);
  return m;
}

LastSegment last_segment(const results::StageTable& t, const nlohmann::json& summary) {
  const nlohmann::json& segments = summary["segments"];
  const std::size_t k = segments.size() - 1;
  LastSegment last;
  last.rows = rows_of_segment(t, double(k));
  last.origin = k > 0 ? segments[k - 1]["end_strain"][2].get<double>() : 0.0;
  const nlohmann::json& end = segments[k];
  if (end.contains("peak_axial_strain") && end["peak_axial_strain"].is_number())
    last.peak_strain = end["peak_axial_strain"].get<double>();
  const double bonds = summary["specimen"]["bonds"].get<double>();
  if (!last.rows.empty()) {
    const auto cracks = t.column(results::columns::kCracksTotal);
    const double before = cracks[last.rows.front()];
    for (std::size_t i : last.rows)
      if (cracks[i] - before >= 0.01 * bonds) {
        last.onset = i;
        break;
      }
  }
  return last;
}

Measurements observation_measurements(const results::StageTable& t, const LastSegment& last) {
  Measurements m;
  measure_bulk_moduli(t, m);
  const CycleRatios cycles = cycle_ratios(t);
  m["reload_stiffening"] = results::finite_ratio(cycles.reloading, cycles.virgin);
  // The stages up to the peak (all of them where the segment has none).
  const auto ez = t.column(results::columns::kEpsZ);
  std::vector<std::size_t> to_peak;
  for (std::size_t i : last.rows)
    if (!(ez[i] - last.origin > last.peak_strain)) to_peak.push_back(i);
  measure_modulus_changes(t, last.rows, to_peak, last.onset, m);
  measure_after_onset(t, last.rows, last.onset, m);
  if (!last.rows.empty())
    measure_path_and_anisotropy(t, last.rows, last.peak_strain, last.origin, m);
  return m;
}

Measurements observation_measurements(const results::StageTable& t, const nlohmann::json& summary) {
  return observation_measurements(t, last_segment(t, summary));
}

const std::vector<std::string>& observation_quantities() {
  static const std::vector<std::string> names{"k_ratio_trend",
                                              "k_gap_growth",
                                              "plastic_at_first_stage",
                                              "e_static_drop_strain",
                                              "nu_static_rise_strain",
                                              "e_static_drop_after_onset",
                                              "nu_static_rise_after_onset",
                                              "nu_static_rise",
                                              "nu_static_over_dynamic_max",
                                              "coordination_change_after_onset",
                                              "plastic_growth_after_onset",
                                              "nu_uniaxial_after_over_before_onset",
                                              "sigma_h_slope_early",
                                              "vp_axial_over_lateral",
                                              "reload_stiffening",
                                              "slice_localisation",
                                              "slice_localisation_growth"};
  return names;
}

}  // namespace grainwave::verification
