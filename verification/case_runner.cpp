#include "verification/case_runner.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>

#include "dem/probe.hpp"
#include "dem/strain_field.hpp"
#include "verification/affine_contacts.hpp"
#include "verification/atomic_file.hpp"
#include "verification/moduli.hpp"
#include "verification/results.hpp"
#include "verification/specimen_cache.hpp"
#include "verification/stage_columns.hpp"

namespace grainwave::verification {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMPa = 1e6, kGPa = 1e9;

// Columns of this runner beyond stage_columns.hpp.
constexpr const char* kSegment = "segment";
constexpr const char* kCracksTotal = "cracks_total";
constexpr const char* kBonds = "bonds";
constexpr const char* kServoError = "servo_error";
constexpr const char* kLoadBearingCoordination = "coordination_load_bearing";
constexpr const char* kProbeSeconds = "probe_wall_seconds";
constexpr const char* kAxisNames[] = {"x", "y", "z"};
// The interior columns (porosity, coordination, affine moduli) leave out this many mean element
// diameters next to every wall, where the packing is layered (verification/affine_contacts.hpp).
constexpr double kInteriorMarginDiameters = 2.0;

struct StageRow {
  dem::StageEvent event;
  Eigen::Matrix3d internal;
  double coordination, load_bearing, rattlers, bonds, plastic, unbalanced, kinetic;
  double porosity;
  InteriorPacking interior;
  dem::CrackCounts cracks;
  std::unique_ptr<DynamicMeasurement> dynamic;  // traces dropped once written
  double probe_seconds = 0.0;
};

// The axis whose Vp, Vs and moduli fill the main dynamic columns: z (the paper's) if probed.
int primary_axis(const std::vector<int>& axes) {
  return std::find(axes.begin(), axes.end(), 2) != axes.end() ? 2 : axes.front();
}

dem::Specimen import_specimen(const CaseSpec& spec) {
  const SphereSet set = read_sphere_file(spec.import_file, spec.import_box);
  dem::Specimen s;
  s.density = spec.import_density;
  for (std::size_t i = 0; i < set.size(); ++i) {
    s.position.emplace_back(set.x[i], set.y[i], set.z[i]);
    s.radius.push_back(set.r[i]);
  }
  for (int a = 0; a < 3; ++a) {
    s.box.lo[a] = set.box.lo[a];
    s.box.hi[a] = set.box.hi[a];
  }
  s.stats.porosity = dem::porosity(s.radius, s.box);
  s.stats.size = s.box.hi - s.box.lo;
  return s;
}

// The contiguous run of samples around `i` in the same segment and branch: local fits never mix
// a loading and an unloading branch.
std::pair<std::size_t, std::size_t> branch_range(const std::vector<dem::Sample>& rec,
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

bool stress_axis(const dem::Segment& s, int a) {
  return s.axes[a].mode == dem::AxisMode::stress;
}

// The specimen with the case's laws, bonded (make_bonded_simulation) or, with specimen.bonds
// false, as an unbonded pack: the same walls and skin, the pairs left in the law's unbonded
// state (a Li–Fjær pack with p_a = p_b = 0 is the paper's power-2 law, eq 1).
dem::Simulation make_case_simulation(const dem::Specimen& specimen, const CaseSpec& spec,
                                     double r_min, int* bonds) {
  if (spec.bond_pairs)
    return dem::make_bonded_simulation(specimen, spec.pair_law, spec.wall_law,
                                       spec.bond_gap_tolerance * r_min, bonds);
  // Hertz–Mindlin has no bond() hook: placed with it, nothing is bonded.
  const dem::Simulation placed = dem::make_bonded_simulation(
      specimen, dem::LawChoice<dem::HertzMindlinLaw>{}, spec.wall_law, 0.0, bonds);
  dem::Model model = placed.model();
  model.pair_law = spec.pair_law;
  return dem::Simulation(std::move(model), specimen.position);
}

}  // namespace

nlohmann::json run_case(const CaseSpec& spec, const RunOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  auto log = [&](const std::string& m) {
    if (options.log) options.log(m);
  };

  // --- specimen ------------------------------------------------------------------------------
  dem::Specimen specimen;
  bool generated = false;
  if (spec.source == CaseSpec::Source::generate) {
    dem::GenesisParams g = spec.genesis;
    g.threads = options.threads;
    g.progress = log;
    specimen = cached_specimen(options.cache, spec.specimen_hash, spec.specimen_description, g,
                               &generated);
    log(generated ? "specimen generated and cached" : "specimen from the cache");
  } else {
    specimen = import_specimen(spec);
  }
  const double genesis_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  double r_min = std::numeric_limits<double>::infinity(), r_sum = 0.0, solid = 0.0;
  for (double r : specimen.radius) {
    r_min = std::min(r_min, r);
    r_sum += r;
    solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  int bonds = 0;
  dem::Simulation sim = make_case_simulation(specimen, spec, r_min, &bonds);
  sim.set_threads(options.threads);
  sim.controls().local_damping = spec.local_damping;
  sim.controls().track_energy = false;
  sim.controls().density_scaling = spec.density_scaling;
  sim.controls().scaled_timestep = spec.density_scaling ? spec.scaled_timestep : 0.0;
  log("bonded " + std::to_string(bonds) + " pairs; running the path");

  // --- path ----------------------------------------------------------------------------------
  std::vector<StageRow> rows;
  double probe_seconds = 0.0;
  int probes = 0;
  std::filesystem::create_directories(options.out);
  // Fig 16: the local volumetric strain of each segment in the mid ZOX slice, relative to the
  // segment's start (reference positions and box taken there).
  std::vector<dem::Vec3> slice_reference = dem::positions_by_id(sim);
  dem::Box slice_box = sim.wall_box();
  const double slice_radius = spec.strain_slice_radius_diameters * dem::mean_diameter(sim);
  std::vector<std::string> slice_files;
  dem::StressPath path(spec.segments, spec.stages, spec.path_controls);
  const auto path_started = std::chrono::steady_clock::now();
  path.run(sim, [&](dem::Simulation& s, const dem::StageEvent& ev) {
    StageRow row;
    row.event = ev;
    row.internal = s.love_weber_stress();
    row.coordination = dem::contact_coordination(s);
    const dem::Coordination z = s.coordination(2);
    row.load_bearing = z.mean;
    row.rattlers = z.rattlers;
    row.bonds = dem::count_bonds(s).bonded;
    row.plastic = dem::plastic_deformation_indicator(s);
    row.unbalanced = s.unbalanced_force_ratio();
    row.kinetic = s.kinetic_energy();
    row.cracks = s.crack_log().counts();
    const dem::Box box = s.wall_box();
    const double box_volume = (box.hi - box.lo).prod();
    row.porosity = 1.0 - solid / box_volume;
    // A specimen too small for the margin (a few diameters wide) has no interior: NaN columns.
    const double margin = kInteriorMarginDiameters * dem::mean_diameter(s);
    if ((box.hi - box.lo).minCoeff() > 2.0 * margin) {
      row.interior = measure_interior(s, margin);
    } else {
      row.interior.porosity = row.interior.coordination = kNaN;
      row.interior.affine.bulk_modulus = row.interior.affine.shear_modulus = kNaN;
    }
    if (spec.probe_every > 0 && ev.segment >= spec.probe_from_segment &&
        (ev.stage % spec.probe_every == 0 || ev.segment_end)) {
      const auto probe_started = std::chrono::steady_clock::now();
      DynamicMeasurement m = measure_dynamic(s, spec.probe);
      row.probe_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - probe_started).count();
      probe_seconds += row.probe_seconds;
      ++probes;
      std::size_t record_steps = 0;
      for (const dem::ProbeTrace& t : m.probe.traces) record_steps += t.receiver.size();
      log(
          fmt::format("stage {}: probe {:.2f} s (settle {} steps, {} pulses, {} record steps, "
                      "dt {:.3g} s)",
                      ev.stage, row.probe_seconds, m.probe.settle_steps, m.probe.traces.size(),
                      record_steps, m.probe.timestep));
      if (spec.write_probe_traces)
        write_traces(m.probe, options.out, fmt::format("stage{:03d}", ev.stage));
      for (dem::ProbeTrace& t : m.probe.traces) {
        t.source = {};
        t.receiver = {};
        t.receiver_cross_a = {};
        t.receiver_cross_b = {};
        t.receiver_background = {};
      }
      row.dynamic = std::make_unique<DynamicMeasurement>(std::move(m));
    }
    if (ev.segment_end && spec.strain_slice_nx > 0) {
      const dem::StrainSlice slice = dem::local_strain_slice(
          slice_reference, s,
          dem::zox_mid_slice(slice_box, spec.strain_slice_nx, spec.strain_slice_nz, slice_radius));
      const std::string stem = fmt::format("strain_slice_{}_{}", ev.segment, ev.segment_spec->name);
      dem::write_strain_slice_vtu(slice, options.out / (stem + ".vtu"));
      dem::write_strain_slice_csv(slice, options.out / (stem + ".csv"));
      slice_files.push_back(stem + ".csv");
      slice_reference = dem::positions_by_id(s);
      slice_box = s.wall_box();
    }
    rows.push_back(std::move(row));
    log("stage " + std::to_string(ev.stage) + " (" + ev.segment_spec->name + ")");
  });
  const double path_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - path_started).count();

