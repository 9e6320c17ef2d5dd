// A case's checkpoint (encode/decode) and the bookkeeping of its outputs
// (verification/case_run_parts.hpp).
#include <algorithm>
#include <array>
#include <fstream>
#include <iterator>

#include "common/hash.hpp"
#include "dem/engine/byte_stream_vec3.hpp"
#include "verification/case_run_parts.hpp"

namespace grainwave::verification::case_parts {

namespace {

// ---- checkpoints ----------------------------------------------------------------------------
//
// DIR/checkpoint.bin: "GRAINWAVE-CASE-CHECKPOINT" | u32 format version | identity (config key,
// initial state hash, build) | the runner's state | the path's state (StressPath::save_state) |
// the engine snapshot | u64 FNV-1a of every byte before it.

constexpr char kCheckpointMagic[] = "GRAINWAVE-CASE-CHECKPOINT";
constexpr std::size_t kCheckpointMagicSize = sizeof(kCheckpointMagic) - 1;
// 1: the first layout. 2: stage rows carry their picks' verdicts (PickRecord).
constexpr std::uint32_t kCheckpointVersion = 3;  // 3: the outputs written so far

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

}  // namespace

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
                                           const std::vector<lab::Sample>& record, int every) {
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

}  // namespace grainwave::verification::case_parts
