// Case kind `pack-scaling` (cross-checks 3 and 4, random-pack half): an unbonded random pack of
// Hertz–Mindlin or power-2 contacts (the Li–Fjær unbonded law, eq 1, made elastic: p_a = p_b =
// 0) loaded hydrostatically through stages (e.g. 1 → 30 MPa) and probed at each, the run being
// an ordinary stress-path case (verification/case_runner.hpp; `case:` is a case file). From its
// stages.csv:
//
//   cross-check 3  the fitted exponents n of V ∝ σ_m^n (Vp, Vs from the reference picker)
//                  against the EMT exponents of the same stages computed with the DEM's own
//                  coordination number Z(σ) and porosity φ(σ) of the pack's interior (pair
//                  contacts per sphere and porosity two diameters or more from every wall)
//                  (analytic/effective_medium.hpp: Hertz–Mindlin no-slip, f = 1, or the
//                  power-2 law, at each stage's σ_m, Z, φ; the same log–log fit). Fixed-Z EMT
//                  gives exactly 1/6 (Hertz) or 1/4 (power-2); V ∝ Z^{1/3} σ^{1/6} (Hertz) and
//                  Z^{1/4} σ^{1/4} (power-2) with Z(σ), so a rising Z raises the exponent.
//   cross-check 4  K_dyn (eq 15, from the probe) against K_affine of the stage's own contact
//                  list (verification/affine_contacts.hpp), and G_affine over G_dyn = ρ Vs².
//
//   kind: pack-scaling
//   case: {...a case file: specimen with bonds: false, law, a general path of all-stress
//          segments ending at the stages, stages: {every_stress: 1000 MPa}, probes...}
//
// Writes DIR/pack_scaling.csv (per probed stage: σ_m, Z, φ, DEM and EMT velocities, moduli,
// their log10 and the fitted lines) beside the case's own files.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include "analytic/effective_medium.hpp"
#include "common/nan.hpp"
#include "results/results_folder.hpp"
#include "results/stage_columns.hpp"
#include "verification/case_file.hpp"
#include "verification/case_kinds.hpp"
#include "verification/case_runner.hpp"
#include "verification/lattice_case_support.hpp"
#include "verification/pack_scaling_case.hpp"
#include "verification/stress_path_case.hpp"

