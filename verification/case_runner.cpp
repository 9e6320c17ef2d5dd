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
#include "common/hash.hpp"
#include "dem/byte_stream_vec3.hpp"
#include "dem/elastic_stiffness.hpp"
#include "dem/probe.hpp"
#include "dem/strain_field.hpp"
#include "verification/affine_contacts.hpp"
#include "verification/moduli.hpp"
#include "verification/paraview_output.hpp"
#include "verification/results.hpp"
#include "verification/specimen_cache.hpp"
#include "verification/specimen_export.hpp"
#include "verification/stage_columns.hpp"

namespace grainwave::verification {

const char* git_commit();  // generated at build time (cmake/WriteGitInfo.cmake)

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMPa = 1e6, kGPa = 1e9;

constexpr const char* kAxisNames[] = {"x", "y", "z"};
// The interior columns (porosity, coordination, affine moduli) leave out this many mean element
// diameters next to every wall, where the packing is layered (verification/affine_contacts.hpp).
constexpr double kInteriorMarginDiameters = 2.0;

// One pick of a probe, judged (picks.csv).
struct PickRecord {
  std::int32_t axis = 2, polarization = 2, method = 0;
  double velocity = kNaN, travel_time = kNaN, quality = 0.0;
  std::uint32_t reasons = 0;
};

// What the end of the run needs of a stage: plain values (a checkpoint carries them).
struct StageRow {
  dem::StageEvent event;
  dem::Vec3 internal_normal = dem::Vec3::Zero();  // Love–Weber stress, diagonal (Pa)
  double coordination = 0, load_bearing = 0, rattlers = 0, bonds = 0, plastic = 0, unbalanced = 0,
         kinetic = 0;
  double porosity = 0, interior_porosity = 0, interior_coordination = 0, affine_bulk = 0,
         affine_shear = 0;
  dem::CrackCounts cracks;
  bool probed = false;
  double probe_seconds = 0.0;
  // The probe's moduli per axis and picker: dynamic_stage_values() of them is made at the end,
  // when K_static (for P, eq 24) is known from the record around the stage.
  std::vector<AxisModuli> moduli;
  // The probe's columns that do not depend on K_static, in column order.
  std::vector<std::pair<std::string, double>> probe_cells;
  std::vector<PickRecord> picks;  // every pulse's every pick with its verdict
};

// The axis whose Vp, Vs and moduli fill the main dynamic columns: z (the paper's) if probed.
int primary_axis(const std::vector<int>& axes) {
  return std::find(axes.begin(), axes.end(), 2) != axes.end() ? 2 : axes.front();
}

dem::Specimen import_specimen(const CaseSpec& spec) {
  const SphereSet set = read_sphere_file(spec.import_file, spec.import_box);
  if (const std::string problem = packing_problem(set); !problem.empty())
    throw SphereFileError(spec.import_file + ": " + problem);
  dem::Specimen s = specimen_of(set, spec.import_density.value_or(set.density.value_or(3310.0)));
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

// Per pulse of the probed axes, from the reference picker: the S velocity of each polarization
// (blank when inadmissible) and every pulse's verdict, 1 admissible / 0 not. A P pulse is named
// by its axis ("Vp_z"), an S pulse by its axis and polarization ("Vs_zx").
void pulse_cells(const DynamicMeasurement& m, signal::Method reference,
                 std::vector<std::pair<std::string, double>>& cells) {
  for (const PulseMeasurement& pm : m.pulses) {
    const signal::Verdict* v = pm.verdict(reference);
    const bool admissible = v != nullptr && v->admissible();
    const dem::PulseDirection& d = pm.direction;
    std::string axes = kAxisNames[d.axis];
    const char* velocity = columns::kVp;
    if (!d.is_p()) {
      axes += kAxisNames[d.polarization];
      velocity = columns::kVs;
      cells.emplace_back(columns::velocity_along(velocity, axes), admissible ? v->velocity : kNaN);
    }
    cells.emplace_back(columns::pulse_admissible(velocity, axes), admissible ? 1.0 : 0.0);
  }
}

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
  std::string s = columns::kPicksHeader;
  s += '\n';
  for (const StageRow& row : rows)
    for (const PickRecord& p : row.picks) {
      const dem::PulseDirection d{p.axis, p.polarization};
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
  namespace c = columns;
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
  // from the transmitter's front face (dem/probe.hpp: a thick driven slab radiates from it).
  for (const dem::ProbeTrace& t : m.probe.traces)
    if (t.direction.axis == primary && t.direction.is_p()) {
      cells.emplace_back(c::kProbeDistance, t.distance);
      cells.emplace_back(c::kProbeFrontDistance, t.front_distance);
      cells.emplace_back(c::kProbeCentroidDistance, t.centroid_distance);
      break;
    }
  // The S waves' guide widths: the wall spacing along each polarization (dem/probe.hpp).
  for (int a = 0; a < 3; ++a)
    if (a != primary) cells.emplace_back(c::probe_box(kAxisNames[a]), m.probe.box_size[a]);
  int subtracted = 0;
  for (const dem::ProbeTrace& t : m.probe.traces) subtracted += t.background_subtracted;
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
  return {{columns::kProbeFOverFcP, spec.probe.probe.p_frequency * pi * s / am->vp},
          {columns::kProbeFOverFcS, spec.probe.probe.s_frequency * pi * s / am->vs},
          {columns::kProbeFrequencyP, spec.probe.probe.p_frequency},
          {columns::kProbeFrequencyS, spec.probe.probe.s_frequency}};
}

// The relaxed elastic stiffness's stages.csv cells (dem/elastic_stiffness.hpp): the moduli along
// the primary axis, the diagonal and the normal block of C, and the cost.
std::vector<std::pair<std::string, double>> elastic_cells(const dem::ElasticStiffness& c,
                                                          int primary, double seconds) {
  namespace col = columns;
  const dem::ElasticModuli m = c.along(primary);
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

// ---- checkpoints ----------------------------------------------------------------------------
//
// DIR/checkpoint.bin: "GRAINWAVE-CASE-CHECKPOINT" | u32 format version | identity (config key,
// initial state hash, build) | the runner's state | the path's state (StressPath::save_state) |
// the engine snapshot | u64 FNV-1a of every byte before it.

constexpr char kCheckpointMagic[] = "GRAINWAVE-CASE-CHECKPOINT";
constexpr std::size_t kCheckpointMagicSize = sizeof(kCheckpointMagic) - 1;
// 1: the first layout. 2: stage rows carry their picks' verdicts (PickRecord).
constexpr std::uint32_t kCheckpointVersion = 3;  // 3: the outputs written so far

struct CheckpointIdentity {
  std::string config_key;
  // The bonded specimen before the path: its state_hash() and its model's hash (radii, laws and
  // their parameters, walls).
  std::uint64_t initial_state = 0, model = 0;
  std::string build;  // version and commit of the program
};

// Everything the runner keeps from stage to stage besides the engine and the path.
struct RunnerState {
  bool specimen_from_cache = false;
  double genesis_seconds = 0.0;
  // Wall times up to the last checkpoint, summed over the sessions of an interrupted case.
  double path_seconds = 0.0, total_seconds = 0.0;
  int probes = 0;
  double probe_seconds = 0.0;
  int checkpoints = 0;  // written, the one being written included
  double checkpoint_seconds = 0.0;
  // Fig 16: the segment's reference positions (by id) and box, and the slices written.
  std::vector<dem::Vec3> slice_reference;
  dem::Box slice_box;
  std::vector<std::string> slice_files;
  // Every file written while the path runs (traces, strain slices), relative to the case folder,
  // with its checksum: a resume needs them all, unchanged.
  std::vector<std::pair<std::string, std::uint64_t>> outputs;
  std::vector<StageRow> rows;
};

struct Checkpoint {
  CheckpointIdentity identity;
  RunnerState runner;
  std::vector<unsigned char> path_state;
  dem::Snapshot snapshot;
};

// The row's scalar columns, for writing and reading them in one order.
template <class Row>
auto row_scalars(Row& r) {
  return std::array{&r.coordination,      &r.load_bearing,
                    &r.rattlers,          &r.bonds,
                    &r.plastic,           &r.unbalanced,
                    &r.kinetic,           &r.porosity,
                    &r.interior_porosity, &r.interior_coordination,
                    &r.affine_bulk,       &r.affine_shear};
}

template <class Moduli>
auto moduli_scalars(Moduli& m) {
  return std::array{&m.vp,    &m.vs,    &m.vs_polarization_a, &m.vs_polarization_b, &m.bulk,
                    &m.shear, &m.young, &m.poisson,           &m.oedometric};
}

void put_row(common::ByteWriter& w, const StageRow& r) {
  w.put<std::int32_t>(r.event.stage);
  w.put<std::int32_t>(r.event.segment);
  w.put_size(r.event.sample);
  w.put(r.event.servo_error);
  w.put_bool(r.event.segment_end);
  w.put(r.internal_normal);
  for (const double* v : row_scalars(r)) w.put(*v);
  w.put_size(r.cracks.tensile);
  w.put_size(r.cracks.compressive);
  w.put_size(r.cracks.shear);
  w.put_bool(r.probed);
  w.put(r.probe_seconds);
  w.put_size(r.moduli.size());
  for (const AxisModuli& m : r.moduli) {
    w.put<std::int32_t>(m.axis);
    w.put<std::int32_t>(static_cast<std::int32_t>(m.method));
    for (const double* v : moduli_scalars(m)) w.put(*v);
  }
  w.put_size(r.probe_cells.size());
  for (const auto& [name, value] : r.probe_cells) {
    w.put_string(name);
    w.put(value);
  }
  w.put_size(r.picks.size());
  for (const PickRecord& p : r.picks) {
    for (std::int32_t v : {p.axis, p.polarization, p.method}) w.put(v);
    for (double v : {p.velocity, p.travel_time, p.quality}) w.put(v);
    w.put(p.reasons);
  }
}

StageRow get_row(common::ByteReader& r) {
  StageRow row;
  row.event.stage = r.get<std::int32_t>();
  row.event.segment = r.get<std::int32_t>();
  row.event.sample = r.get<std::uint64_t>();
  row.event.servo_error = r.get<double>();
  row.event.segment_end = r.get_bool();
  row.internal_normal = r.get<dem::Vec3>();
  for (double* v : row_scalars(row)) *v = r.get<double>();
  row.cracks.tensile = r.get<std::uint64_t>();
  row.cracks.compressive = r.get<std::uint64_t>();
  row.cracks.shear = r.get<std::uint64_t>();
  row.probed = r.get_bool();
  row.probe_seconds = r.get<double>();
  row.moduli.resize(r.get_size(8 + 9 * 8));
  for (AxisModuli& m : row.moduli) {
    m.axis = r.get<std::int32_t>();
    const auto method = r.get<std::int32_t>();
    if (m.axis < 0 || m.axis > 2 || method < 0 ||
        method >= static_cast<std::int32_t>(std::size(signal::kAllMethods)))
      throw dem::SnapshotError("corrupt stage row (axis or picker out of range)");
    m.method = static_cast<signal::Method>(method);
    for (double* v : moduli_scalars(m)) *v = r.get<double>();
  }
  row.probe_cells.resize(r.get_size(16));
  for (auto& [name, value] : row.probe_cells) {
    name = r.get_string();
    value = r.get<double>();
  }
  row.picks.resize(r.get_size(3 * 4 + 3 * 8 + 4));
  for (PickRecord& p : row.picks) {
    for (std::int32_t* v : {&p.axis, &p.polarization, &p.method}) *v = r.get<std::int32_t>();
    for (double* v : {&p.velocity, &p.travel_time, &p.quality}) *v = r.get<double>();
    p.reasons = r.get<std::uint32_t>();
    if (p.axis < 0 || p.axis > 2 || p.polarization < 0 || p.polarization > 2 || p.method < 0 ||
        p.method >= static_cast<std::int32_t>(std::size(signal::kAllMethods)) ||
        (p.reasons & ~signal::kAllReasons) != 0)
      throw dem::SnapshotError("corrupt stage row (pick out of range)");
  }
  return row;
}

std::vector<unsigned char> encode_checkpoint(const CheckpointIdentity& id, const RunnerState& run,
                                             const std::vector<unsigned char>& path_state,
                                             const dem::Snapshot& snapshot) {
  std::vector<unsigned char> out;
  out.reserve(snapshot.bytes.size() + path_state.size() + 4096);
  common::ByteWriter w(out);
  for (std::size_t i = 0; i < kCheckpointMagicSize; ++i) w.put(kCheckpointMagic[i]);
  w.put(kCheckpointVersion);
  w.put_string(id.config_key);
  w.put(id.initial_state);
  w.put(id.model);
  w.put_string(id.build);
  w.put_bool(run.specimen_from_cache);
  for (double v : {run.genesis_seconds, run.path_seconds, run.total_seconds}) w.put(v);
  w.put<std::int32_t>(run.probes);
  w.put(run.probe_seconds);
  w.put<std::int32_t>(run.checkpoints);
  w.put(run.checkpoint_seconds);
  w.put_vector(run.slice_reference);
  w.put(run.slice_box.lo);
  w.put(run.slice_box.hi);
  w.put_size(run.slice_files.size());
  for (const std::string& f : run.slice_files) w.put_string(f);
  w.put_size(run.outputs.size());
  for (const auto& [name, sum] : run.outputs) {
    w.put_string(name);
    w.put(sum);
  }
  w.put_size(run.rows.size());
  for (const StageRow& row : run.rows) put_row(w, row);
  w.put_bytes(path_state);
  w.put_bytes(snapshot.bytes);
  w.put(common::fnv1a(common::kStoredHashBasis, out.data(), out.size()));
  return out;
}

// Throws dem::SnapshotError saying what is wrong.
Checkpoint decode_checkpoint(const std::vector<unsigned char>& bytes) {
  if (bytes.size() < kCheckpointMagicSize + sizeof(std::uint64_t) ||
      std::memcmp(bytes.data(), kCheckpointMagic, kCheckpointMagicSize) != 0)
    throw dem::SnapshotError("not a grainwave case checkpoint (bad magic bytes)");
  const std::size_t body = bytes.size() - sizeof(std::uint64_t);
  std::uint64_t checksum;
  std::memcpy(&checksum, bytes.data() + body, sizeof checksum);
  if (checksum != common::fnv1a(common::kStoredHashBasis, bytes.data(), body))
    throw dem::SnapshotError("checksum mismatch: the file is truncated or corrupt");
  common::ByteReader r(bytes.data() + kCheckpointMagicSize, body - kCheckpointMagicSize);
  const auto version = r.get<std::uint32_t>();
  if (version != kCheckpointVersion)
    throw dem::SnapshotError(fmt::format("checkpoint format version {}; this build reads {}",
                                         version, kCheckpointVersion));
  Checkpoint c;
  c.identity.config_key = r.get_string();
  c.identity.initial_state = r.get<std::uint64_t>();
  c.identity.model = r.get<std::uint64_t>();
  c.identity.build = r.get_string();
  RunnerState& run = c.runner;
  run.specimen_from_cache = r.get_bool();
  for (double* v : {&run.genesis_seconds, &run.path_seconds, &run.total_seconds})
    *v = r.get<double>();
  run.probes = r.get<std::int32_t>();
  run.probe_seconds = r.get<double>();
  run.checkpoints = r.get<std::int32_t>();
  run.checkpoint_seconds = r.get<double>();
  run.slice_reference = r.get_vector<dem::Vec3>();
  run.slice_box.lo = r.get<dem::Vec3>();
  run.slice_box.hi = r.get<dem::Vec3>();
  run.slice_files.resize(r.get_size(8));
  for (std::string& f : run.slice_files) f = r.get_string();
  run.outputs.resize(r.get_size(16));
  for (auto& [name, sum] : run.outputs) {
    name = r.get_string();
    sum = r.get<std::uint64_t>();
  }
  run.rows.resize(r.get_size(64));
  for (StageRow& row : run.rows) row = get_row(r);
  c.path_state = r.get_bytes();
  c.snapshot.bytes = r.get_bytes();
  if (r.remaining() != 0) throw dem::SnapshotError("trailing data (corrupt)");
  return c;
}

std::vector<unsigned char> read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw dem::SnapshotError("cannot open it");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Why a checkpoint cannot continue this run, or empty.
std::string identity_mismatch(const CheckpointIdentity& found, const CheckpointIdentity& want) {
  if (found.config_key != want.config_key) return "it is of another case configuration";
  if (found.initial_state != want.initial_state || found.model != want.model)
    return "it is of another specimen, bonding or contact law (the initial engine state differs)";
  if (found.build != want.build)
    return "it was written by " + found.build + ", this is " + want.build;
  return {};
}

std::uint64_t file_checksum(const std::filesystem::path& file) {
  const std::vector<unsigned char> bytes = read_bytes(file);
  return common::fnv1a(common::kStoredHashBasis, bytes.data(), bytes.size());
}

// What a resume would lack: the first output of the earlier sessions that is gone or changed.
std::string missing_or_changed_output(const RunnerState& run, const std::filesystem::path& out) {
  for (const auto& [name, sum] : run.outputs) {
    const std::filesystem::path file = out / name;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) return name + " is missing";
    if (file_checksum(file) != sum) return name + " has changed since it was written";
  }
  return {};
}

// A fresh start in a folder that holds an earlier run's results: those (only the files this
// runner writes, never anything else) are removed, so that no trace or strain slice of the earlier
// run is left beside the new one. Returns how many entries were removed.
// The files a completed case ends with besides summary.json (the traces and strain slices are
// written while the path runs).
const std::array<const char*, 5> kEndFiles{"stages.csv", columns::kPicksFile, "record.csv",
                                           "cracks.vtu", kFinalStateFile};

int remove_earlier_outputs(const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  std::vector<std::string> files(kEndFiles.begin(), kEndFiles.end());
  // ratios.csv: grainwave run's; the .pvd files: the ParaView series (its .vtu in a folder)
  files.insert(files.end(), {"summary.json", "ratios.csv", kParticlesPvd, kContactsPvd});
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(out, ec)) {
    const std::string name = entry.path().filename().string();
    const bool slice =
        name.starts_with("strain_slice_") && (name.ends_with(".csv") || name.ends_with(".vtu"));
    // The elastic control's folder cleans itself when the control starts afresh.
    const bool folder = (name == "traces" || name == kParaviewFolder) && entry.is_directory();
    if (folder)
      fs::remove_all(entry.path(), ec);
    else if (slice || std::find(files.begin(), files.end(), name) != files.end())
      fs::remove(entry.path(), ec);
    else
      continue;
    ++removed;
  }
  return removed;
}

// The stages of `rows` that have ParaView files, with their times (s).
std::vector<ParaviewStage> paraview_stages(const std::vector<StageRow>& rows,
                                           const std::vector<dem::Sample>& record, int every) {
  std::vector<ParaviewStage> out;
  for (const StageRow& row : rows)
    if (paraview_stage(every, row.event.stage, row.event.segment_end))
      out.push_back({row.event.stage, record[row.event.sample].time});
  return out;
}

// Leftovers of checkpoint writes that were killed before their rename.
void remove_checkpoint_temporaries(const std::filesystem::path& out) {
  const std::string prefix = checkpoint_file(out).filename().string() + ".tmp.";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(out, ec))
    if (entry.path().filename().string().starts_with(prefix))
      std::filesystem::remove(entry.path(), ec);
}

}  // namespace

