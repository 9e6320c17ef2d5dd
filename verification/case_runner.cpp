// Runs one case (verification/case_runner.hpp): a CaseRun object in parts, from the specimen to
// the results.
#include "verification/case_runner.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <optional>
#include <type_traits>
#include <variant>

#include "common/atomic_file.hpp"
#include "lab/elastic_stiffness.hpp"
#include "lab/probe.hpp"
#include "lab/strain_field.hpp"
#include "results/results_folder.hpp"
#include "results/stage_columns.hpp"
#include "verification/affine_contacts.hpp"
#include "verification/build_info.hpp"
#include "verification/case_run_parts.hpp"
#include "verification/moduli.hpp"
#include "verification/paraview_output.hpp"
#include "verification/specimen_cache.hpp"
#include "verification/specimen_export.hpp"

namespace grainwave::verification {

using namespace case_parts;

namespace {

// The interior columns (porosity, coordination, affine moduli) leave out this many mean element
// diameters next to every wall, where the packing is layered (verification/affine_contacts.hpp).
constexpr double kInteriorMarginDiameters = 2.0;

lab::Specimen import_specimen(const CaseSpec& spec) {
  const SphereSet set = read_sphere_file(spec.import_file, spec.import_box);
  if (const std::string problem = packing_problem(set); !problem.empty())
    throw SphereFileError(spec.import_file + ": " + problem);
  lab::Specimen s = specimen_of(set, spec.import_density.value_or(set.density.value_or(3310.0)));
  s.platens = spec.platens;
  return s;
}

// A probe whose wavelength would be shorter than two grains even at the grains' own P-wave speed
// (the fastest any wave in the specimen can travel) measures scattering, not the specimen: refused
// before the case runs, naming the key and the limit (issue 25: a probe at 1000 MHz ran).
void refuse_unresolvable_frequency(const CaseSpec& spec, double grain_speed, double diameter) {
  if (spec.probe_every == 0 || !std::isfinite(grain_speed)) return;
  const double limit = grain_speed / (2.0 * diameter);
  for (const auto& [key, f] : {std::pair{"p_frequency", spec.probe.probe.p_frequency},
                               std::pair{"s_frequency", spec.probe.probe.s_frequency}}) {
    if (f <= limit) continue;
    throw ConfigError(spec.file, spec.probe_line, std::string("probes.") + key,
                      fmt::format("{:.4g} Hz: its wavelength would be below two mean grain "
                                  "diameters ({:.3g} m) even at the grains' P speed ({:.4g} m/s); "
                                  "at most {:.4g} Hz",
                                  f, 2.0 * diameter, grain_speed, limit));
  }
}

// The P-wave speed of the pair law's grain material at the particle density (m/s): the bound
// of every probe velocity (signal/admissibility.hpp); NaN for a law without a grain material.
double grain_speed(const dem::PairLaw& law, double density) {
  return std::visit(
      [&](const auto& choice) -> double {
        using Law = typename std::decay_t<decltype(choice)>::Law;
        if constexpr (std::is_same_v<Law, dem::HertzMindlinLaw>) {
          const auto& p = choice.params;
          return signal::p_wave_speed(p.youngs_modulus / (2.0 * (1.0 + p.poisson_ratio)),
                                      p.poisson_ratio, density);
        } else if constexpr (std::is_same_v<Law, dem::LiFjaerLaw>) {
          return signal::p_wave_speed(choice.params.G_s, choice.params.nu_s, density);
        } else {
          return kNaN;  // linear springs: no grain material
        }
      },
      law);
}

}  // namespace

std::filesystem::path checkpoint_file(const std::filesystem::path& out) {
  return out / "checkpoint.bin";
}

dem::Simulation case_simulation(const lab::Specimen& specimen, const CaseSpec& spec, int threads,
                                int* bonds) {
  double r_min = std::numeric_limits<double>::infinity();
  for (double r : specimen.radius) r_min = std::min(r_min, r);
  // A negative gap tolerance bonds nothing: the law's unbonded pack.
  const double gap = spec.bond_pairs ? spec.bond_gap_tolerance * r_min : -1.0;
  dem::Simulation sim =
      lab::make_bonded_simulation(specimen, spec.pair_law, spec.wall_law, gap, bonds);
  sim.set_threads(threads);
  sim.controls().local_damping = spec.local_damping;
  sim.controls().track_energy = false;
  sim.controls().density_scaling = spec.density_scaling;
  sim.controls().scaled_timestep = spec.density_scaling ? spec.scaled_timestep : 0.0;
  return sim;
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// One case from specimen to summary.json, in parts: the specimen, the path and its probes, the
// resume from a checkpoint, the stage recorder, the checkpoint after each stage, and the results
// (verification/case_results.cpp).
class CaseRun {
 public:
  CaseRun(const CaseSpec& spec, const RunOptions& options)
      : spec_(spec),
        options_(options),
        checkpoints_(!options.config_key.empty()),
        checkpoint_(checkpoint_file(options.out)) {
    if (options.resume && !checkpoints_)
      throw std::invalid_argument("run_case: resume needs RunOptions::config_key");
  }

  nlohmann::json run() {
    prepare_specimen();
    std::filesystem::create_directories(options_.out);
    prepare_path();
    const bool resumed = resume_from_checkpoint();
    if (!resumed)
      if (const int n = remove_earlier_outputs(options_.out); n > 0)
        announce(fmt::format("{}: removed {} results of an earlier run (this one starts afresh)",
                             options_.out.string(), n));
    path_started_ = Clock::now();
    path_seconds_before_ = run_.path_seconds;
    total_seconds_before_ = run_.total_seconds;
    const std::optional<dem::SimulationFailure> failure = run_path(resumed);
    const nlohmann::json summary = write_case_results(
        {spec_, options_, specimen_, *sim_, *path_, run_, bonds_, interior_, gauge_margin_,
         path_seconds(), [this] { return total_seconds(); }, failure});
    if (failure) throw *failure;
    // Completed: the results are all written, the checkpoint is no longer needed.
    if (checkpoints_) {
      std::error_code ec;
      std::filesystem::remove(checkpoint_, ec);
      remove_checkpoint_temporaries(options_.out);
    }
    return summary;
  }

 private:
  void log(const std::string& m) const {
    if (options_.log) options_.log(m);
  }
  void announce(const std::string& m) const {
    if (options_.announce)
      options_.announce(m);
    else
      log(m);
  }
  // Wall times of earlier sessions (a resumed case) plus this one's.
  double path_seconds() const { return path_seconds_before_ + seconds_since(path_started_); }
  double total_seconds() const { return total_seconds_before_ + seconds_since(started_); }

  void prepare_specimen();
  void prepare_path();
  bool resume_from_checkpoint();
  std::optional<dem::SimulationFailure> run_path(bool resumed);
  void record_stage(dem::Simulation& s, const lab::StageEvent& ev);
  void measure_packing(StageRow& row, dem::Simulation& s) const;
  void probe_stage(StageRow& row, dem::Simulation& s, const lab::StageEvent& ev);
  void add_elastic_tangent(StageRow& row, dem::Simulation& s, int stage) const;
  void write_strain_slice(dem::Simulation& s, const lab::StageEvent& ev);
  void after_stage(dem::Simulation& s);

  const CaseSpec& spec_;
  const RunOptions& options_;
  const bool checkpoints_;
  const std::filesystem::path checkpoint_;
  const Clock::time_point started_ = Clock::now();
  Clock::time_point path_started_ = started_;
  double path_seconds_before_ = 0.0, total_seconds_before_ = 0.0;
  lab::Specimen specimen_;
  double solid_ = 0.0;  // the specimen's solid volume (m³)
  int bonds_ = 0;
  std::optional<dem::Simulation> sim_;
  std::optional<lab::StressPath> path_;
  DynamicProbeOptions probe_options_;
  bool interior_ = false;      // moduli on the interior gauge's strain
  double gauge_margin_ = 0.0;  // m
  double slice_radius_ = 0.0;  // m
  CheckpointIdentity identity_;
  RunnerState run_;
};

void CaseRun::prepare_specimen() {
  bool generated = false;
  if (spec_.source == CaseSpec::Source::generate) {
    lab::GenesisParams g = spec_.genesis;
    g.threads = options_.threads;
    g.progress = [this](const std::string& m) { log(m); };
    specimen_ = cached_specimen(options_.cache, spec_.specimen_hash, spec_.specimen_description, g,
                                &generated, [this](const std::string& m) { announce(m); });
    log(generated ? "specimen generated and cached" : "specimen from the cache");
    specimen_.platens = spec_.platens;
  } else {
    specimen_ = import_specimen(spec_);
  }
  run_.specimen_from_cache = spec_.source == CaseSpec::Source::generate && !generated;
  run_.genesis_seconds = seconds_since(started_);
  solid_ = solid_volume(specimen_.radius);
  sim_.emplace(case_simulation(specimen_, spec_, options_.threads, &bonds_));
  log("bonded " + std::to_string(bonds_) + " pairs; running the path");
}

void CaseRun::prepare_path() {
  dem::Simulation& sim = *sim_;
  // Fig 16: the local volumetric strain of each segment in the mid ZOX slice, relative to the
  // segment's start (reference positions and box taken there).
  run_.slice_reference = lab::positions_by_id(sim);
  run_.slice_box = sim.wall_box();
  slice_radius_ = spec_.strain_slice_radius_diameters * lab::mean_diameter(sim);
  // The interior strain gauge (lab/strain_gauge.hpp): the strain the moduli are fitted on by
  // default; recorded beside the plate strains whenever the interior is large enough.
  lab::PathControls controls = spec_.path_controls;
  gauge_margin_ = spec_.gauge_margin_diameters * lab::mean_diameter(sim);
  interior_ = spec_.strain_measure == CaseSpec::StrainMeasure::interior;
  try {
    (void)lab::StrainGauge(sim, gauge_margin_);  // does the specimen have such an interior?
    controls.gauge_margin = gauge_margin_;
  } catch (const std::invalid_argument& e) {
    if (interior_)
      throw ConfigError(spec_.file, spec_.strain_measure_line, "numerics.strain_measure",
                        std::string(e.what()) +
                            (spec_.strain_measure_given
                                 ? " (allowed: interior, plates)"
                                 : "; interior is the default: set `numerics: {strain_measure: "
                                   "plates}` to fit the moduli on the plates' strain (allowed: "
                                   "interior, plates)"));
    // plates: a specimen without an interior records the plates' strain only (gauge columns NaN)
  }
  path_.emplace(spec_.segments, spec_.stages, controls);
  probe_options_ = spec_.probe;
  probe_options_.grain_speed = grain_speed(spec_.pair_law, specimen_.density);
  refuse_unresolvable_frequency(spec_, probe_options_.grain_speed, lab::mean_diameter(sim));
  identity_ = {options_.config_key, sim.state_hash(), sim.model().hash(),
               fmt::format("grainwave {} ({})", GRAINWAVE_VERSION_STRING, git_commit())};
}

// With resume and a checkpoint this run can continue: the engine, the path and the runner's
// state restored from it. Any reason it cannot is said, and the case starts afresh.
bool CaseRun::resume_from_checkpoint() {
  namespace fs = std::filesystem;
  if (!checkpoints_ || !fs::exists(checkpoint_)) {
    if (options_.resume)
      log(fmt::format("no checkpoint in {}: case {} starts from the first stage",
                      options_.out.string(), spec_.name));
    return false;
  }
  const std::string fresh = fmt::format("case {} starts from the first stage", spec_.name);
  if (!options_.resume) {
    announce(fmt::format("checkpoint {} of an earlier run is not used without --resume; {}",
                         checkpoint_.string(), fresh));
    return false;
  }
  try {
    Checkpoint c = decode_checkpoint(read_bytes(checkpoint_));
    std::string why = identity_mismatch(c.identity, identity_);
    if (const std::string lack = missing_or_changed_output(c.runner, options_.out);
        why.empty() && !lack.empty())
      why = "an output of the earlier run it relies on, " + lack;
    if (!why.empty()) {
      announce(fmt::format("checkpoint {} is not used: {}; {}", checkpoint_.string(), why, fresh));
      return false;
    }
    // Restored into copies first: an error leaves this run's fresh start untouched.
    lab::StressPath restored_path = *path_;
    restored_path.restore_state(c.path_state);
    for (const StageRow& row : c.runner.rows)
      if (row.event.segment < 0 ||
          row.event.segment >= static_cast<int>(restored_path.segments().size()) ||
          row.event.sample >= restored_path.record().size())
        throw dem::SnapshotError("stage rows do not match the stress path");
    if (c.runner.slice_reference.size() != sim_->size())
      throw dem::SnapshotError("strain-slice reference of another specimen");
    sim_->restore(c.snapshot);
    *path_ = std::move(restored_path);
    run_ = std::move(c.runner);
    for (StageRow& row : run_.rows) row.event.segment_spec = &path_->segments()[row.event.segment];
    announce(fmt::format("resumed at stage {} of case {} (checkpoint {})", path_->next_stage(),
                         spec_.name, checkpoint_.string()));
    return true;
  } catch (const std::exception& e) {
    announce(
        fmt::format("checkpoint {} is unreadable ({}); {}", checkpoint_.string(), e.what(), fresh));
    return false;
  }
}

// A numerical failure ends the path, not the results: the stages measured up to it are written
// (summary.json says where it failed), then the failure is rethrown and the checkpoint kept.
std::optional<dem::SimulationFailure> CaseRun::run_path(bool resumed) {
  auto on_stage = [this](dem::Simulation& s, const lab::StageEvent& ev) { record_stage(s, ev); };
  auto on_after = [this](dem::Simulation& s) { after_stage(s); };
  try {
    if (resumed)
      path_->resume(*sim_, on_stage, on_after);
    else
      path_->run(*sim_, on_stage, on_after);
  } catch (const dem::SimulationFailure& e) {
    announce(fmt::format("case {} failed: {}; writing the {} stages measured before it", spec_.name,
                         e.what(), run_.rows.size()));
    return e;
  }
  return std::nullopt;
}

void CaseRun::record_stage(dem::Simulation& s, const lab::StageEvent& ev) {
  StageRow row;
  row.event = ev;
  measure_packing(row, s);
  // The state at the stage, before a probe: ParaView's particles and contacts.
  const bool paraview = paraview_stage(spec_.paraview_every, ev.stage, ev.segment_end);
  if (paraview)
    for (const std::string& name : write_paraview_stage(s, options_.out, ev.stage))
      run_.outputs.emplace_back(name, file_checksum(options_.out / name));
  if (spec_.probe_every > 0 && ev.segment >= spec_.probe_from_segment &&
      (ev.stage % spec_.probe_every == 0 || ev.segment_end))
    probe_stage(row, s, ev);
  if (ev.segment_end && spec_.strain_slice_nx > 0) write_strain_slice(s, ev);
  run_.rows.push_back(std::move(row));
  if (paraview)
    write_paraview_series(options_.out,
                          paraview_stages(run_.rows, path_->record(), spec_.paraview_every));
  log("stage " + std::to_string(ev.stage) + " (" + ev.segment_spec->name + ")");
}

// The packing's state at a stage: internal stress, coordination, bonds, cracks, porosity, and
// the interior's (a specimen too small for the margin, a few diameters wide, has none: NaN).
void CaseRun::measure_packing(StageRow& row, dem::Simulation& s) const {
  row.internal_normal = s.love_weber_stress().diagonal();
  row.coordination = lab::contact_coordination(s);
  const dem::Coordination z = s.coordination(2);
  row.load_bearing = z.mean;
  row.rattlers = z.rattlers;
  row.bonds = lab::count_bonds(s).bonded;
  row.plastic = lab::plastic_deformation_indicator(s);
  row.unbalanced = s.unbalanced_force_ratio();
  row.kinetic = s.kinetic_energy();
  row.cracks = s.crack_log().counts();
  const dem::Box box = s.wall_box();
  const double box_volume = (box.hi - box.lo).prod();
  row.porosity = 1.0 - solid_ / box_volume;
  const double margin = kInteriorMarginDiameters * lab::mean_diameter(s);
  if ((box.hi - box.lo).minCoeff() > 2.0 * margin) {
    const InteriorPacking interior = measure_interior(s, margin);
    row.interior_porosity = interior.porosity;
    row.interior_coordination = interior.coordination;
    row.affine_bulk = interior.affine.bulk_modulus;
    row.affine_shear = interior.affine.shear_modulus;
  } else {
    row.interior_porosity = row.interior_coordination = kNaN;
    row.affine_bulk = row.affine_shear = kNaN;
  }
}

// The wave probes at a stage (verification/dynamic_probe.hpp), their traces if asked for, and
// the relaxed elastic tangent beside them.
void CaseRun::probe_stage(StageRow& row, dem::Simulation& s, const lab::StageEvent& ev) {
  namespace fs = std::filesystem;
  const auto probe_started = Clock::now();
  const DynamicMeasurement m = measure_dynamic(s, probe_options_);
  row.probe_seconds = seconds_since(probe_started);
  run_.probe_seconds += row.probe_seconds;
  ++run_.probes;
  std::size_t record_steps = 0;
  for (const lab::ProbeTrace& t : m.probe.traces) record_steps += t.receiver.size();
  log(
      fmt::format("stage {}: probe {:.2f} s (settle {} steps, {} pulses, {} record steps, "
                  "dt {:.3g} s)",
                  ev.stage, row.probe_seconds, m.probe.settle_steps, m.probe.traces.size(),
                  record_steps, m.probe.timestep));
  if (spec_.write_probe_traces) {
    const dem::Vec3 stress = path_->record()[ev.sample].stress;
    for (const fs::path& file : write_traces(m, options_.out, fmt::format("stage{:03d}", ev.stage),
                                             {stress[0], stress[1], stress[2]}))
      run_.outputs.emplace_back(fs::relative(file, options_.out).string(), file_checksum(file));
  }
  row.probed = true;
  row.moduli = m.moduli;
  row.probe_cells = probe_cells(m, spec_);
  for (auto& cell : probe_regime_cells(m, spec_, lab::mean_diameter(s)))
    row.probe_cells.push_back(std::move(cell));
  row.picks = pick_records(m);
  add_elastic_tangent(row, s, ev.stage);
}

void CaseRun::add_elastic_tangent(StageRow& row, dem::Simulation& s, int stage) const {
  if (!spec_.elastic_tangent) return;
  // A specimen a few diameters wide has no interior beyond the clamped layer: no columns.
  const std::string unfit = lab::elastic_stiffness_unfit(s, spec_.stiffness);
  if (!unfit.empty()) {
    log(fmt::format("stage {}: no elastic tangent ({})", stage, unfit));
    return;
  }
  const auto tangent_started = Clock::now();
  const lab::ElasticStiffness c = lab::elastic_stiffness(s, spec_.stiffness);
  const double seconds = seconds_since(tangent_started);
  log(fmt::format("stage {}: elastic tangent {:.2f} s ({} relaxation steps, force ratio {:.2g}{})",
                  stage, seconds, c.relax_steps, c.force_ratio,
                  c.converged ? "" : ", not converged"));
  const auto cells = elastic_cells(c, primary_axis(spec_.probe.probe.axes), seconds);
  row.probe_cells.insert(row.probe_cells.end(), cells.begin(), cells.end());
}

// Fig 16's strain slice of the segment just ended; the next segment's reference is taken here.
void CaseRun::write_strain_slice(dem::Simulation& s, const lab::StageEvent& ev) {
  const lab::StrainSlice slice =
      lab::local_strain_slice(run_.slice_reference, s,
                              lab::zox_mid_slice(run_.slice_box, spec_.strain_slice_nx,
                                                 spec_.strain_slice_nz, slice_radius_));
  const std::string stem = fmt::format("strain_slice_{}_{}", ev.segment, ev.segment_spec->name);
  lab::write_strain_slice_vtu(slice, options_.out / (stem + ".vtu"));
  lab::write_strain_slice_csv(slice, options_.out / (stem + ".csv"));
  run_.slice_files.push_back(stem + ".csv");
  for (const char* ext : {".vtu", ".csv"})
    run_.outputs.emplace_back(stem + ext, file_checksum(options_.out / (stem + ext)));
  run_.slice_reference = lab::positions_by_id(s);
  run_.slice_box = s.wall_box();
}

// After each stage: the checkpoint of everything so far, replacing the previous one.
void CaseRun::after_stage(dem::Simulation& s) {
  const int stage = path_->next_stage() - 1;
  if (checkpoints_) {
    const auto write_started = Clock::now();
    ++run_.checkpoints;
    run_.path_seconds = path_seconds();
    run_.total_seconds = total_seconds();
    const std::vector<unsigned char> bytes =
        encode_checkpoint(identity_, run_, path_->save_state(), s.snapshot());
    common::write_file_atomically(
        checkpoint_, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    const double write_seconds = seconds_since(write_started);
    run_.checkpoint_seconds += write_seconds;
    log(fmt::format("stage {}: checkpoint {:.2f} MB in {:.3f} s", stage, bytes.size() / 1e6,
                    write_seconds));
  }
  if (stage == options_.stop_after_stage)
    throw CaseInterrupted(
        fmt::format("case {} stopped after stage {} (stop_after_stage){}", spec_.name, stage,
                    checkpoints_ ? "; continue it with resume" : ""),
        stage);
}

}  // namespace

nlohmann::json run_case(const CaseSpec& spec, const RunOptions& options) {
  return CaseRun(spec, options).run();
}

}  // namespace grainwave::verification