namespace grainwave::verification {

namespace {

constexpr double kLabExponent = 0.25;  // Vp ∝ σ^{1/4}: dry sands and weak sandstones (§3.7)

struct PackTheory {
  analytic::EmtModel model;
  analytic::GrainProperties grain;
};

// The EMT of the case's pair law; ConfigError for a law that is not an elastic unbonded one.
PackTheory theory_of(const CaseSpec& spec, const ConfigSection& c) {
  if (spec.source != CaseSpec::Source::generate)
    c.fail("case", "pack-scaling needs a generated specimen (its mean radius enters the EMT)");
  const double mean_radius = 0.5 * (spec.genesis.radius_min + spec.genesis.radius_max);
  if (const auto* hm = std::get_if<dem::LawChoice<dem::HertzMindlinLaw>>(&spec.pair_law)) {
    const double g = hm->params.youngs_modulus / (2.0 * (1.0 + hm->params.poisson_ratio));
    return {analytic::HertzMindlin{1.0}, {g, hm->params.poisson_ratio, spec.genesis.density}};
  }
  if (const auto* lf = std::get_if<dem::LawChoice<dem::LiFjaerLaw>>(&spec.pair_law)) {
    const auto& p = lf->params;
    if (p.p_a != 0.0 || p.p_b != 0.0 || spec.bond_pairs)
      c.fail("case",
             "pack-scaling with li-fjaer needs the power-2 law: p_a: 0, p_b: 0 and "
             "specimen bonds: false");
    return {analytic::Power2Unbonded{p.a_k, mean_radius, p.b_ub},
            {p.G_s, p.nu_s, spec.genesis.density}};
  }
  c.fail("case", "pack-scaling needs law hertz-mindlin or li-fjaer (power-2: p_a = p_b = 0)");
}

double finite_min(const std::vector<double>& v) {
  double m = kNaN;
  for (double x : v)
    if (std::isfinite(x) && !(x >= m)) m = x;
  return m;
}

double finite_max(const std::vector<double>& v) {
  double m = kNaN;
  for (double x : v)
    if (std::isfinite(x) && !(x <= m)) m = x;
  return m;
}

// One series of V(σ) and K(σ) over stages, with the Z and φ of the same stages.
struct ScalingSeries {
  std::vector<double> s, z, phi, vp, vs, k;  // σ_m in Pa; velocities m/s; K any unit
};

// The EMT of the same stages (with the DEM's Z(σ), φ(σ), and with both held at the first stage's).
struct EmtSeries {
  std::vector<double> vp, vs, k, vp_fixed_z, vs_fixed_z;
};

EmtSeries emt_series(const ScalingSeries& d, const analytic::EmtModel& model,
                     const analytic::GrainProperties& grain) {
  EmtSeries e;  // empty for no stages
  for (std::size_t k = 0; k < d.s.size(); ++k) {
    const auto own = analytic::effective_moduli(
        model, grain, {d.phi[k], analytic::Coordination::constant(d.z[k])}, d.s[k]);
    const auto fixed = analytic::effective_moduli(
        model, grain, {d.phi.front(), analytic::Coordination::constant(d.z.front())}, d.s[k]);
    e.vp.push_back(own.vp);
    e.vs.push_back(own.vs);
    e.k.push_back(own.bulk_modulus);
    e.vp_fixed_z.push_back(fixed.vp);
    e.vs_fixed_z.push_back(fixed.vs);
  }
  return e;
}

// The exponents of a series against the EMT's. `tag` names the series in the keys: "" for the
// waves (vp_exponent, ...), "_elastic" for the relaxed tangent (vp_elastic_exponent, ...).
void compare_exponents(const ScalingSeries& d, const EmtSeries& e, const std::string& tag,
                       Measurements& m) {
  auto key = [&](const char* var, const char* rest) { return var + tag + "_exponent" + rest; };
  const double n_vp = log_log_slope(d.s, d.vp), n_vs = log_log_slope(d.s, d.vs);
  const double e_vp = log_log_slope(d.s, e.vp), e_vs = log_log_slope(d.s, e.vs);
  const double fixed_vp = log_log_slope(d.s, e.vp_fixed_z);
  m[key("vp", "")] = n_vp;
  m[key("vs", "")] = n_vs;
  m[key("vp", "_emt")] = e_vp;
  m[key("vs", "_emt")] = e_vs;
  m[key("vp", "_emt_fixed_z")] = fixed_vp;
  m[key("vs", "_emt_fixed_z")] = log_log_slope(d.s, e.vs_fixed_z);
  // > 0: the EMT with the DEM's Z(σ) is nearer the DEM than the fixed-Z EMT.
  m[key("vp", "_emt_gain")] = std::abs(n_vp - fixed_vp) - std::abs(n_vp - e_vp);
  m[key("vp", "_above_fixed_z")] = n_vp - fixed_vp;
  m[key("k", "")] = log_log_slope(d.s, d.k);
  m[key("k", "_emt")] = log_log_slope(d.s, e.k);
  m[key("k", "_emt_error")] = std::abs(m[key("k", "")] - m[key("k", "_emt")]);
  m[key("vp", "_minus_emt")] = n_vp - e_vp;
  m[key("vs", "_minus_emt")] = n_vs - e_vs;
  m[key("vp", "_emt_error")] = std::abs(n_vp - e_vp);
  m[key("vp", "_minus_lab")] = n_vp - kLabExponent;
}

// The relaxed tangent's series (every stage with M_elastic, G_elastic, K_elastic): velocities
// sqrt(M_el/ρ), sqrt(G_el/ρ) with ρ = (1 − φ) ρ_s of the interior, the region C is measured in.
ScalingSeries relaxed_series(const results::StageTable& t, double grain_density) {
  namespace c = results::columns;
  ScalingSeries d;
  if (!t.has_column(c::kMElastic)) return d;
  const auto sm = t.column(c::kSigmaMean), z = t.column(c::kCoordinationInterior),
             phi = t.column(c::kPorosityInterior), m_el = t.column(c::kMElastic),
             g_el = t.column(c::kGElastic), k_el = t.column(c::kKElastic);
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (!(sm[i] > 0.0 && m_el[i] > 0.0 && g_el[i] > 0.0 && k_el[i] > 0.0)) continue;
    const double rho = (1.0 - phi[i]) * grain_density;
    d.s.push_back(sm[i] * 1e6);
    d.z.push_back(z[i]);
    d.phi.push_back(phi[i]);
    d.vp.push_back(std::sqrt(m_el[i] * 1e9 / rho));
    d.vs.push_back(std::sqrt(g_el[i] * 1e9 / rho));
    d.k.push_back(k_el[i]);
  }
  return d;
}

// The S waves' guide width per stage: the mean wall spacing across the probe axis (the
// probe_box_*_m cells; NaN where the stage has none).
std::vector<double> s_guide_widths(const results::StageTable& t) {
  std::vector<double> w(t.rows(), 0.0);
  int n = 0;
  for (const char* axis : {"x", "y", "z"}) {
    const std::string name = results::columns::probe_box(axis);
    if (!t.has_column(name)) continue;
    const auto c = t.column(name);
    for (std::size_t i = 0; i < t.rows(); ++i) w[i] += c[i];
    ++n;
  }
  for (double& x : w) x = n == 2 ? x / n : kNaN;
  return w;
}

}  // namespace

