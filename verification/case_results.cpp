// The results a case writes at its end (verification/case_run_parts.hpp): stages.csv with each
// stage's static and dynamic moduli, record.csv, picks.csv, cracks.vtu, the final state and
// summary.json.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "common/atomic_file.hpp"
#include "dem/engine/crack_log.hpp"
#include "lab/genesis.hpp"
#include "lab/probe.hpp"
#include "results/results_folder.hpp"
#include "verification/case_run_parts.hpp"
#include "verification/moduli.hpp"
#include "verification/specimen_cache.hpp"

namespace grainwave::verification::case_parts {

namespace {

// The contiguous run of samples around `i` in the same segment and branch: local fits never mix
// a loading and an unloading branch.
std::pair<std::size_t, std::size_t> branch_range(const std::vector<lab::Sample>& rec,
                                                 std::size_t i) {
  std::size_t first = i, last = i + 1;
  while (first > 0 && rec[first - 1].segment == rec[i].segment &&
         rec[first - 1].branch == rec[i].branch)
    --first;
  while (last < rec.size() && rec[last].segment == rec[i].segment &&
         rec[last].branch == rec[i].branch)
    ++last;
  return {first, last};
}

double slope_or_nan(const std::vector<double>& x, const std::vector<double>& y, double x0,
                    double window, std::pair<std::size_t, std::size_t> range) {
  try {
    return local_slope(x, y, x0, window, 2, range.first, range.second).slope;
  } catch (const std::invalid_argument&) {
    return kNaN;
  }
}

// The measured series of the record: strains (the interior gauge's or the plates',
// numerics.strain_measure) and stresses per sample.
struct Series {
  std::vector<double> ex, ey, ez, ev, eh, sx, sy, sz, sm, sh;
};

const dem::Vec3& measured_strain(const lab::Sample& s, bool interior) {
  return interior ? s.gauge_strain : s.strain;
}

Series measured_series(const std::vector<lab::Sample>& rec, bool interior) {
  const std::size_t n = rec.size();
  Series s;
  for (auto* v : {&s.ex, &s.ey, &s.ez, &s.ev, &s.eh, &s.sx, &s.sy, &s.sz, &s.sm, &s.sh})
    v->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const dem::Vec3& e = measured_strain(rec[i], interior);
    s.ex[i] = e[0];
    s.ey[i] = e[1];
    s.ez[i] = e[2];
    s.ev[i] = s.ex[i] + s.ey[i] + s.ez[i];
    s.eh[i] = 0.5 * (s.ex[i] + s.ey[i]);
    s.sx[i] = rec[i].stress[0];
    s.sy[i] = rec[i].stress[1];
    s.sz[i] = rec[i].stress[2];
    s.sm[i] = rec[i].mean_stress();
    s.sh[i] = 0.5 * (s.sx[i] + s.sy[i]);
  }
  return s;
}

// The static tangent moduli at a stage, by what its segment holds: K (eq 14) under an all-round
// stress, E and ν (eqs 17, 18) with stressed sides, H and ν_u (eqs 22, 21) with fixed sides.
struct StaticModuli {
  double K = kNaN, E = kNaN, nu = kNaN, H = kNaN, nu_u = kNaN;
};

StaticModuli static_moduli(const CaseSpec& spec, const std::vector<lab::Sample>& rec,
                           const Series& s, const StageRow& row) {
  const std::size_t i = row.event.sample;
  const lab::Segment& seg = *row.event.segment_spec;
  const auto range = branch_range(rec, i);
  const double w = spec.moduli_strain_window;
  StaticModuli m;
  const bool lateral_stress = stress_axis(seg, 0) && stress_axis(seg, 1);
  const bool lateral_fixed = !stress_axis(seg, 0) && !stress_axis(seg, 1) &&
                             seg.axes[0].strain_rate == 0.0 && seg.axes[1].strain_rate == 0.0;
  if (lateral_stress && stress_axis(seg, 2)) {
    m.K = slope_or_nan(s.ev, s.sm, s.ev[i], w, range) / kGPa;  // eq (14)
  } else if (lateral_stress) {
    m.E = slope_or_nan(s.ez, s.sz, s.ez[i], w, range) / kGPa;  // eq (17)
    m.nu = -slope_or_nan(s.ez, s.eh, s.ez[i], w, range);       // eq (18)
  } else if (lateral_fixed) {
    m.H = slope_or_nan(s.ez, s.sz, s.ez[i], w, range) / kGPa;  // eq (22)
    const double sl = slope_or_nan(s.sz, s.sh, s.sz[i], spec.moduli_stress_window, range);
    m.nu_u = sl / (1.0 + sl);  // eq (21): Δσ_h / (Δσ_h + Δσ_v)
  }
  return m;
}

// The stages.csv columns every case has, in order (the probes' follow them).
std::vector<std::string> base_columns() {
  namespace c = results::columns;
  return std::vector<std::string>({c::kStage,
                                   c::kTime,
                                   c::kStep,
                                   c::kSegment,
                                   c::kSigmaX,
                                   c::kSigmaY,
                                   c::kSigmaZ,
                                   c::kSigmaMean,
                                   c::kSigmaXInternal,
                                   c::kSigmaYInternal,
                                   c::kSigmaZInternal,
                                   c::kEpsX,
                                   c::kEpsY,
                                   c::kEpsZ,
                                   c::kEpsV,
                                   c::kKStatic,
                                   c::kEStatic,
                                   c::kNuStatic,
                                   c::kHStatic,
                                   c::kNuStaticUniaxial,
                                   c::kCoordination,
                                   c::kCoordinationLoadBearing,
                                   c::kRattlers,
                                   c::kBonds,
                                   c::kCracksTensile,
                                   c::kCracksCompressive,
                                   c::kCracksShear,
                                   c::kCracksTotal,
                                   c::kPlasticIndicator,
                                   c::kUnbalancedForce,
                                   c::kKineticEnergy,
                                   c::kServoError,
                                   c::kProbeSeconds,
                                   c::kPorosity,
                                   c::kPorosityInterior,
                                   c::kCoordinationInterior,
                                   c::kKAffine,
                                   c::kGAffine,
                                   c::kEpsXPlates,
                                   c::kEpsYPlates,
                                   c::kEpsZPlates,
                                   c::kEpsXInterior,
                                   c::kEpsYInterior,
                                   c::kEpsZInterior});
}

// A stage's values of base_columns().
std::vector<double> base_values(const StageRow& row, const std::vector<lab::Sample>& rec,
                                const Series& s, const StaticModuli& m) {
  const std::size_t i = row.event.sample;
  return {double(row.event.stage),
          rec[i].time,
          double(rec[i].step),
          double(row.event.segment),
          s.sx[i] / kMPa,
          s.sy[i] / kMPa,
          s.sz[i] / kMPa,
          s.sm[i] / kMPa,
          row.internal_normal[0] / kMPa,
          row.internal_normal[1] / kMPa,
          row.internal_normal[2] / kMPa,
          s.ex[i],
          s.ey[i],
          s.ez[i],
          s.ev[i],
          m.K,
          m.E,
          m.nu,
          m.H,
          m.nu_u,
          row.coordination,
          row.load_bearing,
          row.rattlers,
          row.bonds,
          double(row.cracks.tensile),
          double(row.cracks.compressive),
          double(row.cracks.shear),
          double(row.cracks.total()),
          row.plastic,
          row.unbalanced,
          row.kinetic,
          row.event.servo_error,
          row.probed ? row.probe_seconds : kNaN,
          row.porosity,
          row.interior_porosity,
          row.interior_coordination,
          row.affine_bulk / kGPa,
          row.affine_shear / kGPa,
          rec[i].strain[0],
          rec[i].strain[1],
          rec[i].strain[2],
          rec[i].gauge_strain[0],
          rec[i].gauge_strain[1],
          rec[i].gauge_strain[2]};
}

// stages.csv: a row per stage, the base columns and then every probe column in first-seen
// order (named by the measurement: per picker, per axis).
results::StageTable stage_table(const CaseEnd& e, const Series& s) {
  const CaseSpec& spec = e.spec;
  const auto& rec = e.path.record();
  const std::vector<std::string> base = base_columns();
  std::vector<std::vector<double>> base_rows;
  std::vector<std::vector<std::pair<std::string, double>>> dynamic_rows;
  std::vector<std::string> dynamic_columns;
  const int primary = spec.probe_every > 0 ? primary_axis(spec.probe.probe.axes) : 2;
  for (const StageRow& row : e.run.rows) {
    const StaticModuli m = static_moduli(spec, rec, s, row);
    base_rows.push_back(base_values(row, rec, s, m));
    std::vector<std::pair<std::string, double>> dyn;
    if (row.probed) {
      DynamicMeasurement moduli;
      moduli.moduli = row.moduli;
      dyn = dynamic_stage_values(
          moduli, primary, spec.reference_picker,
          std::isfinite(m.K) ? std::optional<double>(m.K * kGPa) : std::nullopt);
      dyn.insert(dyn.end(), row.probe_cells.begin(), row.probe_cells.end());
      for (const auto& [name, value] : dyn)
        if (std::find(dynamic_columns.begin(), dynamic_columns.end(), name) ==
            dynamic_columns.end())
          dynamic_columns.push_back(name);
    }
    dynamic_rows.push_back(std::move(dyn));
  }
  std::vector<std::string> all_columns = base;
  all_columns.insert(all_columns.end(), dynamic_columns.begin(), dynamic_columns.end());
  results::StageTable table(all_columns);
  for (std::size_t r = 0; r < base_rows.size(); ++r) {
    std::vector<double> values = base_rows[r];
    values.resize(all_columns.size(), kNaN);
    for (const auto& [name, value] : dynamic_rows[r]) {
      const auto at = std::find(dynamic_columns.begin(), dynamic_columns.end(), name);
      values[base.size() + (at - dynamic_columns.begin())] = value;
    }
    table.add_row(values);
  }
  return table;
}

// record.csv: every sample of the path.
results::StageTable record_table(const std::vector<lab::Sample>& rec, const Series& s) {
  namespace c = results::columns;
  const std::size_t n = rec.size();
  results::StageTable record({c::kTime, c::kStep, c::kSegment, c::kSigmaX, c::kSigmaY, c::kSigmaZ,
                              c::kEpsX, c::kEpsY, c::kEpsZ, "branch", c::kEpsXPlates,
                              c::kEpsYPlates, c::kEpsZPlates, c::kEpsXInterior, c::kEpsYInterior,
                              c::kEpsZInterior});
  for (std::size_t i = 0; i < n; ++i)
    record.add_row({rec[i].time, double(rec[i].step), double(rec[i].segment), s.sx[i] / kMPa,
                    s.sy[i] / kMPa, s.sz[i] / kMPa, s.ex[i], s.ey[i], s.ez[i],
                    double(rec[i].branch), rec[i].strain[0], rec[i].strain[1], rec[i].strain[2],
                    rec[i].gauge_strain[0], rec[i].gauge_strain[1], rec[i].gauge_strain[2]});
  return record;
}

// summary.json's segments: steps, rates, the end state and, for a deviatoric segment, its peak
// and (triaxial) E_50 and ν_50.
nlohmann::json segment_summaries(const CaseEnd& e, const Series& s, double mean_diameter,
                                 double effective_density) {
  const CaseSpec& spec = e.spec;
  const lab::StressPath& path = e.path;
  const auto& rec = path.record();
  const double w = spec.moduli_strain_window;
  nlohmann::json segments = nlohmann::json::array();
  for (std::size_t k = 0; k < path.summaries().size(); ++k) {
    const lab::SegmentSummary& su = path.summaries()[k];
    const lab::Segment& seg = spec.segments[k];
    const lab::Sample& a = rec[su.first_sample];
    const lab::Sample& b = rec[su.last_sample];
    double rate = 0.0;
    if (b.time > a.time)
      for (int ax = 0; ax < 3; ++ax)
        rate = std::max(rate, std::abs(b.strain[ax] - a.strain[ax]) / (b.time - a.time));
    nlohmann::json j = {
        {"name", su.name},
        {"steps", su.steps},
        {"wall_seconds", su.wall_seconds},
        {"strain_rate_per_s", rate},
        {"inertial_number",
         lab::inertial_number(rate, mean_diameter, effective_density, b.mean_stress())},
        {"max_servo_error", su.max_servo_error},
        {"end_stress_MPa", {b.stress[0] / kMPa, b.stress[1] / kMPa, b.stress[2] / kMPa}},
        {"end_strain",
         {measured_strain(b, e.interior)[0], measured_strain(b, e.interior)[1],
          measured_strain(b, e.interior)[2]}}};
    if (!stress_axis(seg, seg.drive_axis)) {
      j["peak_differential_stress_MPa"] = su.peak_differential_stress / kMPa;
      // A maximum on the segment's last sample is no peak: the curve was still rising.
      j["peak_reached"] = su.peak_sample < su.last_sample;
      j["peak_axial_stress_MPa"] = rec[su.peak_sample].stress[seg.drive_axis] / kMPa;
      j["peak_axial_strain"] = measured_strain(rec[su.peak_sample], e.interior)[seg.drive_axis] -
                               measured_strain(a, e.interior)[seg.drive_axis];
      if (stress_axis(seg, 0) && stress_axis(seg, 1) && seg.drive_axis == 2 && seg.cycles.empty()) {
        const std::size_t f = su.first_sample, l = su.last_sample + 1;
        std::vector<double> z(s.ez.begin() + f, s.ez.begin() + l),
            h(s.eh.begin() + f, s.eh.begin() + l), stress_z(s.sz.begin() + f, s.sz.begin() + l);
        try {
          const TriaxialSummary t = summarize_triaxial(z, h, stress_z, seg.axes[0].stress, w);
          j["E50_GPa"] = t.e50 / kGPa;
          j["nu50"] = t.nu50;
          j["eps_z50"] = t.eps_z50 - measured_strain(a, e.interior)[2];
        } catch (const std::exception& error) {
          j["E50_error"] = error.what();
        }
      }
    }
    segments.push_back(j);
  }
  return segments;
}

nlohmann::json case_summary(const CaseEnd& e, const Series& s) {
  namespace fs = std::filesystem;
  const CaseSpec& spec = e.spec;
  const RunOptions& options = e.options;
  const lab::Specimen& specimen = e.specimen;
  dem::Simulation& sim = e.sim;
  const lab::StressPath& path = e.path;
  const RunnerState& run = e.run;
  const auto& rec = path.record();
  const std::vector<StageRow>& rows = run.rows;
  const bool checkpoints = !options.config_key.empty();
  const fs::path checkpoint = checkpoint_file(options.out);
  const double w = spec.moduli_strain_window;
  const int bonds = e.bonds;
  const bool interior = e.interior;
  const double gauge_margin = e.gauge_margin;
  double mass = 0.0;
  for (std::size_t id = 0; id < sim.size(); ++id) mass += sim.mass(static_cast<int>(id));
  const double effective_density = mass / solid_volume(specimen.radius);
  const double mean_diameter = lab::mean_diameter(sim);
  const nlohmann::json segments = segment_summaries(e, s, mean_diameter, effective_density);
  const lab::GenesisStats& st = specimen.stats;
  nlohmann::json summary = {
      {"schema_version", results::kResultsSchemaVersion},
      {"case", spec.name},
      {"case_file", spec.file},
      {"path", spec.path_type},
      {"threads", options.threads},
      {"specimen",
       {{"source", spec.source == CaseSpec::Source::generate ? "generate" : "import"},
        {"hash", specimen_cache_entry("", spec.specimen_hash).string()},
        {"from_cache", run.specimen_from_cache},
        {"count", specimen.radius.size()},
        {"density_kg_m3", specimen.density},
        {"platens", specimen.platens == lab::PlatenPlacement::box ? "box" : "touching"},
        {"porosity", st.porosity},
        {"coordination", st.coordination},
        {"mechanical_coordination", st.mechanical_coordination},
        {"floaters", st.floaters},
        {"floaters_before_reduction", st.floaters_before_reduction},
        {"locked_in_stress_MPa", st.locked_in_stress / kMPa},
        {"packing_friction", st.friction_used},
        {"genesis_steps", st.steps},
        {"size_mm", {st.size[0] * 1e3, st.size[1] * 1e3, st.size[2] * 1e3}},
        {"bonds", bonds},
        {"genesis_or_load_seconds", run.genesis_seconds}}},
      {"numerics",
       {{"local_damping", spec.local_damping},
        {"density_scaling", spec.density_scaling},
        {"timestep_s", sim.timestep()},
        {"effective_density_kg_m3", effective_density},
        {"moduli_strain_half_window", w},
        {"moduli_stress_half_window_MPa", spec.moduli_stress_window / kMPa},
        {"strain_measure", interior ? "interior" : "plates"},
        {"gauge_margin_mm", gauge_margin * 1e3},
        {"gauge_elements", path.gauge().size()}}},
      {"segments", segments},
      {"bonds_at_end", lab::count_bonds(sim).bonded},
      {"cracks_total", sim.crack_log().size()},
      {"cracks_by_mode",
       {{"tensile", sim.crack_log().counts().tensile},
        {"compressive", sim.crack_log().counts().compressive},
        {"shear", sim.crack_log().counts().shear}}},
      {"probes",
       {{"count", run.probes},
        {"wall_seconds_total", run.probe_seconds},
        {"wall_seconds_mean", run.probes > 0 ? run.probe_seconds / run.probes : 0.0},
        {"reference_picker", std::string(signal::method_name(spec.reference_picker))}}},
      {"strain_slices", run.slice_files},
      {"paraview",
       {{"every_stages", spec.paraview_every},
        {"stages", paraview_stages(rows, rec, spec.paraview_every).size()}}},
      {"checkpoints",
       {{"count", run.checkpoints},
        {"bytes_last", checkpoints && fs::exists(checkpoint) ? fs::file_size(checkpoint) : 0},
        {"wall_seconds_total", run.checkpoint_seconds}}},
      {"steps", sim.step_count()},
      // The engine's full state at the end (Simulation::state_hash): equal for reruns, for any
      // thread count and for a resumed run.
      {"final_state_hash", fmt::format("{:016x}", sim.state_hash())},
      {"path_seconds", e.path_wall_seconds},
      {"total_seconds", e.total_seconds()}};
  return summary;
}

}  // namespace

