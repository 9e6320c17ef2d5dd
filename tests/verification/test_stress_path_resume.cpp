// StressPath::save_state / restore_state / resume (lab/stress_path.hpp): a path stopped after a
// stage and continued in fresh objects from its saved state and an engine snapshot ends bitwise
// where the uninterrupted path ends — stopped at a segment's end, inside an unload–reload cycle
// and on a loading stage — with the same later stages. Corrupt or foreign states are refused.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "lab/genesis.hpp"
#include "lab/stress_path.hpp"

using namespace grainwave::dem;
using namespace grainwave::lab;

namespace {

const Specimen& specimen() {
  static const Specimen s = [] {
    GenesisParams p;
    p.count = 120;
    p.porosity = 0.45;
    p.seed = 3;
    p.threads = 1;
    p.floater_iterations = 0;
    p.unbalanced_force_ratio = 2e-2;
    return generate_specimen(p);
  }();
  return s;
}

Simulation bonded() {
  Simulation sim = make_bonded_simulation(specimen(), LawChoice<LiFjaerLaw>{},
                                          LawChoice<HertzMindlinLaw>{}, 1e-6 * 0.4e-3, nullptr);
  sim.set_threads(1);
  sim.controls().local_damping = 0.7;
  sim.controls().track_energy = false;
  sim.controls().density_scaling = true;
  sim.controls().scaled_timestep = 1e-6;
  return sim;
}

// Hydrostatic to 2 MPa, then axial loading with one unload–reload cycle; stages every 0.25 MPa
// of the stage stress, so that the cycle's unloading raises stages too. With an interior strain
// gauge (particles at least 0.3 mm inside the plates), whose reference the state must carry.
StressPath make_path() {
  auto segments = triaxial_path(2e6, 2e6 / 0.004, 0.2, 0.003);
  segments[1].cycles.push_back(Cycle{0.0015, kUnset, 1.0e6});
  PathControls controls;
  controls.gauge_margin = 0.3e-3;
  return StressPath(segments, StageRule{StageRule::Measure::stress, 0.25e6}, controls);
}

struct Interrupted {};

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

bool same(const Vec3& a, const Vec3& b) {
  return bits(a[0]) == bits(b[0]) && bits(a[1]) == bits(b[1]) && bits(a[2]) == bits(b[2]);
}

// Every field, bit for bit (the NaN targets of strain-controlled axes included).
void expect_same_record(const std::vector<Sample>& a, const std::vector<Sample>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(bits(a[i].time), bits(b[i].time)) << i;
    EXPECT_EQ(a[i].step, b[i].step) << i;
    EXPECT_TRUE(same(a[i].stress, b[i].stress)) << i;
    EXPECT_TRUE(same(a[i].strain, b[i].strain)) << i;
    EXPECT_TRUE(a[i].gauge_strain.allFinite()) << i;
    EXPECT_TRUE(same(a[i].gauge_strain, b[i].gauge_strain)) << i;
    EXPECT_TRUE(same(a[i].target, b[i].target)) << i;
    EXPECT_EQ(a[i].segment, b[i].segment) << i;
    EXPECT_EQ(a[i].branch, b[i].branch) << i;
  }
}

void expect_same_events(const std::vector<StageEvent>& a, const std::vector<StageEvent>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].stage, b[i].stage);
    EXPECT_EQ(a[i].segment, b[i].segment);
    EXPECT_EQ(a[i].sample, b[i].sample);
    EXPECT_EQ(bits(a[i].servo_error), bits(b[i].servo_error));
    EXPECT_EQ(a[i].segment_end, b[i].segment_end);
  }
}

struct Saved {
  std::vector<unsigned char> path_state;
  Snapshot snapshot;
};

// Runs the path from the start and saves it after `stage`.
Saved run_until(int stage) {
  Simulation sim = bonded();
  StressPath path = make_path();
  Saved saved;
  EXPECT_THROW(path.run(sim, {},
                        [&](Simulation& s) {
                          if (path.next_stage() - 1 != stage) return;
                          saved.path_state = path.save_state();
                          saved.snapshot = s.snapshot();
                          throw Interrupted{};
                        }),
               Interrupted);
  return saved;
}

}  // namespace