double s_guide_factor(double shear_velocity, double frequency, double width) {
  // Lowest mode of a guide whose walls hold the polarization: k² = (ω/V)² − (π/W)², so
  // V_g / V = sqrt(1 − (V / 2fW)²); the factor on the modulus is its square.
  const double q = shear_velocity / (2.0 * frequency * width);
  return std::isfinite(q) ? std::max(0.0, 1.0 - q * q) : kNaN;
}

void wave_modulus_bounds(const results::StageTable& t, double grain_density, Measurements& m) {
  namespace c = results::columns;
  const auto phi = t.column(c::kPorosityInterior), k_aff = t.column(c::kKAffine),
             g_aff = t.column(c::kGAffine), vp = t.column_or_nan(c::kVp),
             vs = t.column_or_nan(c::kVs), nu_dyn = t.column_or_nan(c::kNuDynamic),
             m_el = t.column_or_nan(c::kMElastic), g_el = t.column_or_nan(c::kGElastic),
             x_p = t.column_or_nan(c::kProbeFOverFcP), x_s = t.column_or_nan(c::kProbeFOverFcS),
             distance = t.column_or_nan(c::kProbeDistance),
             front = t.column_or_nan(c::kProbeFrontDistance),
             f_s = t.column_or_nan(c::kProbeFrequencyS);
  const std::vector<double> guide = s_guide_widths(t);
  std::vector<double> p_aff, s_aff, p_aff_front, s_aff_front, p_el, s_el, p_disp, s_disp, s_guided;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (!admissible_dynamic(nu_dyn[i])) continue;  // Vs > Vp/√2: neither pick is a wave
    const double rho = (1.0 - phi[i]) * grain_density / 1e9;  // ρ V² in GPa
    const double shorter = std::pow(front[i] / distance[i], 2);
    const double m_wave = rho * vp[i] * vp[i], g_wave = rho * vs[i] * vs[i];
    p_aff.push_back(m_wave / (k_aff[i] + 4.0 / 3.0 * g_aff[i]));
    s_aff.push_back(g_wave / g_aff[i]);
    p_aff_front.push_back(p_aff.back() * shorter);
    s_aff_front.push_back(s_aff.back() * shorter);
    p_el.push_back(m_wave / m_el[i]);
    s_el.push_back(g_wave / g_el[i]);
    // Over the lattice's group-velocity floor (1 − (f/f_c)²) of the relaxed modulus.
    p_disp.push_back(p_el.back() / (1.0 - x_p[i] * x_p[i]));
    // The S floor also carries the guide's group velocity: the plates hold the displacement
    // along the polarization at the walls (header of scaling.yaml). A stage without the guide's
    // width (older stages.csv) keeps the stricter lattice floor; one below the cut-off has none.
    const double g = s_guide_factor(std::sqrt(g_el[i] / rho), f_s[i], guide[i]);
    s_guided.push_back(g);
    const double floor = (1.0 - x_s[i] * x_s[i]) * (std::isnan(g) ? 1.0 : g);
    s_disp.push_back(floor > 0.0 ? s_el.back() / floor : kNaN);
  }
  auto count = [](const std::vector<double>& v) {
    return double(std::count_if(v.begin(), v.end(), [](double x) { return std::isfinite(x); }));
  };
  m["p_modulus_stages"] = count(p_aff);
  m["s_modulus_stages"] = count(s_aff);
  m["p_modulus_over_affine_max"] = finite_max(p_aff);
  m["s_modulus_over_affine_max"] = finite_max(s_aff);
  m["p_modulus_over_affine_front_max"] = finite_max(p_aff_front);
  m["s_modulus_over_affine_front_max"] = finite_max(s_aff_front);
  m["p_modulus_over_elastic_min"] = finite_min(p_el);
  m["p_modulus_over_elastic_max"] = finite_max(p_el);
  m["s_modulus_over_elastic_min"] = finite_min(s_el);
  m["s_modulus_over_elastic_max"] = finite_max(s_el);
  m["p_modulus_over_dispersed_elastic_min"] = finite_min(p_disp);
  m["s_modulus_over_dispersed_elastic_min"] = finite_min(s_disp);
  m["s_guide_factor_min"] = finite_min(s_guided);
}