std::filesystem::path checkpoint_file(const std::filesystem::path& out) {
  return out / "checkpoint.bin";
}

dem::Simulation case_simulation(const dem::Specimen& specimen, const CaseSpec& spec, int threads,
                                int* bonds) {
  double r_min = std::numeric_limits<double>::infinity();
  for (double r : specimen.radius) r_min = std::min(r_min, r);
  // A negative gap tolerance bonds nothing: the law's unbonded pack.
  const double gap = spec.bond_pairs ? spec.bond_gap_tolerance * r_min : -1.0;
  dem::Simulation sim =
      dem::make_bonded_simulation(specimen, spec.pair_law, spec.wall_law, gap, bonds);
  sim.set_threads(threads);
  sim.controls().local_damping = spec.local_damping;
  sim.controls().track_energy = false;
  sim.controls().density_scaling = spec.density_scaling;
  sim.controls().scaled_timestep = spec.density_scaling ? spec.scaled_timestep : 0.0;
  return sim;
}

nlohmann::json run_case(const CaseSpec& spec, const RunOptions& options) {
  namespace fs = std::filesystem;
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  auto log = [&](const std::string& m) {
    if (options.log) options.log(m);
  };
  auto announce = [&](const std::string& m) {
    if (options.announce)
      options.announce(m);
    else
      log(m);
  };
  const bool checkpoints = !options.config_key.empty();
  if (options.resume && !checkpoints)
    throw std::invalid_argument("run_case: resume needs RunOptions::config_key");
  const fs::path checkpoint = checkpoint_file(options.out);

  // --- specimen ------------------------------------------------------------------------------
  dem::Specimen specimen;
  bool generated = false;
  if (spec.source == CaseSpec::Source::generate) {
    dem::GenesisParams g = spec.genesis;
    g.threads = options.threads;
    g.progress = log;
    specimen = cached_specimen(options.cache, spec.specimen_hash, spec.specimen_description, g,
                               &generated, announce);
    log(generated ? "specimen generated and cached" : "specimen from the cache");
    specimen.platens = spec.platens;
  } else {
    specimen = import_specimen(spec);
  }
  RunnerState run;
  run.specimen_from_cache = spec.source == CaseSpec::Source::generate && !generated;
  run.genesis_seconds = seconds_since(started);

  double r_sum = 0.0, solid = 0.0;
  for (double r : specimen.radius) {
    r_sum += r;
    solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  int bonds = 0;
  dem::Simulation sim = case_simulation(specimen, spec, options.threads, &bonds);
  log("bonded " + std::to_string(bonds) + " pairs; running the path");

  // --- path ----------------------------------------------------------------------------------
  std::filesystem::create_directories(options.out);
  // Fig 16: the local volumetric strain of each segment in the mid ZOX slice, relative to the
  // segment's start (reference positions and box taken there).
  run.slice_reference = dem::positions_by_id(sim);
  run.slice_box = sim.wall_box();
  const double slice_radius = spec.strain_slice_radius_diameters * dem::mean_diameter(sim);
  // The interior strain gauge (dem/strain_gauge.hpp): the strain the moduli are fitted on by
  // default; recorded beside the plate strains whenever the interior is large enough.
  dem::PathControls controls = spec.path_controls;
  const double gauge_margin = spec.gauge_margin_diameters * dem::mean_diameter(sim);
  const bool interior = spec.strain_measure == CaseSpec::StrainMeasure::interior;
  try {
    (void)dem::StrainGauge(sim, gauge_margin);  // does the specimen have such an interior?
    controls.gauge_margin = gauge_margin;
  } catch (const std::invalid_argument& e) {
    if (interior)
      throw ConfigError(spec.file, spec.strain_measure_line, "numerics.strain_measure",
                        std::string(e.what()) +
                            (spec.strain_measure_given
                                 ? " (allowed: interior, plates)"
                                 : "; interior is the default: set `numerics: {strain_measure: "
                                   "plates}` to fit the moduli on the plates' strain (allowed: "
                                   "interior, plates)"));
    // plates: a specimen without an interior records the plates' strain only (gauge columns NaN)
  }
  dem::StressPath path(spec.segments, spec.stages, controls);
  DynamicProbeOptions probe_options = spec.probe;
  probe_options.grain_speed = grain_speed(spec.pair_law, specimen.density);
  refuse_unresolvable_frequency(spec, probe_options.grain_speed, dem::mean_diameter(sim));

  // --- resume --------------------------------------------------------------------------------
  const CheckpointIdentity identity{
      options.config_key, sim.state_hash(), sim.model().hash(),
      fmt::format("grainwave {} ({})", GRAINWAVE_VERSION_STRING, git_commit())};
  bool resumed = false;
  if (checkpoints && fs::exists(checkpoint)) {
    const std::string fresh = fmt::format("case {} starts from the first stage", spec.name);
    if (!options.resume) {
      announce(fmt::format("checkpoint {} of an earlier run is not used without --resume; {}",
                           checkpoint.string(), fresh));
    } else {
      try {
        Checkpoint c = decode_checkpoint(read_bytes(checkpoint));
        std::string why = identity_mismatch(c.identity, identity);
        if (const std::string lack = missing_or_changed_output(c.runner, options.out);
            why.empty() && !lack.empty())
          why = "an output of the earlier run it relies on, " + lack;
        if (!why.empty()) {
          announce(
              fmt::format("checkpoint {} is not used: {}; {}", checkpoint.string(), why, fresh));
        } else {
          // Restored into copies first: an error leaves this run's fresh start untouched.
          dem::StressPath restored_path = path;
          restored_path.restore_state(c.path_state);
          for (const StageRow& row : c.runner.rows)
            if (row.event.segment < 0 ||
                row.event.segment >= static_cast<int>(restored_path.segments().size()) ||
                row.event.sample >= restored_path.record().size())
              throw dem::SnapshotError("stage rows do not match the stress path");
          if (c.runner.slice_reference.size() != sim.size())
            throw dem::SnapshotError("strain-slice reference of another specimen");
          sim.restore(c.snapshot);
          path = std::move(restored_path);
          run = std::move(c.runner);
          for (StageRow& row : run.rows)
            row.event.segment_spec = &path.segments()[row.event.segment];
          resumed = true;
          announce(fmt::format("resumed at stage {} of case {} (checkpoint {})", path.next_stage(),
                               spec.name, checkpoint.string()));
        }
      } catch (const std::exception& e) {
        announce(fmt::format("checkpoint {} is unreadable ({}); {}", checkpoint.string(), e.what(),
                             fresh));
      }
    }
  } else if (options.resume) {
    log(fmt::format("no checkpoint in {}: case {} starts from the first stage",
                    options.out.string(), spec.name));
  }
  if (!resumed)
    if (const int n = remove_earlier_outputs(options.out); n > 0)
      announce(fmt::format("{}: removed {} results of an earlier run (this one starts afresh)",
                           options.out.string(), n));
  // Wall times of earlier sessions (a resumed case) plus this one's.
  const auto path_started = Clock::now();
  const double path_seconds_before = run.path_seconds, total_seconds_before = run.total_seconds;
  auto path_seconds = [&] { return path_seconds_before + seconds_since(path_started); };
  auto total_seconds = [&] { return total_seconds_before + seconds_since(started); };

  auto on_stage = [&](dem::Simulation& s, const dem::StageEvent& ev) {
    StageRow row;
    row.event = ev;
    row.internal_normal = s.love_weber_stress().diagonal();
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
      const InteriorPacking interior = measure_interior(s, margin);
      row.interior_porosity = interior.porosity;
      row.interior_coordination = interior.coordination;
      row.affine_bulk = interior.affine.bulk_modulus;
      row.affine_shear = interior.affine.shear_modulus;
    } else {
      row.interior_porosity = row.interior_coordination = kNaN;
      row.affine_bulk = row.affine_shear = kNaN;
    }
    // The state at the stage, before a probe: ParaView's particles and contacts.
    const bool paraview = paraview_stage(spec.paraview_every, ev.stage, ev.segment_end);
    if (paraview)
      for (const std::string& name : write_paraview_stage(s, options.out, ev.stage))
        run.outputs.emplace_back(name, file_checksum(options.out / name));
    if (spec.probe_every > 0 && ev.segment >= spec.probe_from_segment &&
        (ev.stage % spec.probe_every == 0 || ev.segment_end)) {
      const auto probe_started = Clock::now();
      const DynamicMeasurement m = measure_dynamic(s, probe_options);
      row.probe_seconds = seconds_since(probe_started);
      run.probe_seconds += row.probe_seconds;
      ++run.probes;
      std::size_t record_steps = 0;
      for (const dem::ProbeTrace& t : m.probe.traces) record_steps += t.receiver.size();
      log(
          fmt::format("stage {}: probe {:.2f} s (settle {} steps, {} pulses, {} record steps, "
                      "dt {:.3g} s)",
                      ev.stage, row.probe_seconds, m.probe.settle_steps, m.probe.traces.size(),
                      record_steps, m.probe.timestep));
      if (spec.write_probe_traces) {
        const dem::Vec3 stress = path.record()[ev.sample].stress;
        for (const fs::path& file :
             write_traces(m, options.out, fmt::format("stage{:03d}", ev.stage),
                          {stress[0], stress[1], stress[2]}))
          run.outputs.emplace_back(fs::relative(file, options.out).string(), file_checksum(file));
      }
      row.probed = true;
      row.moduli = m.moduli;
      row.probe_cells = probe_cells(m, spec);
      for (auto& cell : probe_regime_cells(m, spec, dem::mean_diameter(s)))
        row.probe_cells.push_back(std::move(cell));
      row.picks = pick_records(m);
      // A specimen a few diameters wide has no interior beyond the clamped layer: no columns.
      const std::string unfit =
          spec.elastic_tangent ? dem::elastic_stiffness_unfit(s, spec.stiffness) : "";
      if (!unfit.empty()) log(fmt::format("stage {}: no elastic tangent ({})", ev.stage, unfit));
      if (spec.elastic_tangent && unfit.empty()) {
        const auto tangent_started = Clock::now();
        const dem::ElasticStiffness c = dem::elastic_stiffness(s, spec.stiffness);
        const double seconds = seconds_since(tangent_started);
        log(fmt::format(
            "stage {}: elastic tangent {:.2f} s ({} relaxation steps, force ratio "
            "{:.2g}{})",
            ev.stage, seconds, c.relax_steps, c.force_ratio, c.converged ? "" : ", not converged"));
        const auto cells = elastic_cells(c, primary_axis(spec.probe.probe.axes), seconds);
        row.probe_cells.insert(row.probe_cells.end(), cells.begin(), cells.end());
      }
    }
    if (ev.segment_end && spec.strain_slice_nx > 0) {
      const dem::StrainSlice slice =
          dem::local_strain_slice(run.slice_reference, s,
                                  dem::zox_mid_slice(run.slice_box, spec.strain_slice_nx,
                                                     spec.strain_slice_nz, slice_radius));
      const std::string stem = fmt::format("strain_slice_{}_{}", ev.segment, ev.segment_spec->name);
      dem::write_strain_slice_vtu(slice, options.out / (stem + ".vtu"));
      dem::write_strain_slice_csv(slice, options.out / (stem + ".csv"));
      run.slice_files.push_back(stem + ".csv");
      for (const char* ext : {".vtu", ".csv"})
        run.outputs.emplace_back(stem + ext, file_checksum(options.out / (stem + ext)));
      run.slice_reference = dem::positions_by_id(s);
      run.slice_box = s.wall_box();
    }
    run.rows.push_back(std::move(row));
    if (paraview)
      write_paraview_series(options.out,
                            paraview_stages(run.rows, path.record(), spec.paraview_every));
    log("stage " + std::to_string(ev.stage) + " (" + ev.segment_spec->name + ")");
  };
  // After each stage: the checkpoint of everything so far, replacing the previous one.
  auto after_stage = [&](dem::Simulation& s) {
    const int stage = path.next_stage() - 1;
    if (checkpoints) {
      const auto write_started = Clock::now();
      ++run.checkpoints;
      run.path_seconds = path_seconds();
      run.total_seconds = total_seconds();
      const std::vector<unsigned char> bytes =
          encode_checkpoint(identity, run, path.save_state(), s.snapshot());
      common::write_file_atomically(
          checkpoint, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
      const double write_seconds = seconds_since(write_started);
      run.checkpoint_seconds += write_seconds;
      log(fmt::format("stage {}: checkpoint {:.2f} MB in {:.3f} s", stage, bytes.size() / 1e6,
                      write_seconds));
    }
    if (stage == options.stop_after_stage)
      throw CaseInterrupted(
          fmt::format("case {} stopped after stage {} (stop_after_stage){}", spec.name, stage,
                      checkpoints ? "; continue it with resume" : ""),
          stage);
  };
  // A numerical failure ends the path, not the results: the stages measured up to it are
  // written (summary.json says where it failed), then the failure is rethrown and the checkpoint
  // kept.
  std::optional<dem::SimulationFailure> failure;
  try {
    if (resumed)
      path.resume(sim, on_stage, after_stage);
    else
      path.run(sim, on_stage, after_stage);
  } catch (const dem::SimulationFailure& e) {
    failure = e;
    announce(fmt::format("case {} failed: {}; writing the {} stages measured before it", spec.name,
                         e.what(), run.rows.size()));
  }
  const double path_wall_seconds = path_seconds();
  const std::vector<StageRow>& rows = run.rows;

  // --- moduli --------------------------------------------------------------------------------
  const auto& rec = path.record();
  const std::size_t n = rec.size();
  std::vector<double> ex(n), ey(n), ez(n), ev(n), eh(n), sx(n), sy(n), sz(n), sm(n), sh(n);
  // The measured strain: the interior gauge's or the plates' (numerics.strain_measure).
  const auto measured = [&](const dem::Sample& s) -> const dem::Vec3& {
    return interior ? s.gauge_strain : s.strain;
  };
  for (std::size_t i = 0; i < n; ++i) {
    ex[i] = measured(rec[i])[0];
    ey[i] = measured(rec[i])[1];
    ez[i] = measured(rec[i])[2];
    ev[i] = ex[i] + ey[i] + ez[i];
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
                         row.internal_normal[0] / kMPa,
                         row.internal_normal[1] / kMPa,
                         row.internal_normal[2] / kMPa,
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
                         rec[i].gauge_strain[2]});
    std::vector<std::pair<std::string, double>> dyn;
    if (row.probed) {
      DynamicMeasurement moduli;
      moduli.moduli = row.moduli;
      dyn = dynamic_stage_values(moduli, primary, spec.reference_picker,
                                 std::isfinite(K) ? std::optional<double>(K * kGPa) : std::nullopt);
      dyn.insert(dyn.end(), row.probe_cells.begin(), row.probe_cells.end());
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
  StageTable record({c::kTime, c::kStep, c::kSegment, c::kSigmaX, c::kSigmaY, c::kSigmaZ, c::kEpsX,
                     c::kEpsY, c::kEpsZ, "branch", c::kEpsXPlates, c::kEpsYPlates, c::kEpsZPlates,
                     c::kEpsXInterior, c::kEpsYInterior, c::kEpsZInterior});
  for (std::size_t i = 0; i < n; ++i)
    record.add_row({rec[i].time, double(rec[i].step), double(rec[i].segment), sx[i] / kMPa,
                    sy[i] / kMPa, sz[i] / kMPa, ex[i], ey[i], ez[i], double(rec[i].branch),
                    rec[i].strain[0], rec[i].strain[1], rec[i].strain[2], rec[i].gauge_strain[0],
                    rec[i].gauge_strain[1], rec[i].gauge_strain[2]});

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
        {"end_strain", {measured(b)[0], measured(b)[1], measured(b)[2]}}};
    if (!stress_axis(seg, seg.drive_axis)) {
      j["peak_differential_stress_MPa"] = su.peak_differential_stress / kMPa;
      // A maximum on the segment's last sample is no peak: the curve was still rising.
      j["peak_reached"] = su.peak_sample < su.last_sample;
      j["peak_axial_stress_MPa"] = rec[su.peak_sample].stress[seg.drive_axis] / kMPa;
      j["peak_axial_strain"] =
          measured(rec[su.peak_sample])[seg.drive_axis] - measured(a)[seg.drive_axis];
      if (stress_axis(seg, 0) && stress_axis(seg, 1) && seg.drive_axis == 2 && seg.cycles.empty()) {
        const std::size_t f = su.first_sample, l = su.last_sample + 1;
        std::vector<double> z(ez.begin() + f, ez.begin() + l), h(eh.begin() + f, eh.begin() + l),
            s(sz.begin() + f, sz.begin() + l);
        try {
          const TriaxialSummary t = summarize_triaxial(z, h, s, seg.axes[0].stress, w);
          j["E50_GPa"] = t.e50 / kGPa;
          j["nu50"] = t.nu50;
          j["eps_z50"] = t.eps_z50 - measured(a)[2];
        } catch (const std::exception& e) {
          j["E50_error"] = e.what();
        }
      }
    }
    segments.push_back(j);
  }
  const dem::GenesisStats& st = specimen.stats;
  nlohmann::json summary = {
      {"schema_version", kResultsSchemaVersion},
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
        {"platens", specimen.platens == dem::PlatenPlacement::box ? "box" : "touching"},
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
      {"bonds_at_end", dem::count_bonds(sim).bonded},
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
      {"path_seconds", path_wall_seconds},
      {"total_seconds", total_seconds()}};

  if (failure) summary["failure"] = failure->what();
  std::filesystem::create_directories(options.out);
  table.write(options.out / "stages.csv");
  write_picks(rows, options.out / c::kPicksFile);
  record.write(options.out / "record.csv");
  dem::write_cracks_vtu(sim.crack_log(), (options.out / "cracks.vtu").string());
  // The end state, for `grainwave export` and for inspection (dem/snapshot.cpp).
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
  if (failure) throw *failure;
  // Completed: the results are all written, the checkpoint is no longer needed.
  if (checkpoints) {
    std::error_code ec;
    fs::remove(checkpoint, ec);
    remove_checkpoint_temporaries(options.out);
  }
  return summary;
}

}  // namespace grainwave::verification
