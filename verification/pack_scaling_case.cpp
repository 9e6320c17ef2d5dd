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
#include "verification/case_file.hpp"
#include "verification/case_kinds.hpp"
#include "verification/case_runner.hpp"
#include "verification/lattice_case_support.hpp"
#include "verification/pack_scaling_case.hpp"
#include "verification/results.hpp"
#include "verification/stage_columns.hpp"
#include "verification/stress_path_case.hpp"

namespace grainwave::verification {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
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

}  // namespace

Measurements pack_scaling_measurements(const StageTable& t, const analytic::EmtModel& model,
                                       const analytic::GrainProperties& grain,
                                       const std::filesystem::path& csv) {
  namespace c = columns;
  // Z and φ of the interior (two diameters from every wall), where the probe's wave runs and
  // the affine sums are taken; the box averages are in stages.csv beside them.
  const auto sm = t.column(c::kSigmaMean), z = t.column(c::kCoordinationInterior),
             phi = t.column(c::kPorosityInterior), k_aff = t.column(c::kKAffine),
             g_aff = t.column(c::kGAffine);
  auto optional = [&](const char* name) {
    return t.has_column(name) ? t.column(name) : std::vector<double>(t.rows(), kNaN);
  };
  const auto vp = optional(c::kVp), vs = optional(c::kVs), k_dyn = optional(c::kKDynamic),
             g_dyn = optional(c::kGDynamic), nu_dyn = optional(c::kNuDynamic),
             distance = optional("probe_distance_m"),
             front_distance = optional("probe_front_distance_m");
  std::vector<double> s, zs, ps, dvp, dvs, evp, evs, fvp, fvs, kd, ek, kr, gr, kr_front, gr_front;
  std::vector<std::size_t> rows;
  int rejected = 0;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (!(std::isfinite(vp[i]) && std::isfinite(vs[i]) && sm[i] > 0.0)) continue;
    if (!admissible_dynamic(nu_dyn[i])) {  // a failed pick (Vs > Vp/√2): no elastic wave
      ++rejected;
      continue;
    }
    rows.push_back(i);
    const double pressure = sm[i] * 1e6;
    const analytic::EffectiveModuli e = analytic::effective_moduli(
        model, grain, {phi[i], analytic::Coordination::constant(z[i])}, pressure);
    s.push_back(pressure);
    zs.push_back(z[i]);
    ps.push_back(phi[i]);
    dvp.push_back(vp[i]);
    dvs.push_back(vs[i]);
    evp.push_back(e.vp);
    evs.push_back(e.vs);
    kd.push_back(k_dyn[i]);
    ek.push_back(e.bulk_modulus);
    kr.push_back(k_dyn[i] / k_aff[i]);
    gr.push_back(g_aff[i] / g_dyn[i]);
    // The same with the path from the transmitter's front face: every velocity × front/centroid.
    const double shorter = std::pow(front_distance[i] / distance[i], 2);
    kr_front.push_back(kr.back() * shorter);
    gr_front.push_back(gr.back() / shorter);
  }
  // The textbook EMT: Z and φ held at the first probed stage's.
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double pressure = s[k];
    const analytic::EffectiveModuli e = analytic::effective_moduli(
        model, grain, {ps.front(), analytic::Coordination::constant(zs.front())}, pressure);
    fvp.push_back(e.vp);
    fvs.push_back(e.vs);
  }
  Measurements m;
  const double n_vp = log_log_slope(s, dvp), n_vs = log_log_slope(s, dvs);
  const double e_vp = log_log_slope(s, evp), e_vs = log_log_slope(s, evs);
  m["stages_probed"] = double(s.size());
  m["dynamic_stages_rejected"] = rejected;
  m["vp_exponent"] = n_vp;
  m["vs_exponent"] = n_vs;
  m["vp_exponent_emt"] = e_vp;
  m["vs_exponent_emt"] = e_vs;
  m["vp_exponent_emt_fixed_z"] = log_log_slope(s, fvp);
  m["vs_exponent_emt_fixed_z"] = log_log_slope(s, fvs);
  const double fixed_vp = m["vp_exponent_emt_fixed_z"];
  // > 0: the EMT with the DEM's Z(σ) is nearer the DEM than the fixed-Z EMT.
  m["vp_exponent_emt_gain"] = std::abs(n_vp - fixed_vp) - std::abs(n_vp - e_vp);
  m["vp_exponent_above_fixed_z"] = n_vp - fixed_vp;
  m["k_exponent"] = log_log_slope(s, kd);
  m["k_exponent_emt"] = log_log_slope(s, ek);
  m["k_exponent_emt_error"] = std::abs(m["k_exponent"] - m["k_exponent_emt"]);
  m["vp_exponent_minus_emt"] = n_vp - e_vp;
  m["vs_exponent_minus_emt"] = n_vs - e_vs;
  m["vp_exponent_emt_error"] = std::abs(n_vp - e_vp);
  m["vp_exponent_minus_lab"] = n_vp - kLabExponent;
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

  // The table behind the log V – log σ figure (with the fitted lines through the centroids).
  StageTable out({c::kSigmaMean,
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
                     "g_affine_over_dynamic_front_max"};
  kind.expected_seconds = 120.0;
  kind.warms_up = true;
  kind.note = pack_scaling_note;
  kind.prepare = [](const ConfigSection& c) -> CaseRun {
    const CaseSpec spec = read_case(c.section("case"));
    if (spec.probe_every <= 0) c.fail("case", "pack-scaling needs probes (probes: {every: 1})");
    const PackTheory theory = theory_of(spec, c);
    return [spec, theory](const CaseContext& ctx) -> Measurements {
      if (ctx.warm_up) {
        suite_specimen(spec, ctx);
        return {};
      }
      run_case_in_suite(spec, ctx);
      return pack_scaling_measurements(StageTable::read(ctx.out_dir / "stages.csv"), theory.model,
                                       theory.grain, ctx.out_dir / "pack_scaling.csv");
    };
  };
  return kind;
}

}  // namespace grainwave::verification