nlohmann::json write_case_results(const CaseEnd& e) {
  namespace fs = std::filesystem;
  namespace c = results::columns;
  const CaseSpec& spec = e.spec;
  const RunOptions& options = e.options;
  dem::Simulation& sim = e.sim;
  const RunnerState& run = e.run;
  const std::vector<StageRow>& rows = run.rows;
  const auto& rec = e.path.record();
  const Series s = measured_series(rec, e.interior);
  const results::StageTable table = stage_table(e, s);
  const results::StageTable record = record_table(rec, s);
  nlohmann::json summary = case_summary(e, s);
  if (e.failure) summary["failure"] = e.failure->what();
  std::filesystem::create_directories(options.out);
  table.write(options.out / "stages.csv");
  write_picks(rows, options.out / c::kPicksFile);
  record.write(options.out / "record.csv");
  dem::write_cracks_vtu(sim.crack_log(), (options.out / "cracks.vtu").string());
  // The end state, for `grainwave export` and for inspection (dem/engine/snapshot.cpp).
  sim.save_snapshot(options.out / kFinalStateFile);
  // Every output with its size and checksum (summary.json itself aside).
  std::vector<std::pair<std::string, std::uint64_t>> outputs = run.outputs;
  for (const char* name : kEndFiles) outputs.emplace_back(name, file_checksum(options.out / name));
  // The series again: a resumed case whose last stage came before the interruption.
  if (spec.paraview_every > 0)
    for (const std::string& name :
         write_paraview_series(options.out, paraview_stages(rows, rec, spec.paraview_every)))
      outputs.emplace_back(name, file_checksum(options.out / name));
  nlohmann::json listed = nlohmann::json::array();
  for (const auto& [name, sum] : outputs)
    listed.push_back({{"file", name},
                      {"bytes", fs::file_size(options.out / name)},
                      {"fnv1a", fmt::format("{:016x}", sum)}});
  summary["outputs"] = listed;
  common::write_file_atomically(options.out / "summary.json", summary.dump(2) + "\n");
  return summary;
}

}  // namespace grainwave::verification::case_parts
