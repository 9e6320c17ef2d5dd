// Laboratory stress paths on a small bonded specimen (docs/theory.md §6.4; paper §3, §5.1).
#include <gtest/gtest.h>

#include <cmath>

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
    // The literal genesis recipe (σ_0 alone, true masses: the genesis-v1 specimen these tests
    // were written on). On genesis-v2's denser 120-element packing one unbonded contact opens
    // between the 1 and 2 MPa stages (coordination 4.083 -> 4.067, back at or above 4.083 from
    // the next stage on), which the "never falls" check below counts as a fall.
    p.compaction_stress = 0.0;
    p.timestep_scale = 1.0;
    return generate_specimen(p);
  }();
  return s;
}

// The specimen bonded with the default Li–Fjær parameters, quasi-static controls.
Simulation bonded(int* bonds = nullptr) {
  Simulation sim = make_bonded_simulation(specimen(), LawChoice<LiFjaerLaw>{},
                                          LawChoice<HertzMindlinLaw>{}, 1e-6 * 0.4e-3, bonds);
  sim.set_threads(1);
  sim.controls().local_damping = 0.7;
  sim.controls().track_energy = false;
  sim.controls().density_scaling = true;
  sim.controls().scaled_timestep = 1e-6;
  return sim;
}

}  // namespace

TEST(StressPath, RejectsIncompleteSegments) {
  Segment s;
  s.name = "open-ended";
  s.axes = {AxisProgram::hold_stress(1e6), AxisProgram::hold_stress(1e6), AxisProgram::strain(0.1)};
  EXPECT_THROW(StressPath({s}, StageRule{}), std::invalid_argument);  // no stop criterion
  s.until_strain = 0.01;
  s.cycles.push_back(Cycle{});  // neither at_strain nor at_stress
  EXPECT_THROW(StressPath({s}, StageRule{}), std::invalid_argument);
  EXPECT_THROW(StressPath({}, StageRule{}), std::invalid_argument);
}

TEST(StressPath, InertialNumber) {
  // I = ε̇ d sqrt(ρ/P) (docs/theory.md §6.5).
  EXPECT_NEAR(inertial_number(0.2, 1e-3, 3310.0, 5e6), 0.2 * 1e-3 * std::sqrt(3310.0 / 5e6), 1e-18);
}

TEST(StressPath, HydrostaticTo15MPaBreaksNoBondAndCoordinationDoesNotFall) {
  int bonds = 0;
  Simulation sim = bonded(&bonds);
  ASSERT_GT(bonds, 100);
  StressPath path({hydrostatic_segment(15e6, 15e6 / 0.015)},
                  StageRule{StageRule::Measure::stress, 1e6});
  std::vector<double> coordination;
  std::vector<double> servo_error;
  path.run(sim, [&](Simulation& s, const StageEvent& ev) {
    coordination.push_back(contact_coordination(s));
    servo_error.push_back(ev.servo_error);
  });
  ASSERT_GE(coordination.size(), 14u);
  const Sample& end = path.record().back();
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(end.stress[a], 15e6, 0.005 * 15e6);
  // Paper §5.1: no bond breaks in the hydrostatic test to 15 MPa.
  EXPECT_EQ(count_bonds(sim).bonded, bonds);
  // Coordination rises slightly (§1.7), never falls (from the first loaded stage on).
  for (std::size_t i = 1; i < coordination.size(); ++i)
    EXPECT_GE(coordination[i], coordination[0] - 1e-12) << "stage " << i;
  // Servo holds the ramped stress within 1 % between stages once above 1 MPa.
  for (std::size_t i = 2; i < servo_error.size(); ++i) EXPECT_LT(servo_error[i], 0.01) << i;
  // Eq (16): plastic overlap has accrued in compression.
  EXPECT_GT(plastic_deformation_indicator(sim), 0.0);
}