  // --- moduli --------------------------------------------------------------------------------
  const auto& rec = path.record();
  const std::size_t n = rec.size();
  std::vector<double> ex(n), ey(n), ez(n), ev(n), eh(n), sx(n), sy(n), sz(n), sm(n), sh(n);
  for (std::size_t i = 0; i < n; ++i) {
    ex[i] = rec[i].strain[0];
    ey[i] = rec[i].strain[1];
    ez[i] = rec[i].strain[2];
    ev[i] = rec[i].volumetric_strain();
    eh[i] = 0.5 * (ex[i] + ey[i]);
    sx[i] = rec[i].stress[0];
    sy[i] = rec[i].stress[1];
    sz[i] = rec[i].stress[2];
    sm[i] = rec[i].mean_stress();
    sh[i] = 0.5 * (sx[i] + sy[i]);
  }
  namespace c = columns;
  std::vector<std::string> base_columns({c::kStage,
                                         c::kTime,
                                         c::kStep,
                                         kSegment,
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
                                         kLoadBearingCoordination,
                                         c::kRattlers,
                                         kBonds,
                                         c::kCracksTensile,
                                         c::kCracksCompressive,
                                         c::kCracksShear,
                                         kCracksTotal,
                                         c::kPlasticIndicator,
                                         c::kUnbalancedForce,
                                         c::kKineticEnergy,
                                         kServoError,
                                         kProbeSeconds,
                                         c::kPorosity,
                                         c::kPorosityInterior,
                                         c::kCoordinationInterior,
                                         c::kKAffine,
                                         c::kGAffine});
  std::vector<std::vector<double>> base_rows;
  // Dynamic columns (named by the measurement: per picker, per axis) in first-seen order.
  std::vector<std::vector<std::pair<std::string, double>>> dynamic_rows;
  std::vector<std::string> dynamic_columns;
  const double w = spec.moduli_strain_window;
  const int primary = spec.probe_every > 0 ? primary_axis(spec.probe.probe.axes) : 2;
  for (const StageRow& row : rows) {
    const std::size_t i = row.event.sample;
    const dem::Segment& seg = *row.event.segment_spec;
    const auto range = branch_range(rec, i);
    double K = kNaN, E = kNaN, nu = kNaN, H = kNaN, nu_u = kNaN;
    const bool lateral_stress = stress_axis(seg, 0) && stress_axis(seg, 1);
    const bool lateral_fixed = !stress_axis(seg, 0) && !stress_axis(seg, 1) &&
                               seg.axes[0].strain_rate == 0.0 && seg.axes[1].strain_rate == 0.0;
    if (lateral_stress && stress_axis(seg, 2)) {
      K = slope_or_nan(ev, sm, ev[i], w, range) / kGPa;  // eq (14)
    } else if (lateral_stress) {
      E = slope_or_nan(ez, sz, ez[i], w, range) / kGPa;  // eq (17)
      nu = -slope_or_nan(ez, eh, ez[i], w, range);       // eq (18)
    } else if (lateral_fixed) {
      H = slope_or_nan(ez, sz, ez[i], w, range) / kGPa;  // eq (22)
      const double s = slope_or_nan(sz, sh, sz[i], spec.moduli_stress_window, range);
      nu_u = s / (1.0 + s);  // eq (21): Δσ_h / (Δσ_h + Δσ_v)
    }
    base_rows.push_back({double(row.event.stage),
                         rec[i].time,
                         double(rec[i].step),
                         double(row.event.segment),
                         sx[i] / kMPa,
                         sy[i] / kMPa,
                         sz[i] / kMPa,
                         sm[i] / kMPa,
                         row.internal(0, 0) / kMPa,
                         row.internal(1, 1) / kMPa,
                         row.internal(2, 2) / kMPa,
                         ex[i],
                         ey[i],
                         ez[i],
                         ev[i],
                         K,
                         E,
                         nu,
                         H,
                         nu_u,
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
                         row.dynamic ? row.probe_seconds : kNaN,
                         row.porosity,
                         row.interior.porosity,
                         row.interior.coordination,
                         row.interior.affine.bulk_modulus / kGPa,
                         row.interior.affine.shear_modulus / kGPa});
    std::vector<std::pair<std::string, double>> dyn;
    if (row.dynamic) {
      dyn = dynamic_stage_values(*row.dynamic, primary, spec.reference_picker,
                                 std::isfinite(K) ? std::optional<double>(K * kGPa) : std::nullopt);
      // The other probed axes: their Vp and Vs from the reference picker (anisotropy).
      for (int a : spec.probe.probe.axes) {
        if (a == primary) continue;
        if (const AxisModuli* m = row.dynamic->find(a, spec.reference_picker)) {
          dyn.emplace_back(fmt::format("Vp_{}_m_s", kAxisNames[a]), m->vp);
          dyn.emplace_back(fmt::format("Vs_{}_m_s", kAxisNames[a]), m->vs);
        }
      }
      // Probe diagnostics: the residual motion the pulse competes with, and how well the held
      // stage settled (near failure cracking keeps the specimen moving).
      dyn.emplace_back("probe_background_velocity_m_s", row.dynamic->probe.background_velocity);
      dyn.emplace_back("probe_settle_force_ratio", row.dynamic->probe.settle_force_ratio);
      // The travel distance of the primary axis (centroid planes, what the velocities use) and
      // from the transmitter's front face (dem/probe.hpp: a thick driven slab radiates from it).
      for (const dem::ProbeTrace& t : row.dynamic->probe.traces)
        if (t.direction.axis == primary && t.direction.is_p()) {
          dyn.emplace_back("probe_distance_m", t.distance);
          dyn.emplace_back("probe_front_distance_m", t.front_distance);
          break;
        }
      int subtracted = 0;
      for (const dem::ProbeTrace& t : row.dynamic->probe.traces)
        subtracted += t.background_subtracted;
      dyn.emplace_back("probe_background_subtracted_pulses", subtracted);
      for (const PulseMeasurement& pm : row.dynamic->pulses)
        dyn.emplace_back(
            fmt::format("wave_strain_{}_{}{}", pm.direction.is_p() ? "P" : "S",
                        kAxisNames[pm.direction.axis], kAxisNames[pm.direction.polarization]),
            pm.wave_strain);
      for (const auto& [name, value] : dyn)
        if (std::find(dynamic_columns.begin(), dynamic_columns.end(), name) ==
            dynamic_columns.end())
          dynamic_columns.push_back(name);
    }
    dynamic_rows.push_back(std::move(dyn));
  }
  std::vector<std::string> all_columns = base_columns;
  all_columns.insert(all_columns.end(), dynamic_columns.begin(), dynamic_columns.end());
  StageTable table(all_columns);
  for (std::size_t r = 0; r < base_rows.size(); ++r) {
    std::vector<double> values = base_rows[r];
    values.resize(all_columns.size(), kNaN);
    for (const auto& [name, value] : dynamic_rows[r]) {
      const auto at = std::find(dynamic_columns.begin(), dynamic_columns.end(), name);
      values[base_columns.size() + (at - dynamic_columns.begin())] = value;
    }
    table.add_row(values);
  }
  StageTable record({c::kTime, c::kStep, kSegment, c::kSigmaX, c::kSigmaY, c::kSigmaZ, c::kEpsX,
                     c::kEpsY, c::kEpsZ, "branch"});
  for (std::size_t i = 0; i < n; ++i)
    record.add_row({rec[i].time, double(rec[i].step), double(rec[i].segment), sx[i] / kMPa,
                    sy[i] / kMPa, sz[i] / kMPa, ex[i], ey[i], ez[i], double(rec[i].branch)});

