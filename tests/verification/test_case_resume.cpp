// Stage checkpoints of run_case (verification/case_runner.hpp): a case stopped after a stage and
// resumed — at a segment's end, after a probed stage and after an unprobed one — writes the same
// stages.csv, record.csv, traces, strain slices, cracks.vtu and summary.json (wall times aside),
// ending on the same engine state, as the uninterrupted run; the checkpoint is gone once the case
// completes. A checkpoint of another configuration or specimen, a corrupt one, and one found
// without resume are reported, naming the file, and the case starts from its first stage.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "results/results_folder.hpp"
#include "results/stage_columns.hpp"
#include "verification/case_file.hpp"
#include "verification/case_runner.hpp"
#include "verification/config.hpp"

namespace gv = grainwave::verification;
namespace fs = std::filesystem;

namespace {

// 200 elements: a hydrostatic approach to 5 MPa (11 stages), then axial loading with an
// unload–reload cycle (4 stages), probed at every second stage of the loading and at its end.
const char* kCase = R"(name: resume-test
specimen: {count: 200, porosity: 0.46, seed: 1, genesis: {unbalanced_force_ratio: 0.02}}
law: {name: li-fjaer}
path: {type: triaxial, stress: 5 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
       until_strain: 0.004, cycles: [{at_strain: 0.002, unload_by: 2 MPa}]}
stages: {every_strain: 0.001}
numerics: {scaled_timestep: 1 us, moduli_strain_window: 0.0005, strain_measure: plates}
probes: {every: 2, from_segment: 1, axes: z}
strain_slice: {nx: 6, nz: 10}
)";

gv::CaseSpec case_spec(const std::string& text = kCase) {
  return gv::read_case(gv::ConfigSection::load_string(text, "resume-test.yaml"));
}

// A folder of the running test's own (ctest runs the tests of this file in parallel processes),
// emptied at its first use.
const fs::path& root() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() /
                       (std::string("grainwave-test-case-resume-") +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(d);
    return d;
  }();
  return dir;
}

struct Messages {
  std::vector<std::string> lines;
  bool contains(const std::string& a, const std::string& b = "") const {
    for (const std::string& l : lines)
      if (l.find(a) != std::string::npos && l.find(b) != std::string::npos) return true;
    return false;
  }
};

gv::RunOptions options(const fs::path& out, Messages* messages = nullptr) {
  gv::RunOptions o;
  o.out = out;
  o.cache = root() / "cache";
  o.threads = 1;
  o.config_key = "resume-test-key";
  if (messages) o.announce = [messages](const std::string& m) { messages->lines.push_back(m); };
  return o;
}

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  EXPECT_TRUE(in.good()) << file;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The summary without its wall times.
nlohmann::json without_wall_times(nlohmann::json j) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto& [key, value] : j.items())
      if (key.find("seconds") == std::string::npos) out[key] = without_wall_times(value);
    return out;
  }
  if (j.is_array())
    for (auto& v : j) v = without_wall_times(v);
  return j;
}

// stages.csv cell by cell as text, the probe's wall time column aside.
void expect_same_stages(const fs::path& a, const fs::path& b) {
  std::ifstream fa(a), fb(b);
  std::string la, lb;
  std::getline(fa, la);
  std::getline(fb, lb);
  ASSERT_EQ(la, lb) << "columns";
  std::vector<std::string> names;
  for (std::size_t p = 0, q; p <= la.size(); p = q + 1) {
    q = std::min(la.find(',', p), la.size());
    names.push_back(la.substr(p, q - p));
  }
  int row = 0;
  while (std::getline(fa, la)) {
    ASSERT_TRUE(std::getline(fb, lb)) << "row " << row;
    std::size_t pa = 0, pb = 0;
    for (const std::string& name : names) {
      const std::size_t qa = std::min(la.find(',', pa), la.size()),
                        qb = std::min(lb.find(',', pb), lb.size());
      if (!grainwave::results::columns::is_wall_time(name)) {
        EXPECT_EQ(la.substr(pa, qa - pa), lb.substr(pb, qb - pb)) << "row " << row << " " << name;
      }
      pa = qa + 1;
      pb = qb + 1;
    }
    ++row;
  }
  EXPECT_FALSE(std::getline(fb, lb)) << "extra rows";
}

void flip_byte(const fs::path& file, std::size_t at) {
  std::string bytes = file_text(file);
  ASSERT_LT(at, bytes.size());
  bytes[at] = static_cast<char>(bytes[at] ^ 0x5a);
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

// Runs until CaseInterrupted; returns the stage it stopped after.
int run_interrupted(const gv::CaseSpec& spec, gv::RunOptions o, int stop_after) {
  o.stop_after_stage = stop_after;
  try {
    gv::run_case(spec, o);
  } catch (const gv::CaseInterrupted& e) {
    return e.stage;
  }
  ADD_FAILURE() << "the run did not stop after stage " << stop_after;
  return -1;
}

}  // namespace