TEST(StressPath, TriaxialHoldsConfinementAndPassesThePeak) {
  int bonds = 0;
  Simulation sim = bonded(&bonds);
  const double sigma_h = 2e6;
  StressPath path(triaxial_path(sigma_h, 2e6 / 0.004, 0.2, 0.03, 0.004),
                  StageRule{StageRule::Measure::strain, 1e-3});
  std::vector<StageEvent> stages;
  path.run(sim, [&](Simulation&, const StageEvent& ev) { stages.push_back(ev); });
  ASSERT_EQ(path.summaries().size(), 2u);
  const SegmentSummary& tri = path.summaries()[1];
  // The lateral plates hold σ_h within 1 % at every sample of the triaxial segment.
  for (std::size_t i = tri.first_sample + 1; i <= tri.last_sample; ++i) {
    EXPECT_NEAR(path.record()[i].stress[0], sigma_h, 0.01 * sigma_h) << i;
    EXPECT_NEAR(path.record()[i].stress[1], sigma_h, 0.01 * sigma_h) << i;
  }
  for (const StageEvent& ev : stages)
    if (ev.segment == 1) {
      EXPECT_LT(ev.servo_error, 0.01);
    }
  // A peak was found and passed by the stated strain.
  EXPECT_GT(tri.peak_differential_stress, 2e6);
  const double origin = path.record()[tri.first_sample].strain[2];
  const double peak_strain = path.record()[tri.peak_sample].strain[2];
  EXPECT_GE(path.record()[tri.last_sample].strain[2] - peak_strain, 0.004 - 1e-4);
  EXPECT_GT(peak_strain - origin, 0.0);
  EXPECT_LT(path.record()[tri.last_sample].stress[2], sigma_h + tri.peak_differential_stress);
  // Bonds broke on the way (the specimen failed), and the engine logged every failure (eq 9):
  // no bond forms after genesis, so the log holds initial − bonded cracks.
  EXPECT_GT(count_bonds(sim).broken_in_contact + count_bonds(sim).unbonded_in_contact, 0);
  EXPECT_EQ(sim.crack_log().size(), std::size_t(bonds - count_bonds(sim).bonded));
  EXPECT_EQ(sim.crack_log().counts().total(), sim.crack_log().size());
}

TEST(StressPath, UniaxialStrainKeepsLateralPlatesFixed) {
  Simulation sim = bonded();
  StressPath path(uniaxial_strain_path(1e6, 1e6 / 0.002, 0.2, 0.003),
                  StageRule{StageRule::Measure::strain, 1e-3});
  path.run(sim);
  const SegmentSummary& seg = path.summaries()[1];
  const Sample& start = path.record()[seg.first_sample];
  const Sample& end = path.record()[seg.last_sample];
  EXPECT_EQ(end.strain[0], start.strain[0]);
  EXPECT_EQ(end.strain[1], start.strain[1]);
  EXPECT_NEAR(end.strain[2] - start.strain[2], 0.003, 1e-4);
  // Lateral stress grows with the axial one (σ_h/σ_v between 0 and 1).
  EXPECT_GT(end.stress[0], start.stress[0]);
  EXPECT_LT(end.stress[0] - start.stress[0], end.stress[2] - start.stress[2]);
}