  // --- summary -------------------------------------------------------------------------------
  double mass = 0.0;
  for (std::size_t id = 0; id < sim.size(); ++id) mass += sim.mass(static_cast<int>(id));
  const double effective_density = mass / solid;
  const double mean_diameter = 2.0 * r_sum / double(specimen.radius.size());
  nlohmann::json segments = nlohmann::json::array();
  for (std::size_t k = 0; k < path.summaries().size(); ++k) {
    const dem::SegmentSummary& su = path.summaries()[k];
    const dem::Segment& seg = spec.segments[k];
    const dem::Sample& a = rec[su.first_sample];
    const dem::Sample& b = rec[su.last_sample];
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
         dem::inertial_number(rate, mean_diameter, effective_density, b.mean_stress())},
        {"max_servo_error", su.max_servo_error},
        {"end_stress_MPa", {b.stress[0] / kMPa, b.stress[1] / kMPa, b.stress[2] / kMPa}},
        {"end_strain", {b.strain[0], b.strain[1], b.strain[2]}}};
    if (!stress_axis(seg, seg.drive_axis)) {
      j["peak_differential_stress_MPa"] = su.peak_differential_stress / kMPa;
      j["peak_axial_stress_MPa"] = rec[su.peak_sample].stress[seg.drive_axis] / kMPa;
      j["peak_axial_strain"] =
          rec[su.peak_sample].strain[seg.drive_axis] - a.strain[seg.drive_axis];
      if (stress_axis(seg, 0) && stress_axis(seg, 1) && seg.drive_axis == 2 && seg.cycles.empty()) {
        const std::size_t f = su.first_sample, l = su.last_sample + 1;
        std::vector<double> z(ez.begin() + f, ez.begin() + l), h(eh.begin() + f, eh.begin() + l),
            s(sz.begin() + f, sz.begin() + l);
        try {
          const TriaxialSummary t = summarize_triaxial(z, h, s, seg.axes[0].stress, w);
          j["E50_GPa"] = t.e50 / kGPa;
          j["nu50"] = t.nu50;
          j["eps_z50"] = t.eps_z50 - a.strain[2];
        } catch (const std::exception& e) {
          j["E50_error"] = e.what();
        }
      }
    }
    segments.push_back(j);
  }
  const dem::GenesisStats& st = specimen.stats;
  nlohmann::json summary = {
      {"case", spec.name},
      {"case_file", spec.file},
      {"path", spec.path_type},
      {"threads", options.threads},
      {"specimen",
       {{"source", spec.source == CaseSpec::Source::generate ? "generate" : "import"},
        {"hash", specimen_cache_entry("", spec.specimen_hash).string()},
        {"from_cache", spec.source == CaseSpec::Source::generate && !generated},
        {"count", specimen.radius.size()},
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
        {"genesis_or_load_seconds", genesis_seconds}}},
      {"numerics",
       {{"local_damping", spec.local_damping},
        {"density_scaling", spec.density_scaling},
        {"timestep_s", sim.timestep()},
        {"effective_density_kg_m3", effective_density},
        {"moduli_strain_half_window", w},
        {"moduli_stress_half_window_MPa", spec.moduli_stress_window / kMPa}}},
      {"segments", segments},
      {"bonds_at_end", dem::count_bonds(sim).bonded},
      {"cracks_total", sim.crack_log().size()},
      {"cracks_by_mode",
       {{"tensile", sim.crack_log().counts().tensile},
        {"compressive", sim.crack_log().counts().compressive},
        {"shear", sim.crack_log().counts().shear}}},
      {"probes",
       {{"count", probes},
        {"wall_seconds_total", probe_seconds},
        {"wall_seconds_mean", probes > 0 ? probe_seconds / probes : 0.0},
        {"reference_picker", std::string(signal::method_name(spec.reference_picker))}}},
      {"strain_slices", slice_files},
      {"steps", sim.step_count()},
      {"path_seconds", path_seconds},
      {"total_seconds",
       std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()}};

  std::filesystem::create_directories(options.out);
  table.write(options.out / "stages.csv");
  record.write(options.out / "record.csv");
  dem::write_cracks_vtu(sim.crack_log(), (options.out / "cracks.vtu").string());
  write_file_atomically(options.out / "summary.json", summary.dump(2) + "\n");
  return summary;
}

}  // namespace grainwave::verification