TEST(StressPathResume, ContinuesBitwiseFromASegmentEndACycleAndALoadingStage) {
  Simulation sim = bonded();
  StressPath reference = make_path();
  std::vector<StageEvent> events;
  std::vector<Branch> branch;  // of each stage's sample
  reference.run(sim, [&](Simulation&, const StageEvent& ev) {
    events.push_back(ev);
    branch.push_back(reference.record()[ev.sample].branch);
  });
  const std::uint64_t final_hash = sim.state_hash();
  ASSERT_EQ(reference.reversals().size(), 1u);
  ASSERT_EQ(reference.summaries().size(), 2u);

  int segment_end = -1, in_cycle = -1;
  for (const StageEvent& ev : events) {
    if (segment_end < 0 && ev.segment == 0 && ev.segment_end) segment_end = ev.stage;
    if (in_cycle < 0 && branch[ev.stage] != Branch::loading) in_cycle = ev.stage;
  }
  ASSERT_GE(segment_end, 0);
  ASSERT_GE(in_cycle, 0) << "no stage inside the unload-reload cycle";
  const int loading = events.back().stage - 1;
  ASSERT_EQ(branch[loading], Branch::loading);
  ASSERT_GT(loading, in_cycle);

  for (int stop : {segment_end, in_cycle, loading}) {
    SCOPED_TRACE(::testing::Message() << "stopped after stage " << stop);
    const Saved saved = run_until(stop);
    ASSERT_FALSE(saved.path_state.empty());
    // Fresh objects, as in a new process.
    Simulation resumed_sim = bonded();
    StressPath resumed = make_path();
    resumed.restore_state(saved.path_state);
    resumed_sim.restore(saved.snapshot);
    EXPECT_EQ(resumed.next_stage(), stop + 1);
    // Every saved field is restored: saving again gives the same bytes.
    EXPECT_EQ(resumed.save_state(), saved.path_state);
    std::vector<StageEvent> later;
    resumed.resume(resumed_sim, [&](Simulation&, const StageEvent& ev) { later.push_back(ev); });
    expect_same_events(later, std::vector<StageEvent>(events.begin() + stop + 1, events.end()));
    expect_same_record(resumed.record(), reference.record());
    ASSERT_EQ(resumed.reversals().size(), reference.reversals().size());
    const Reversal &a = resumed.reversals()[0], &b = reference.reversals()[0];
    EXPECT_EQ(a.unload_start, b.unload_start);
    EXPECT_EQ(a.reload_start, b.reload_start);
    EXPECT_EQ(a.reload_end, b.reload_end);
    ASSERT_EQ(resumed.summaries().size(), reference.summaries().size());
    for (std::size_t k = 0; k < reference.summaries().size(); ++k) {
      const SegmentSummary &x = resumed.summaries()[k], &y = reference.summaries()[k];
      EXPECT_EQ(x.first_sample, y.first_sample);
      EXPECT_EQ(x.last_sample, y.last_sample);
      EXPECT_EQ(x.peak_sample, y.peak_sample);
      EXPECT_EQ(x.steps, y.steps);
      EXPECT_EQ(bits(x.peak_differential_stress), bits(y.peak_differential_stress));
      EXPECT_EQ(bits(x.max_strain_rate), bits(y.max_strain_rate));
      EXPECT_EQ(bits(x.max_servo_error), bits(y.max_servo_error));
    }
    EXPECT_EQ(resumed_sim.state_hash(), final_hash);
  }
}

TEST(StressPathResume, RefusesCorruptOrForeignStatesAndResumeWithoutOne) {
  StressPath path = make_path();
  Simulation sim = bonded();
  EXPECT_THROW(path.resume(sim), std::logic_error);

  const Saved saved = run_until(0);
  std::vector<unsigned char> truncated(saved.path_state.begin(), saved.path_state.end() - 3);
  EXPECT_THROW(path.restore_state(truncated), SnapshotError);
  std::vector<unsigned char> longer = saved.path_state;
  longer.push_back(0);
  EXPECT_THROW(path.restore_state(longer), SnapshotError);
  // A path of another number of segments.
  StressPath other({hydrostatic_segment(2e6, 1e9)}, StageRule{});
  EXPECT_THROW(other.restore_state(saved.path_state), SnapshotError);
  // A refused state leaves the path as it was: still nothing to resume.
  EXPECT_THROW(path.resume(sim), std::logic_error);
  EXPECT_EQ(path.next_stage(), 0);
}