TEST(StressPath, UnloadingRightAfterReversalIsStifferThanLoading) {
  Simulation sim = bonded();
  auto segments = triaxial_path(2e6, 2e6 / 0.004, 0.2, 0.004);
  segments[1].cycles.push_back(Cycle{0.002, kUnset, 1.5e6});
  StressPath path(segments, StageRule{StageRule::Measure::strain, 1e-3});
  path.run(sim);
  ASSERT_EQ(path.reversals().size(), 1u);
  const Reversal& r = path.reversals()[0];
  const auto& rec = path.record();
  ASSERT_GT(r.reload_start, r.unload_start + 3);
  // Secant slopes of σ_z–ε_z over equal stress drops just before and just after the reversal.
  const double dsigma = 0.5e6;
  std::size_t before = r.unload_start, after = r.unload_start;
  while (before > 0 && rec[r.unload_start].stress[2] - rec[before].stress[2] < dsigma) --before;
  while (after < r.reload_start && rec[r.unload_start].stress[2] - rec[after].stress[2] < dsigma)
    ++after;
  const double loading = (rec[r.unload_start].stress[2] - rec[before].stress[2]) /
                         (rec[r.unload_start].strain[2] - rec[before].strain[2]);
  const double unloading = (rec[r.unload_start].stress[2] - rec[after].stress[2]) /
                           (rec[r.unload_start].strain[2] - rec[after].strain[2]);
  EXPECT_GT(loading, 0.0);
  EXPECT_GT(unloading, 1.05 * loading);
  // Reloading regains the reversal strain and the path continues to its end.
  EXPECT_GE(rec[r.reload_end].strain[2], rec[r.unload_start].strain[2]);
  EXPECT_EQ(rec[r.unload_start].branch, Branch::unloading);
}

// A segment whose own rates need more steps than its budget is refused before it runs, naming
// the segment, the axis and the key (a stress ramp at 1 Pa/s ran for hours, saying nothing).
TEST(StressPath, RefusesASegmentBeyondItsStepBudgetAtOnce) {
  Simulation sim = bonded();
  Segment slow;
  slow.name = "creeping";
  slow.axes = {AxisProgram::hold_stress(1e6, 1.0), AxisProgram::hold_stress(1e6, 1.0),
               AxisProgram::hold_stress(1e6, 1.0)};  // 1 MPa at 1 Pa/s: 1e12 steps of 1 µs
  StressPath path({slow}, StageRule{});
  try {
    path.run(sim, [](Simulation&, const StageEvent&) {});
    FAIL() << "expected the segment to be refused";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'creeping' needs about 1e+12 steps"), std::string::npos) << m;
    EXPECT_NE(m.find("stress_rate 1 Pa/s"), std::string::npos) << m;
  }
  EXPECT_EQ(sim.step_count(), 0);  // refused before a step
  Segment strain;
  strain.name = "crawl";
  strain.axes = {AxisProgram::hold_stress(0.0), AxisProgram::hold_stress(0.0),
                 AxisProgram::strain(1e-9)};
  strain.until_strain = 0.01;  // 1e13 steps
  StressPath crawl({strain}, StageRule{});
  EXPECT_THROW(crawl.run(sim, [](Simulation&, const StageEvent&) {}), std::runtime_error);
}

// Hold segments and the stops any segment may have: time, steps and quiet.
namespace {

// The bonded specimen loaded hydrostatically to 2 MPa, then `hold` (plates still) until `stop`.
StressPath loaded_then_held(const Segment& hold, Simulation& sim, int* stages = nullptr) {
  StressPath path({hydrostatic_segment(2e6, 2e9), hold},
                  StageRule{StageRule::Measure::stress, 1e6});
  path.run(sim, [&](Simulation&, const StageEvent&) {
    if (stages) ++*stages;
  });
  return path;
}

Segment still(const std::string& name) {
  Segment s;
  s.name = name;
  s.axes = {AxisProgram::hold(), AxisProgram::hold(), AxisProgram::hold()};
  return s;
}

}  // namespace

TEST(StressPath, HoldSegmentNeedsAStopAndKeepsThePlatesStill) {
  Segment hold = still("hold");
  EXPECT_THROW(StressPath({hold}, StageRule{}), std::invalid_argument);
  hold.until_steps = 400;
  Simulation sim = bonded();
  const StressPath path = loaded_then_held(hold, sim);
  const SegmentSummary& held = path.summaries()[1];
  EXPECT_EQ(held.steps, 400);
  const Sample& a = path.record()[held.first_sample];
  const Sample& b = path.record()[held.last_sample];
  for (int k = 0; k < 3; ++k) EXPECT_EQ(a.strain[k], b.strain[k]);  // platens still
  EXPECT_GT(b.mean_stress(), 1.5e6);                                // the load is held
}