TEST(CaseResume, StoppedAndResumedRunWritesTheUninterruptedResults) {
  const gv::CaseSpec spec = case_spec();
  const fs::path whole = root() / "whole", parts = root() / "parts";
  const nlohmann::json reference = gv::run_case(spec, options(whole));
  EXPECT_FALSE(fs::exists(gv::checkpoint_file(whole)));

  // Where to stop: the hydrostatic segment's last stage (the path between segments), a probed
  // stage of the loading (the engine restored from the probe's snapshot) and the unprobed one
  // after it.
  const grainwave::results::StageTable stages =
      grainwave::results::StageTable::read(whole / "stages.csv");
  const auto segment = stages.column("segment"), probe = stages.column("probe_wall_seconds");
  int segment_end = -1, probed = -1;
  for (std::size_t i = 0; i < stages.rows(); ++i) {
    if (segment[i] == 0.0) segment_end = int(i);
    if (probed < 0 && std::isfinite(probe[i])) probed = int(i);
  }
  ASSERT_GE(segment_end, 1);
  ASSERT_GT(probed, segment_end);
  ASSERT_LT(probed + 1, int(stages.rows()) - 1);
  ASSERT_FALSE(std::isfinite(probe[probed + 1]));

  Messages messages;
  EXPECT_EQ(run_interrupted(spec, options(parts, &messages), segment_end), segment_end);
  EXPECT_TRUE(fs::exists(gv::checkpoint_file(parts)));  // kept by the interrupted run
  gv::RunOptions resume = options(parts, &messages);
  resume.resume = true;
  EXPECT_EQ(run_interrupted(spec, resume, probed), probed);
  EXPECT_EQ(run_interrupted(spec, resume, probed + 1), probed + 1);
  const nlohmann::json resumed = gv::run_case(spec, resume);
  for (int k : {segment_end, probed, probed + 1})
    EXPECT_TRUE(messages.contains("resumed at stage " + std::to_string(k + 1) +
                                  " of case "
                                  "resume-test"))
        << k;
  EXPECT_FALSE(fs::exists(gv::checkpoint_file(parts)));  // removed once the case completed

  expect_same_stages(whole / "stages.csv", parts / "stages.csv");
  for (const fs::path& entry : fs::recursive_directory_iterator(whole)) {
    if (!fs::is_regular_file(entry) || entry.filename() == "stages.csv" ||
        entry.filename() == "summary.json")
      continue;
    const fs::path relative = fs::relative(entry, whole);
    EXPECT_EQ(file_text(entry), file_text(parts / relative)) << relative;
  }
  std::vector<fs::path> files;
  for (const fs::path& entry : fs::recursive_directory_iterator(parts)) files.push_back(entry);
  std::size_t whole_files = 0;
  for ([[maybe_unused]] const fs::path& entry : fs::recursive_directory_iterator(whole))
    ++whole_files;
  EXPECT_EQ(files.size(), whole_files);  // nothing more: no checkpoint or temporary left

  // The summary: equal but for wall times and the specimen's origin (the whole run generated it,
  // the interrupted one's first session read it from the cache, which the summary reports).
  EXPECT_FALSE(reference["specimen"]["from_cache"].get<bool>());
  EXPECT_TRUE(resumed["specimen"]["from_cache"].get<bool>());
  nlohmann::json a = without_wall_times(reference), b = without_wall_times(resumed);
  a["specimen"].erase("from_cache");
  b["specimen"].erase("from_cache");
  // stages.csv carries wall times (compared without them above): its size and checksum differ.
  for (nlohmann::json* j : {&a, &b})
    for (auto& output : (*j)["outputs"])
      if (output["file"] == "stages.csv") output = {{"file", "stages.csv"}};
  EXPECT_EQ(a, b) << a.dump(1) << "\n" << b.dump(1);
  EXPECT_EQ(reference["final_state_hash"], resumed["final_state_hash"]);
  EXPECT_EQ(resumed["checkpoints"]["count"].get<int>(), int(stages.rows()));
  EXPECT_GT(resumed["checkpoints"]["bytes_last"].get<double>(), 0.0);
  EXPECT_GT(resumed["probes"]["count"].get<int>(), 1);
}

