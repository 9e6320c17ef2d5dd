#pragma once
// The parts of a case run that its files share (internal to verification): what the runner keeps
// of each stage and between sessions, the checkpoint and the outputs' bookkeeping
// (verification/case_checkpoint.cpp), a probe's stages.csv and picks.csv cells
// (verification/case_stage_cells.cpp), and the results written at the end
// (verification/case_results.cpp). verification/case_runner.cpp runs the case with them.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/nan.hpp"
#include "dem/engine/simulation.hpp"
#include "lab/elastic_stiffness.hpp"
#include "lab/stress_path.hpp"
#include "results/stage_columns.hpp"
#include "verification/case_runner.hpp"
#include "verification/dynamic_probe.hpp"
#include "verification/paraview_output.hpp"

namespace grainwave::verification::case_parts {

inline constexpr double kMPa = 1e6, kGPa = 1e9;
inline constexpr const char* kAxisNames[] = {"x", "y", "z"};

// The files a completed case ends with besides summary.json (the traces and strain slices are
// written while the path runs).
inline constexpr std::array<const char*, 5> kEndFiles{"stages.csv", results::columns::kPicksFile,
                                                      "record.csv", "cracks.vtu", kFinalStateFile};

// One pick of a probe, judged (picks.csv).
struct PickRecord {
  std::int32_t axis = 2, polarization = 2, method = 0;
  double velocity = kNaN, travel_time = kNaN, quality = 0.0;
  std::uint32_t reasons = 0;
};

// What the end of the run needs of a stage: plain values (a checkpoint carries them).
struct StageRow {
  lab::StageEvent event;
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

// The specimen's solid volume Σ 4/3 π r³ (m³).
inline double solid_volume(const std::vector<double>& radius) {
  double solid = 0.0;
  for (double r : radius) solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return solid;
}

// ---- stage cells (verification/case_stage_cells.cpp) ----------------------------------------

// The axis whose Vp, Vs and moduli fill the main dynamic columns: z (the paper's) if probed.
inline int primary_axis(const std::vector<int>& axes) {
  return std::find(axes.begin(), axes.end(), 2) != axes.end() ? 2 : axes.front();
}
std::vector<PickRecord> pick_records(const DynamicMeasurement& m);
void write_picks(const std::vector<StageRow>& rows, const std::filesystem::path& file);
std::vector<std::pair<std::string, double>> probe_cells(const DynamicMeasurement& m,
                                                        const CaseSpec& spec);
std::vector<std::pair<std::string, double>> probe_regime_cells(const DynamicMeasurement& m,
                                                               const CaseSpec& spec,
                                                               double mean_diameter);
std::vector<std::pair<std::string, double>> elastic_cells(const lab::ElasticStiffness& c,
                                                          int primary, double seconds);

// ---- checkpoint and outputs (verification/case_checkpoint.cpp) ------------------------------

std::vector<unsigned char> encode_checkpoint(const CheckpointIdentity& id, const RunnerState& run,
                                             const std::vector<unsigned char>& path_state,
                                             const dem::Snapshot& snapshot);
Checkpoint decode_checkpoint(const std::vector<unsigned char>& bytes);
std::vector<unsigned char> read_bytes(const std::filesystem::path& file);
// Why a checkpoint of `found` cannot continue a run of `want` (empty: it can).
std::string identity_mismatch(const CheckpointIdentity& found, const CheckpointIdentity& want);
std::uint64_t file_checksum(const std::filesystem::path& file);
// What a resume would lack: the first output of the earlier sessions that is gone or changed.
std::string missing_or_changed_output(const RunnerState& run, const std::filesystem::path& out);
// A fresh start in a folder that holds an earlier run's results: those (only the files this
// runner writes, never anything else) are removed, so that no trace or strain slice of the earlier
// run is left beside the new one. Returns how many entries were removed.
int remove_earlier_outputs(const std::filesystem::path& out);
// The stages of `rows` that have ParaView files, with their times (s).
std::vector<ParaviewStage> paraview_stages(const std::vector<StageRow>& rows,
                                           const std::vector<lab::Sample>& record, int every);
// Leftovers of checkpoint writes that were killed before their rename.
void remove_checkpoint_temporaries(const std::filesystem::path& out);

// ---- results (verification/case_results.cpp) -----------------------------------------------

// What the end of a case has to write from.
struct CaseEnd {
  const CaseSpec& spec;
  const RunOptions& options;
  const lab::Specimen& specimen;
  dem::Simulation& sim;
  const lab::StressPath& path;
  const RunnerState& run;
  int bonds;
  bool interior;        // moduli on the interior gauge's strain (else the plates')
  double gauge_margin;  // m
  double path_wall_seconds;
  std::function<double()> total_seconds;
  const std::optional<dem::SimulationFailure>& failure;
};

// Writes stages.csv, picks.csv, record.csv, cracks.vtu, the final state and (last) summary.json
// into options.out; returns the summary.
nlohmann::json write_case_results(const CaseEnd& end);

}  // namespace grainwave::verification::case_parts
