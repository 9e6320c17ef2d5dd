// A probe's stages.csv and picks.csv cells (verification/case_run_parts.hpp).
#include <fmt/core.h>

#include <cmath>
#include <numbers>

#include "common/atomic_file.hpp"
#include "verification/case_run_parts.hpp"

namespace grainwave::verification::case_parts {

namespace {

// Per pulse of the probed axes, from the reference picker: the S velocity of each polarization
// (blank when inadmissible) and every pulse's verdict, 1 admissible / 0 not. A P pulse is named
// by its axis ("Vp_z"), an S pulse by its axis and polarization ("Vs_zx").
void pulse_cells(const DynamicMeasurement& m, signal::Method reference,
                 std::vector<std::pair<std::string, double>>& cells) {
  for (const PulseMeasurement& pm : m.pulses) {
    const signal::Verdict* v = pm.verdict(reference);
    const bool admissible = v != nullptr && v->admissible();
    const lab::PulseDirection& d = pm.direction;
    std::string axes = kAxisNames[d.axis];
    const char* velocity = results::columns::kVp;
    if (!d.is_p()) {
      axes += kAxisNames[d.polarization];
      velocity = results::columns::kVs;
      cells.emplace_back(results::columns::velocity_along(velocity, axes),
                         admissible ? v->velocity : kNaN);
    }
    cells.emplace_back(results::columns::pulse_admissible(velocity, axes), admissible ? 1.0 : 0.0);
  }
}

}  // namespace

std::vector<PickRecord> pick_records(const DynamicMeasurement& m) {
  std::vector<PickRecord> out;
  for (const PulseMeasurement& pm : m.pulses)
    for (const signal::Verdict& v : pm.verdicts)
      out.push_back({pm.direction.axis, pm.direction.polarization,
                     static_cast<std::int32_t>(v.method), v.velocity, v.travel_time, v.quality,
                     v.reasons});
  return out;
}

// DIR/picks.csv: one row per stage, pulse and picker, with the verdict and its reasons (the
// results report knows the file by this header).
void write_picks(const std::vector<StageRow>& rows, const std::filesystem::path& file) {
  auto number = [](double v) { return std::isfinite(v) ? fmt::format("{:.17g}", v) : ""; };
  std::string s = results::columns::kPicksHeader;
  s += '\n';
  for (const StageRow& row : rows)
    for (const PickRecord& p : row.picks) {
      const lab::PulseDirection d{p.axis, p.polarization};
      s += fmt::format("{},{}_{}{},{},{},{},{},{},{}\n", row.event.stage, d.is_p() ? "P" : "S",
                       kAxisNames[d.axis], kAxisNames[d.polarization],
                       signal::method_name(static_cast<signal::Method>(p.method)),
                       number(p.velocity), number(p.travel_time), number(p.quality),
                       p.reasons == 0 ? 1 : 0, signal::reason_text(p.reasons));
    }
  common::write_file_atomically(file, s);
}

// A probe's stages.csv cells that do not depend on K_static, in column order after
// dynamic_stage_values(): the other probed axes' Vp and Vs, the pulses' verdicts, and the probe
// diagnostics. Every velocity is an admissible one (NaN otherwise); picks.csv has them all.
std::vector<std::pair<std::string, double>> probe_cells(const DynamicMeasurement& m,
                                                        const CaseSpec& spec) {
  namespace c = results::columns;
  std::vector<std::pair<std::string, double>> cells;
  const int primary = primary_axis(spec.probe.probe.axes);
  // The other probed axes: their Vp and Vs from the reference picker (anisotropy).
  for (int a : spec.probe.probe.axes) {
    if (a == primary) continue;
    if (const AxisModuli* am = m.find(a, spec.reference_picker)) {
      cells.emplace_back(c::velocity_along(c::kVp, kAxisNames[a]), am->vp);
      cells.emplace_back(c::velocity_along(c::kVs, kAxisNames[a]), am->vs);
    }
  }
  pulse_cells(m, spec.reference_picker, cells);
  // Probe diagnostics: the residual motion the pulse competes with, and how well the held
  // stage settled (near failure cracking keeps the specimen moving).
  cells.emplace_back(c::kProbeBackgroundVelocity, m.probe.background_velocity);
  cells.emplace_back(c::kProbeSettleForceRatio, m.probe.settle_force_ratio);
  // The travel distance of the primary axis (centroid planes, what the velocities use) and
  // from the transmitter's front face (lab/probe.hpp: a thick driven slab radiates from it).
  for (const lab::ProbeTrace& t : m.probe.traces)
    if (t.direction.axis == primary && t.direction.is_p()) {
      cells.emplace_back(c::kProbeDistance, t.distance);
      cells.emplace_back(c::kProbeFrontDistance, t.front_distance);
      cells.emplace_back(c::kProbeCentroidDistance, t.centroid_distance);
      break;
    }
  // The S waves' guide widths: the wall spacing along each polarization (lab/probe.hpp).
  for (int a = 0; a < 3; ++a)
    if (a != primary) cells.emplace_back(c::probe_box(kAxisNames[a]), m.probe.box_size[a]);
  int subtracted = 0;
  for (const lab::ProbeTrace& t : m.probe.traces) subtracted += t.background_subtracted;
  cells.emplace_back(c::kProbeBackgroundSubtracted, subtracted);
  for (const PulseMeasurement& pm : m.pulses)
    cells.emplace_back(c::wave_strain(pm.name()), pm.wave_strain);
  return cells;
}

// The probes' regime: f / f_c of the P and S pulses of the primary axis, with f_c = V / (π s) the
// cut-off of a chain of grain layers s = d̄/√2 apart (the [100] (100)-plane spacing of an FCC
// packing of diameter d̄, whose exact dispersion the lattice suite's probe-regime case checks).
std::vector<std::pair<std::string, double>> probe_regime_cells(const DynamicMeasurement& m,
                                                               const CaseSpec& spec,
                                                               double mean_diameter) {
  const AxisModuli* am = m.find(primary_axis(spec.probe.probe.axes), spec.reference_picker);
  if (am == nullptr) return {};
  const double s = mean_diameter / std::sqrt(2.0), pi = std::numbers::pi;
  return {{results::columns::kProbeFOverFcP, spec.probe.probe.p_frequency * pi * s / am->vp},
          {results::columns::kProbeFOverFcS, spec.probe.probe.s_frequency * pi * s / am->vs},
          {results::columns::kProbeFrequencyP, spec.probe.probe.p_frequency},
          {results::columns::kProbeFrequencyS, spec.probe.probe.s_frequency}};
}

// The relaxed elastic stiffness's stages.csv cells (lab/elastic_stiffness.hpp): the moduli along
// the primary axis, the diagonal and the normal block of C, and the cost.
std::vector<std::pair<std::string, double>> elastic_cells(const lab::ElasticStiffness& c,
                                                          int primary, double seconds) {
  namespace col = results::columns;
  const lab::ElasticModuli m = c.along(primary);
  std::vector<std::pair<std::string, double>> cells{{col::kMElastic, m.p_wave / kGPa},
                                                    {col::kKElastic, m.bulk / kGPa},
                                                    {col::kGElastic, m.shear / kGPa},
                                                    {col::kEElastic, m.young / kGPa},
                                                    {col::kNuElastic, m.poisson}};
  for (auto [i, j] : col::kStiffnessComponents)
    cells.emplace_back(col::stiffness_component(i, j), c.stiffness(i, j) / kGPa);
  cells.emplace_back(col::kElasticAsymmetry, c.asymmetry);
  cells.emplace_back(col::kElasticForceRatio, c.force_ratio);
  cells.emplace_back(col::kElasticRelaxSteps, c.relax_steps);
  cells.emplace_back(col::kElasticSeconds, seconds);
  return cells;
}

}  // namespace grainwave::verification::case_parts