TEST(StressPath, UntilTimeEndsAHoldAfterItsDuration) {
  Segment hold = still("hold");
  hold.until_time = 3e-4;  // s; Δt 1 µs: 300 steps, rounded up to whole samples of 20
  Simulation sim = bonded();
  const StressPath path = loaded_then_held(hold, sim);
  const SegmentSummary& held = path.summaries()[1];
  const double duration =
      path.record()[held.last_sample].time - path.record()[held.first_sample].time;
  EXPECT_GE(duration, 3e-4);
  EXPECT_LT(duration, 3e-4 + 20 * 1e-6 + 1e-12);
}

TEST(StressPath, UntilQuietEndsWhenTheForcesOrTheEnergyRatioFallBelowTheBound) {
  for (const bool by_energy : {false, true}) {
    Segment hold = still("settle");
    (by_energy ? hold.quiet_energy_ratio : hold.quiet_force_ratio) = by_energy ? 1e-7 : 1e-3;
    hold.max_steps = 200'000;
    Simulation sim = bonded();
    const StressPath path = loaded_then_held(hold, sim);
    EXPECT_GT(path.summaries()[1].steps, 0);
    if (by_energy) {
      ASSERT_GT(sim.energy().elastic, 0.0);
      EXPECT_LT(sim.kinetic_energy(), 1e-7 * sim.energy().elastic);
      EXPECT_FALSE(sim.controls().track_energy);  // switched on for the segment only
    } else {
      EXPECT_LT(sim.unbalanced_force_ratio(), 1e-3);
    }
  }
}

TEST(StressPath, StartStageReportsTheStateBeforeAnythingMoves) {
  Segment hold = still("hold");
  hold.until_steps = 100;
  StageRule rule{StageRule::Measure::stress, 1e6, true};
  Simulation sim = bonded();
  StressPath path({hold}, rule);
  std::vector<std::int64_t> steps;
  path.run(sim, [&](Simulation& s, const StageEvent&) { steps.push_back(s.step_count()); });
  ASSERT_EQ(steps.size(), 2u);  // the start and the segment's end
  EXPECT_EQ(steps[0], 0);
}

// A run that stops making progress ends naming the segment and what stalled (issue 25).
TEST(StressPath, SettlingSegmentThatStopsComingCloserFailsAsStalled) {
  Simulation sim = bonded();
  PathControls controls;
  controls.servo_max_velocity = 1e-30;  // m/s: the plates cannot move
  controls.stall_steps = 2000;
  StressPath path({hydrostatic_segment(2e6, 0.0)}, StageRule{StageRule::Measure::stress, 1e6},
                  controls);
  try {
    path.run(sim);
    FAIL() << "a path whose plates cannot move ended";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'hydrostatic' stalled"), std::string::npos) << what;
    EXPECT_NE(what.find("servo error"), std::string::npos) << what;
    EXPECT_NE(what.find("servo_max_velocity 1e-30"), std::string::npos) << what;
  }
  EXPECT_LT(sim.step_count(), 5000);
}

TEST(StressPath, CycleThatWouldUnloadBeyondTheStressCarriedIsRefusedAtItsReversal) {
  Simulation sim = bonded();
  std::vector<Segment> segments = triaxial_path(1e6, 1e9, 1.0, 0.01);
  segments[1].cycles.push_back(Cycle{0.001, kUnset, 1e12});  // unload by 1 TPa
  StressPath path(segments, StageRule{});
  try {
    path.run(sim);
    FAIL() << "the cycle ran";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cycle 1: unload_by 1e+12 Pa is not below"),
              std::string::npos)
        << e.what();
  }
}