Measurements pack_scaling_measurements(const results::StageTable& t,
                                       const analytic::EmtModel& model,
                                       const analytic::GrainProperties& grain,
                                       const std::filesystem::path& csv) {
  namespace c = results::columns;
  // Z and φ of the interior (two diameters from every wall), where the probe's wave runs and
  // the affine sums are taken; the box averages are in stages.csv beside them.
  const auto sm = t.column(c::kSigmaMean), z = t.column(c::kCoordinationInterior),
             phi = t.column(c::kPorosityInterior), k_aff = t.column(c::kKAffine),
             g_aff = t.column(c::kGAffine);
  const auto vp = t.column_or_nan(c::kVp), vs = t.column_or_nan(c::kVs),
             k_dyn = t.column_or_nan(c::kKDynamic), g_dyn = t.column_or_nan(c::kGDynamic),
             nu_dyn = t.column_or_nan(c::kNuDynamic), distance = t.column_or_nan(c::kProbeDistance),
             front_distance = t.column_or_nan(c::kProbeFrontDistance),
             m_el = t.column_or_nan(c::kMElastic), g_el = t.column_or_nan(c::kGElastic),
             k_el = t.column_or_nan(c::kKElastic);
  ScalingSeries waves;
  std::vector<double> kr, gr, kr_front, gr_front;
  std::vector<std::size_t> rows;
  int rejected = 0;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (!(std::isfinite(vp[i]) && std::isfinite(vs[i]) && sm[i] > 0.0)) continue;
    if (!admissible_dynamic(nu_dyn[i])) {  // a failed pick (Vs > Vp/√2): no elastic wave
      ++rejected;
      continue;
    }
    rows.push_back(i);
    waves.s.push_back(sm[i] * 1e6);
    waves.z.push_back(z[i]);
    waves.phi.push_back(phi[i]);
    waves.vp.push_back(vp[i]);
    waves.vs.push_back(vs[i]);
    waves.k.push_back(k_dyn[i]);
    kr.push_back(k_dyn[i] / k_aff[i]);
    gr.push_back(g_aff[i] / g_dyn[i]);
    // The same with the path from the transmitter's front face: every velocity × front/centroid.
    const double shorter = std::pow(front_distance[i] / distance[i], 2);
    kr_front.push_back(kr.back() * shorter);
    gr_front.push_back(gr.back() / shorter);
  }
  const auto& s = waves.s;
  const auto &zs = waves.z, &ps = waves.phi, &dvp = waves.vp, &dvs = waves.vs;
  Measurements m;
  m["stages_probed"] = double(s.size());
  m["dynamic_stages_rejected"] = rejected;
  const EmtSeries emt = emt_series(waves, model, grain);
  compare_exponents(waves, emt, "", m);
  const auto &evp = emt.vp, &evs = emt.vs, &fvp = emt.vp_fixed_z, &fvs = emt.vs_fixed_z;
  const double n_vp = m["vp_exponent"], n_vs = m["vs_exponent"];
  // The relaxed tangent: the static long-wave limit that EMT describes, on every stage.
  const ScalingSeries relaxed = relaxed_series(t, grain.density);
  m["elastic_stages"] = double(relaxed.s.size());
  compare_exponents(relaxed, emt_series(relaxed, model, grain), "_elastic", m);
  m["coordination_first"] = zs.empty() ? kNaN : zs.front();
  m["coordination_last"] = zs.empty() ? kNaN : zs.back();
  m["coordination_exponent"] = log_log_slope(s, zs);
  m["porosity_first"] = ps.empty() ? kNaN : ps.front();
  m["porosity_last"] = ps.empty() ? kNaN : ps.back();
  m["k_dynamic_over_affine_min"] = finite_min(kr);
  m["k_dynamic_over_affine_max"] = finite_max(kr);
  double worst = kNaN;
  for (double r : kr)
    if (std::isfinite(r) && !(std::abs(r - 1.0) <= worst)) worst = std::abs(r - 1.0);
  m["k_dynamic_affine_deviation"] = worst;
  m["g_affine_over_dynamic_min"] = finite_min(gr);
  m["g_affine_over_dynamic_max"] = finite_max(gr);
  m["k_dynamic_over_affine_front_min"] = finite_min(kr_front);
  m["k_dynamic_over_affine_front_max"] = finite_max(kr_front);
  m["g_affine_over_dynamic_front_min"] = finite_min(gr_front);
  m["g_affine_over_dynamic_front_max"] = finite_max(gr_front);
  wave_modulus_bounds(t, grain.density, m);

  // The table behind the log V – log σ figure (with the fitted lines through the centroids).
  results::StageTable out({c::kSigmaMean,
                           c::kCoordinationInterior,
                           c::kPorosityInterior,
                           c::kVp,
                           c::kVs,
                           "Vp_emt_m_s",
                           "Vs_emt_m_s",
                           "Vp_emt_fixed_z_m_s",
                           "Vs_emt_fixed_z_m_s",
                           c::kKDynamic,
                           c::kKAffine,
                           c::kGDynamic,
                           c::kGAffine,
                           c::kMElastic,
                           c::kKElastic,
                           c::kGElastic,
                           "log10_sigma_m_MPa",
                           "log10_Vp_m_s",
                           "log10_Vs_m_s",
                           "log10_Vp_emt_m_s",
                           "log10_Vs_emt_m_s",
                           "log10_Vp_fit_m_s",
                           "log10_Vs_fit_m_s"});
  auto centroid = [&](const std::vector<double>& y) {
    double lx = 0.0, ly = 0.0;
    for (std::size_t k = 0; k < s.size(); ++k) {
      lx += std::log10(s[k] * 1e-6);
      ly += std::log10(y[k]);
    }
    return std::pair{lx / double(s.size()), ly / double(s.size())};
  };
  const auto [cx_p, cy_p] = centroid(dvp);
  const auto [cx_s, cy_s] = centroid(dvs);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const std::size_t i = rows[k];
    const double lx = std::log10(s[k] * 1e-6);
    out.add_row({sm[i],
                 zs[k],
                 ps[k],
                 dvp[k],
                 dvs[k],
                 evp[k],
                 evs[k],
                 fvp[k],
                 fvs[k],
                 k_dyn[i],
                 k_aff[i],
                 g_dyn[i],
                 g_aff[i],
                 m_el[i],
                 k_el[i],
                 g_el[i],
                 lx,
                 std::log10(dvp[k]),
                 std::log10(dvs[k]),
                 std::log10(evp[k]),
                 std::log10(evs[k]),
                 cy_p + n_vp * (lx - cx_p),
                 cy_s + n_vs * (lx - cx_s)});
  }
  out.write(csv);
  return m;
}

