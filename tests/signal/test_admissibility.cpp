// Admissibility of picks (signal/admissibility.hpp): each rule on its own numbers, then on
// synthetic traces built to break it, and the quality figure of travel_times() falling for the
// same bad picks. Traces: the single-cycle sine of the DEM probe at 500 kHz, 20 samples per
// period (dt = 0.1 us), received 200 samples (20 us) later at 0.3 of the source amplitude over
// 40 mm: 2000 m/s.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "common/nan.hpp"
#include "signal/admissibility.hpp"
#include "signal/travel_times.hpp"
#include "signal/wavelets.hpp"

using namespace grainwave::signal;

namespace {

constexpr double kFrequency = 500e3;
constexpr double kDt = 1e-7;
constexpr std::size_t kSamples = 1024;
constexpr double kDelay = 200 * kDt;
constexpr double kDistance = 0.04;  // m: 2000 m/s
constexpr double kGain = 0.3;       // receiver / source amplitude
using grainwave::kNaN;

std::vector<double> pulse_at(double onset, double amplitude, std::size_t samples = kSamples) {
  std::vector<double> x =
      sample({WaveletKind::single_cycle_sine, kFrequency, 3, onset}, kDt, samples);
  for (double& v : x) v *= amplitude;
  return x;
}

struct Shot {
  std::vector<double> source = pulse_at(0.0, 1.0);
  std::vector<double> receiver = pulse_at(kDelay, kGain);
  double grain_speed = 5000.0;  // m/s
  double amplitude = 1.0;       // m/s, the source's
  bool shear = false;
};

struct Judged {
  std::vector<TravelTime> picks;
  std::vector<Verdict> verdicts;
  const Verdict& of(Method m) const {
    for (const Verdict& v : verdicts)
      if (v.method == m) return v;
    throw std::out_of_range("no such method");
  }
};

Judged judge(const Shot& shot, std::span<const Verdict> compressional = {}) {
  TravelTimeOptions options;
  options.frequency = kFrequency;
  Judged j;
  j.picks = travel_times(shot.source, shot.receiver, kDt, kDistance, options);
  PulseContext c = trace_context(shot.source, shot.receiver, kDt, options);
  c.shear = shot.shear;
  c.distance = kDistance;
  c.grain_speed = shot.grain_speed;
  c.amplitude = shot.amplitude;
  j.verdicts = judge_pulse(j.picks, c, {}, compressional);
  return j;
}

// --- the rules on their numbers -------------------------------------------------------------

TEST(AdmissibilityRules, ShearMustBeSlowerThanCompressional) {
  EXPECT_TRUE(shear_below_compressional(1200.0, 2000.0));
  EXPECT_FALSE(shear_below_compressional(2000.0, 2000.0));
  EXPECT_FALSE(shear_below_compressional(8149.0, 2300.0));
  EXPECT_TRUE(shear_below_compressional(8149.0, kNaN));  // no P: nothing to compare with
}

TEST(AdmissibilityRules, GrainSpeedBoundsEveryVelocity) {
  EXPECT_TRUE(within_grain_speed(5279.0, 5279.3));
  EXPECT_FALSE(within_grain_speed(5280.0, 5279.3));
  EXPECT_TRUE(within_grain_speed(52000.0, kNaN));  // no bound given
}

TEST(AdmissibilityRules, ArrivalNoEarlierThanTheFrontFaceAtGrainSpeed) {
  EXPECT_TRUE(after_fastest_path(10e-6, 0.04, 5000.0));  // 8 us is the earliest
  EXPECT_FALSE(after_fastest_path(7e-6, 0.04, 5000.0));
  EXPECT_FALSE(after_fastest_path(-1e-6, 0.04, kNaN));  // before the source fired
  EXPECT_FALSE(after_fastest_path(0.0, 0.04, kNaN));
  EXPECT_TRUE(after_fastest_path(1e-9, 0.04, kNaN));
}

TEST(AdmissibilityRules, RecordHoldsTheFirstPeakAndAQuarterPeriod) {
  const double period = 1.0 / kFrequency;  // 2 us
  // Onset at 20 us: the first peak at 20.5 us, plus a quarter period: 21 us.
  EXPECT_DOUBLE_EQ(record_needed(20e-6, kNaN, kFrequency), 20e-6 + 0.5 * period);
  EXPECT_TRUE(record_holds_arrival(20e-6, kNaN, 21.01e-6, kFrequency));
  EXPECT_FALSE(record_holds_arrival(20e-6, kNaN, 20.9e-6, kFrequency));
  // A first peak found at 30 us needs the record to 30.5 us whatever the onset.
  EXPECT_FALSE(record_holds_arrival(20e-6, 30e-6, 30.4e-6, kFrequency));
  EXPECT_TRUE(record_holds_arrival(20e-6, 30e-6, 30.51e-6, kFrequency));
}

TEST(AdmissibilityRules, PickersAgreeWithinAQuarterOfTheMedian) {
  EXPECT_TRUE(pickers_agree(1.25, 1.0));
  EXPECT_FALSE(pickers_agree(1.26, 1.0));
  EXPECT_FALSE(pickers_agree(0.74, 1.0));
  const std::vector<double> v{1000.0, 1010.0, 990.0, 15085.0, kNaN};
  EXPECT_DOUBLE_EQ(picker_median(v), 1005.0);
  EXPECT_TRUE(std::isnan(picker_median(std::vector<double>{1000.0, 2000.0})));  // too few
}

TEST(AdmissibilityRules, WaveStrainWithinAFactorOfTheTransmitted) {
  EXPECT_TRUE(wave_strain_in_band(0.05e-5, 1e-5));
  EXPECT_TRUE(wave_strain_in_band(2e-5, 1e-5));
  EXPECT_FALSE(wave_strain_in_band(2.1e-5, 1e-5));
  EXPECT_FALSE(wave_strain_in_band(170e-5, 1e-5));
  EXPECT_FALSE(wave_strain_in_band(0.009e-5, 1e-5));
}

TEST(AdmissibilityRules, GrainPWaveSpeed) {
  // Li–Fjær's default grain: G_s = 41 GPa, ν_s = 0.1, 3310 kg/m³: sqrt(2 G (1 - ν) / ((1 - 2ν) ρ)).
  EXPECT_NEAR(p_wave_speed(41e9, 0.1, 3310.0), 5279.2, 0.1);
  EXPECT_TRUE(std::isnan(p_wave_speed(41e9, 0.5, 3310.0)));
}

TEST(AdmissibilityRules, ReasonsAsText) {
  EXPECT_EQ(reason_text(0), "ok");
  EXPECT_EQ(reason_text(kShearNotBelowP | kAboveGrainSpeed), "s_not_below_p+above_grain_speed");
  EXPECT_EQ(reason_text(kAllReasons),
            "no_pick+s_not_below_p+above_grain_speed+before_fastest_path+record_too_short+"
            "pickers_disagree+wave_strain_out_of_band");
}

// --- synthetic traces that break one rule each ----------------------------------------------

TEST(AdmissibilityTraces, ACleanShotIsAdmissibleByEveryPicker) {
  const Judged j = judge(Shot{});
  for (const Verdict& v : j.verdicts) {
    EXPECT_TRUE(v.admissible()) << method_name(v.method) << ": " << reason_text(v.reasons);
    EXPECT_NEAR(v.velocity, 2000.0, 20.0) << method_name(v.method);
    EXPECT_GT(v.quality, 0.99) << method_name(v.method);
  }
}

TEST(AdmissibilityTraces, ShearFasterThanItsPIsFlagged) {
  Shot s;
  s.shear = true;
  std::vector<Verdict> p;
  for (Method m : kAllMethods) p.push_back({m, 1800.0, kDistance / 1800.0, 1.0, 0});
  for (const Verdict& v : judge(s, p).verdicts) {
    EXPECT_EQ(v.reasons, kShearNotBelowP) << method_name(v.method);
    EXPECT_EQ(v.quality, 0.0);
  }
  // An inadmissible P is not compared with.
  for (Verdict& v : p) v.reasons = kAboveGrainSpeed;
  for (const Verdict& v : judge(s, p).verdicts) EXPECT_TRUE(v.admissible());
  // Nor a faster, admissible one flags anything.
  for (Verdict& v : p) v = {v.method, 3000.0, kDistance / 3000.0, 1.0, 0};
  for (const Verdict& v : judge(s, p).verdicts) EXPECT_TRUE(v.admissible());
}

TEST(AdmissibilityTraces, FasterThanTheGrainIsFlagged) {
  Shot s;
  s.grain_speed = 1900.0;  // below the shot's 2000 m/s
  for (const Verdict& v : judge(s).verdicts)
    EXPECT_TRUE(v.reasons & kAboveGrainSpeed) << method_name(v.method);
}

TEST(AdmissibilityTraces, ANoiseSpikeBeforeTheSourceFiresGivesANegativeTravelTime) {
  // The source fires at 50 us; a spike on the receiver at 10 us, below the first-peak level,
  // triggers the STA/LTA.
  Shot s;
  s.source = pulse_at(50e-6, 1.0);
  s.receiver = pulse_at(50e-6 + kDelay, kGain);
  for (std::size_t k = 100; k < 110; ++k) s.receiver[k] += 0.15 * kGain;  // under 20 %
  const Judged j = judge(s);
  const Verdict& sta = j.of(Method::sta_lta);
  ASSERT_LT(sta.travel_time, 0.0);
  EXPECT_TRUE(sta.reasons & kBeforeFastestPath) << reason_text(sta.reasons);
  EXPECT_EQ(sta.quality, 0.0);
  EXPECT_TRUE(j.of(Method::first_peak).admissible())
      << reason_text(j.of(Method::first_peak).reasons);
}

TEST(AdmissibilityTraces, ARecordCutBeforeTheFirstPeakIsFlagged) {
  Shot s;
  s.receiver.resize(200 + 4);  // ends 4 samples into the arrival, before its first peak (5)
  s.source.resize(s.receiver.size());
  const Judged j = judge(s);
  for (const Verdict& v : j.verdicts) {
    if (std::isnan(v.travel_time)) continue;
    EXPECT_TRUE(v.reasons & kRecordTooShort) << method_name(v.method);
  }
  // The figure travel_times() gives falls with it.
  for (const TravelTime& t : j.picks)
    if (t.travel_time > 0.0) {
      EXPECT_LT(t.quality, 0.5) << method_name(t.method);
    }
}

TEST(AdmissibilityTraces, APrecursorThatTriggersOnePickerMakesItDisagree) {
  // A 10 %-amplitude bump 100 samples early: under the first-peak level (20 %), above the
  // STA/LTA's trigger.
  Shot s;
  const std::vector<double> bump = pulse_at(100 * kDt, 0.1 * kGain);
  for (std::size_t k = 0; k < kSamples; ++k) s.receiver[k] += bump[k];
  const Judged j = judge(s);
  const Verdict& sta = j.of(Method::sta_lta);
  EXPECT_NEAR(sta.velocity, 4000.0, 200.0);
  EXPECT_TRUE(sta.reasons & kPickersDisagree) << reason_text(sta.reasons);
  EXPECT_LT(sta.quality, 0.1);
  const Verdict& peak = j.of(Method::first_peak);
  EXPECT_TRUE(peak.admissible()) << reason_text(peak.reasons);
  EXPECT_GT(peak.quality, 0.9);
}

TEST(AdmissibilityTraces, AReceiverLouderThanTheTransmitterIsFlagged) {
  Shot loud;
  loud.receiver = pulse_at(kDelay, 3.0);  // 3 x v0: not the transmitted wave
  for (const Verdict& v : judge(loud).verdicts) {
    EXPECT_TRUE(v.reasons & kWaveStrainOutOfBand) << method_name(v.method);
    EXPECT_EQ(v.quality, 0.0);
  }
  Shot faint;
  faint.receiver = pulse_at(kDelay, 0.005);  // half the probe's onset level
  for (const Verdict& v : judge(faint).verdicts)
    EXPECT_TRUE(v.reasons & kWaveStrainOutOfBand) << method_name(v.method);
}

TEST(AdmissibilityTraces, ASilentReceiverHasNoPick) {
  Shot s;
  s.receiver.assign(kSamples, 0.0);
  for (const Verdict& v : judge(s).verdicts) {
    EXPECT_EQ(v.reasons, kNoPick) << method_name(v.method);
    EXPECT_EQ(v.quality, 0.0);
  }
}

}  // namespace