TEST(CaseResume, CheckpointOfAnotherConfigurationOrSpecimenIsNotUsed) {
  const gv::CaseSpec spec = case_spec();
  const fs::path out = root() / "foreign";
  ASSERT_EQ(run_interrupted(spec, options(out), 1), 1);
  const std::string checkpoint = gv::checkpoint_file(out).string();
  const std::string saved = file_text(checkpoint);

  // Another configuration key: starts afresh (stops after stage 0, which a resumed run would
  // not pass through).
  Messages messages;
  gv::RunOptions o = options(out, &messages);
  o.resume = true;
  o.config_key = "another-key";
  EXPECT_EQ(run_interrupted(spec, o, 0), 0);
  EXPECT_TRUE(messages.contains(checkpoint, "another case configuration"));
  EXPECT_TRUE(messages.contains("starts from the first stage"));

  // The same key, another contact law parameter: the engine's model differs.
  std::ofstream(checkpoint, std::ios::binary | std::ios::trunc) << saved;
  std::string changed = kCase;
  changed.replace(changed.find("{name: li-fjaer}"), 16, "{name: li-fjaer, s_t: 6 MPa}");
  messages.lines.clear();
  o.config_key = options(out).config_key;
  EXPECT_EQ(run_interrupted(case_spec(changed), o, 0), 0);
  EXPECT_TRUE(messages.contains(checkpoint, "another specimen, bonding or contact law"));

  // Found without resume: not used, said so, replaced by this run's.
  std::ofstream(checkpoint, std::ios::binary | std::ios::trunc) << saved;
  messages.lines.clear();
  o.resume = false;
  EXPECT_EQ(run_interrupted(spec, o, 0), 0);
  EXPECT_TRUE(messages.contains(checkpoint, "not used without --resume"));
  EXPECT_NE(file_text(checkpoint), saved);

  // resume needs a configuration key.
  gv::RunOptions keyless = options(out);
  keyless.resume = true;
  keyless.config_key.clear();
  EXPECT_THROW(gv::run_case(spec, keyless), std::invalid_argument);
}

TEST(CaseResume, CorruptCheckpointIsReportedAndTheCaseStartsAfresh) {
  const gv::CaseSpec spec = case_spec();
  const fs::path out = root() / "corrupt";
  ASSERT_EQ(run_interrupted(spec, options(out), 1), 1);
  const fs::path checkpoint = gv::checkpoint_file(out);
  const std::string saved = file_text(checkpoint);
  Messages messages;
  gv::RunOptions o = options(out, &messages);
  o.resume = true;

  // One byte changed in the middle (engine snapshot), and the file cut short.
  flip_byte(checkpoint, saved.size() / 2);
  EXPECT_EQ(run_interrupted(spec, o, 0), 0);
  EXPECT_TRUE(messages.contains(checkpoint.string(), "unreadable (checksum mismatch"));
  std::ofstream(checkpoint, std::ios::binary | std::ios::trunc) << saved.substr(0, 1000);
  messages.lines.clear();
  EXPECT_EQ(run_interrupted(spec, o, 0), 0);
  EXPECT_TRUE(messages.contains(checkpoint.string(), "unreadable"));
  // Not a checkpoint at all.
  std::ofstream(checkpoint, std::ios::binary | std::ios::trunc) << "x y z r\n";
  messages.lines.clear();
  EXPECT_EQ(run_interrupted(spec, o, 0), 0);
  EXPECT_TRUE(messages.contains(checkpoint.string(), "not a grainwave case checkpoint"));
  // The fresh start left a sound checkpoint of its own stage 0, which resumes.
  messages.lines.clear();
  EXPECT_EQ(run_interrupted(spec, o, 1), 1);
  EXPECT_TRUE(messages.contains("resumed at stage 1 of case resume-test"));
}

// A resume relies on the files the earlier sessions wrote (issue 25: with them gone, --resume
// completed a folder that lacked them): a missing or changed one starts the case over, saying
// which; the fresh start removes what the earlier run left.
TEST(CaseResume, OutputsTheCheckpointReliesOnMustBeThereAndUnchanged) {
  const gv::CaseSpec spec = case_spec();
  const fs::path out = root() / "outputs";
  fs::remove_all(out);
  // Past the hydrostatic segment: its strain slice is written.
  ASSERT_GE(run_interrupted(spec, options(out), 3), 3);
  const fs::path slice = out / "strain_slice_0_hydrostatic.csv";
  ASSERT_TRUE(fs::exists(slice));
  Messages messages;
  gv::RunOptions o = options(out, &messages);
  o.resume = true;
  std::ofstream(slice, std::ios::app) << "edited\n";
  EXPECT_GE(run_interrupted(spec, o, 3), 3);
  EXPECT_TRUE(
      messages.contains("is not used: an output of the earlier run it relies on, "
                        "strain_slice_0_hydrostatic.csv has changed"));
  EXPECT_TRUE(messages.contains("removed", "results of an earlier run"));
  messages.lines.clear();
  fs::remove(slice);  // rewritten by the fresh start: now remove it
  ASSERT_GE(run_interrupted(spec, o, 4), 4);
  EXPECT_TRUE(messages.contains("strain_slice_0_hydrostatic.csv is missing"));
}