// The numbers behind a check's quantity, for its sentence in checks.json and the report.
std::string pack_scaling_note(const std::string& quantity, const Measurements& m) {
  auto v = [&](const std::string& key) {
    const auto it = m.find(key);
    return it == m.end() ? kNaN : it->second;
  };
  const std::string coordination = fmt::format(
      "Z {:.2f} → {:.2f} (d ln Z/d ln σ = {:.3f}), φ {:.4f} → {:.4f}", v("coordination_first"),
      v("coordination_last"), v("coordination_exponent"), v("porosity_first"), v("porosity_last"));
  if (quantity.rfind("vp_elastic_exponent", 0) == 0)
    return fmt::format(
        "relaxed-tangent Vp = sqrt(M_el/ρ) exponent {:.4f}, EMT with the DEM's Z(σ), φ(σ) {:.4f}, "
        "EMT at fixed Z {:.4f}; the waves' {:.4f}; {}",
        v("vp_elastic_exponent"), v("vp_elastic_exponent_emt"),
        v("vp_elastic_exponent_emt_fixed_z"), v("vp_exponent"), coordination);
  if (quantity.rfind("vs_elastic_exponent", 0) == 0)
    return fmt::format(
        "relaxed-tangent Vs = sqrt(G_el/ρ) exponent {:.4f}, EMT with the DEM's Z(σ), φ(σ) {:.4f}; "
        "the waves' {:.4f}; {}",
        v("vs_elastic_exponent"), v("vs_elastic_exponent_emt"), v("vs_exponent"), coordination);
  if (quantity.rfind("k_elastic_exponent", 0) == 0)
    return fmt::format(
        "K_elastic exponent {:.4f}, EMT with the DEM's Z(σ), φ(σ) {:.4f}; K_dyn's {:.4f}; {}",
        v("k_elastic_exponent"), v("k_elastic_exponent_emt"), v("k_exponent"), coordination);
  if (quantity.rfind("p_modulus", 0) == 0 || quantity.rfind("s_modulus", 0) == 0)
    return fmt::format(
        "ρVp²/M_affine ≤ {:.3f} ({:.3f} from the front face), ρVs²/G_affine ≤ {:.3f}; ρVp²/M_el "
        "{:.3f} to {:.3f}, ρVs²/G_el {:.3f} to {:.3f}; over (1 − (f/f_c)²) × the relaxed: P ≥ "
        "{:.3f}, S (× the guide's (V_g/V)² ≥ {:.3f}) ≥ {:.3f}; {:.0f} P and {:.0f} S stages (ρ of "
        "the interior)",
        v("p_modulus_over_affine_max"), v("p_modulus_over_affine_front_max"),
        v("s_modulus_over_affine_max"), v("p_modulus_over_elastic_min"),
        v("p_modulus_over_elastic_max"), v("s_modulus_over_elastic_min"),
        v("s_modulus_over_elastic_max"), v("p_modulus_over_dispersed_elastic_min"),
        v("s_guide_factor_min"), v("s_modulus_over_dispersed_elastic_min"), v("p_modulus_stages"),
        v("s_modulus_stages"));
  if (quantity.rfind("vp_exponent", 0) == 0)
    return fmt::format(
        "Vp exponent: DEM {:.4f}, EMT with the DEM's Z(σ), φ(σ) {:.4f}, EMT at fixed Z {:.4f}, "
        "lab 1/4; {}",
        v("vp_exponent"), v("vp_exponent_emt"), v("vp_exponent_emt_fixed_z"), coordination);
  if (quantity.rfind("vs_exponent", 0) == 0)
    return fmt::format(
        "Vs exponent: DEM {:.4f}, EMT with the DEM's Z(σ), φ(σ) {:.4f}, EMT at fixed Z {:.4f}, "
        "lab 1/4; {}",
        v("vs_exponent"), v("vs_exponent_emt"), v("vs_exponent_emt_fixed_z"), coordination);
  if (quantity.rfind("k_exponent", 0) == 0)
    return fmt::format("K_dyn exponent: DEM {:.4f}, EMT with the DEM's Z(σ), φ(σ) {:.4f}; {}",
                       v("k_exponent"), v("k_exponent_emt"), coordination);
  // A ratio's range over the probed stages, with the centroid and the front-face travel path.
  auto ratio_range = [&](const char* label, const std::string& key, const char* front) {
    return fmt::format(
        "{} from {:.3f} to {:.3f} over {:.0f} probed stages; {:.3f} to {:.3f} with the travel "
        "path from the transmitter's front face{}",
        label, v(key + "_min"), v(key + "_max"), v("stages_probed"), v(key + "_front_min"),
        v(key + "_front_max"), front);
  };
  if (quantity.rfind("k_dynamic", 0) == 0)
    return ratio_range("K_dyn/K_affine", "k_dynamic_over_affine", " instead of its centroid");
  if (quantity.rfind("g_affine", 0) == 0)
    return ratio_range("G_affine/G_dyn", "g_affine_over_dynamic", "");
  if (quantity.rfind("coordination", 0) == 0) return coordination;
  return {};
}

CaseKind pack_scaling_case_kind() {
  CaseKind kind;
  kind.name = "pack-scaling";
  kind.summary =
      "unbonded random pack probed through hydrostatic stages: V–σ exponents vs EMT with the "
      "DEM's own Z(σ), K_dyn and G_dyn vs the affine estimate of the contact list";
  kind.quantities = {"stages_probed",
                     "dynamic_stages_rejected",
                     "vp_exponent",
                     "vs_exponent",
                     "vp_exponent_emt",
                     "vs_exponent_emt",
                     "vp_exponent_emt_fixed_z",
                     "vs_exponent_emt_fixed_z",
                     "vp_exponent_minus_emt",
                     "vs_exponent_minus_emt",
                     "vp_exponent_emt_error",
                     "vp_exponent_emt_gain",
                     "vp_exponent_above_fixed_z",
                     "k_exponent",
                     "k_exponent_emt",
                     "k_exponent_emt_error",
                     "vp_exponent_minus_lab",
                     "coordination_first",
                     "coordination_last",
                     "coordination_exponent",
                     "porosity_first",
                     "porosity_last",
                     "k_dynamic_over_affine_min",
                     "k_dynamic_over_affine_max",
                     "k_dynamic_affine_deviation",
                     "g_affine_over_dynamic_min",
                     "g_affine_over_dynamic_max",
                     "k_dynamic_over_affine_front_min",
                     "k_dynamic_over_affine_front_max",
                     "g_affine_over_dynamic_front_min",
                     "g_affine_over_dynamic_front_max",
                     "elastic_stages",
                     "vp_elastic_exponent",
                     "vs_elastic_exponent",
                     "vp_elastic_exponent_emt",
                     "vs_elastic_exponent_emt",
                     "vp_elastic_exponent_emt_fixed_z",
                     "vs_elastic_exponent_emt_fixed_z",
                     "vp_elastic_exponent_minus_emt",
                     "vs_elastic_exponent_minus_emt",
                     "vp_elastic_exponent_emt_error",
                     "vp_elastic_exponent_emt_gain",
                     "vp_elastic_exponent_above_fixed_z",
                     "vp_elastic_exponent_minus_lab",
                     "k_elastic_exponent",
                     "k_elastic_exponent_emt",
                     "k_elastic_exponent_emt_error",
                     "p_modulus_stages",
                     "s_modulus_stages",
                     "p_modulus_over_affine_max",
                     "s_modulus_over_affine_max",
                     "p_modulus_over_affine_front_max",
                     "s_modulus_over_affine_front_max",
                     "p_modulus_over_elastic_min",
                     "p_modulus_over_elastic_max",
                     "s_modulus_over_elastic_min",
                     "s_modulus_over_elastic_max",
                     "p_modulus_over_dispersed_elastic_min",
                     "s_modulus_over_dispersed_elastic_min"};
  kind.expected_seconds = 120.0;
  kind.warms_up = true;
  kind.note = pack_scaling_note;
  kind.prepare = [](const ConfigSection& c) -> CaseRun {
    const CaseSpec spec = read_case(c.section("case"), CaseUse::suite);
    if (spec.probe_every <= 0) c.fail("case", "pack-scaling needs probes (probes: {every: 1})");
    const PackTheory theory = theory_of(spec, c);
    return [spec, theory](const CaseContext& ctx) -> Measurements {
      if (ctx.warm_up) {
        suite_specimen(spec, ctx);
        return {};
      }
      run_case_in_suite(spec, ctx);
      return pack_scaling_measurements(results::StageTable::read(ctx.out_dir / "stages.csv"),
                                       theory.model, theory.grain,
                                       ctx.out_dir / "pack_scaling.csv");
    };
  };
  return kind;
}

}  // namespace grainwave::verification
