#pragma once
// Admissibility of wave picks. A travel time that a picker returns is a measurement of the
// pulse's elastic wave only if it meets every rule below; each rule is a pure function of numbers
// measured on the traces and of what is known about the experiment (PulseContext), so it can be
// tested on synthetic traces. A pick that breaks a rule is kept for the record but flagged, with
// the rules it broke as a bit mask (Reason), and its quality is lowered.
//
// The thresholds (AdmissibilityOptions) were fixed before looking at any DEM pick; each says
// why it has its value. SI units throughout.
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "signal/travel_times.hpp"

namespace grainwave::signal {

// Why a pick is inadmissible; a pick carries the OR of every rule it broke (0 = admissible).
enum Reason : std::uint32_t {
  kNoPick = 1u << 0,               // nothing picked
  kShearNotBelowP = 1u << 1,       // an S velocity at or above the same axis' P velocity
  kAboveGrainSpeed = 1u << 2,      // faster than the grain material's P wave
  kBeforeFastestPath = 1u << 3,    // travel time <= 0 or below front distance / grain speed
  kRecordTooShort = 1u << 4,       // the record ends before the arrival's first peak + margin
  kPickersDisagree = 1u << 5,      // far from the median of the pulse's pickers
  kWaveStrainOutOfBand = 1u << 6,  // the receiver's wave strain is not the transmitted wave's
};
inline constexpr std::uint32_t kAllReasons = (1u << 7) - 1;

// "ok", or the broken rules' names joined by '+' (e.g. "s_not_below_p+above_grain_speed").
std::string reason_text(std::uint32_t reasons);

struct AdmissibilityOptions {
  // A pick whose velocity differs from the median of the pulse's pickers by more than this
  // fraction is flagged. The pickers look at different features of one pulse (onset, first
  // peak, envelope maximum, whole waveform); attenuation (Q ~ 30) and dispersion broaden the
  // pulse by a fraction of a period, which over a path of a few wavelengths moves those features
  // apart by up to ~10-20 % of the travel time. Beyond 25 % the pick is of something else (a
  // noise trigger, a later phase, a cut record).
  double agreement_band = 0.25;
  // The median of fewer pickers than this says nothing about which one is wrong.
  std::size_t agreement_min_pickers = 3;
  // The record must run this many periods past the arrival's first peak: a peak closer to the
  // record end than a quarter period may be the cut, not the top of the lobe (the lobe of a
  // sine pulse is half a period wide, its rise a quarter).
  double record_margin_periods = 0.25;
  // The receiver's wave strain over the transmitted one, v_peak / v0 for any velocity, must lie
  // in [min, max]. Max 2: a linear passive medium does not amplify a plane wave; the largest
  // gain of its particle velocity is the doubling at a free surface, and the receiver is inside
  // the specimen. Min 0.01: the probe's own onset level (lab::ProbeOptions::onset_fraction,
  // 1 % of v0); below it the arrival is not distinguished from the held specimen's motion.
  double wave_strain_max_ratio = 2.0;
  double wave_strain_min_ratio = 0.01;
};

// What is known about one pulse besides its picks. NaN: not known (the rules needing it pass).
struct PulseContext {
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  bool shear = false;
  double distance = kUnknown;        // m, the distance the velocities use
  double front_distance = kUnknown;  // m, the shortest path (transmitter front face); NaN: distance
  double frequency = kUnknown;       // Hz, the pulse's centre frequency
  // Times on the axis of the picks (travel_times(): sample k at k dt).
  double record_end = kUnknown;              // s, the last receiver sample
  double source_onset = 0.0;                 // s, when the source starts
  double receiver_first_peak = kUnknown;     // s, the receiver's first peak (the first-peak picker)
  double grain_speed = kUnknown;             // m/s, P-wave speed of the grain material
  double amplitude = kUnknown;               // m/s, transmitted particle velocity v0
  double peak_receiver_velocity = kUnknown;  // m/s, max |receiver|
};

// --- the rules: true = the pick passes (also when a needed number is unknown) ---------------
// S slower than P on the same axis with the same picker. An S pulse can trigger its picker on a
// faster P-type motion (mode conversion at the slab edges, the held specimen's drift); the
// velocity is then not that of a shear wave.
bool shear_below_compressional(double vs, double vp);
// No velocity above the grain material's P-wave speed: by the Voigt bound an aggregate's
// modulus is at most (1 - porosity) x the grain's and its density exactly that fraction, so no
// wave in the packing outruns the fastest wave of its grains.
bool within_grain_speed(double velocity, double grain_speed);
// travel time > 0 and >= front_distance / grain_speed: the earliest any signal can arrive,
// leaving the transmitter's front face at the grain material's P speed.
bool after_fastest_path(double travel_time, double front_distance, double grain_speed);
// The time the record must last for a pick at `arrival` (receiver-side onset, s): to the pulse's
// first peak a quarter period later and the margin after it, and to the receiver's found first
// peak plus the margin.
double record_needed(double arrival, double receiver_first_peak, double frequency,
                     const AdmissibilityOptions& options = {});
bool record_holds_arrival(double arrival, double receiver_first_peak, double record_end,
                          double frequency, const AdmissibilityOptions& options = {});
// |v / median - 1| <= agreement_band (velocities or inverse travel times alike).
bool pickers_agree(double velocity, double median, const AdmissibilityOptions& options = {});
// received_strain / transmitted_strain in [wave_strain_min_ratio, wave_strain_max_ratio].
bool wave_strain_in_band(double received_strain, double transmitted_strain,
                         const AdmissibilityOptions& options = {});

// The median of the finite, positive values; NaN if fewer than agreement_min_pickers.
double picker_median(std::span<const double> values, const AdmissibilityOptions& options = {});

// Quality factors in [0, 1] for travel_times(): 1 when the rule holds, falling as the square of
// how far it misses (a power ratio, like the pickers' SNR figure).
double record_quality(double arrival, double receiver_first_peak, double record_end,
                      double frequency, const AdmissibilityOptions& options = {});
double agreement_quality(double velocity, double median, const AdmissibilityOptions& options = {});

// One pick, judged.
struct Verdict {
  Method method = Method::first_peak;
  double velocity = std::numeric_limits<double>::quiet_NaN();     // m/s, as picked
  double travel_time = std::numeric_limits<double>::quiet_NaN();  // s
  // The pick's quality (travel_times()), 0 when a physical bound is broken (S not below P,
  // above the grain speed, before the fastest path, wave strain out of band): such a pick cannot
  // be the wave.
  double quality = 0.0;
  std::uint32_t reasons = 0;
  bool admissible() const { return reasons == 0; }
};

// The context that the two traces themselves give: record end, source onset (its threshold
// onset; 0 without a source), the receiver's first peak and peak |velocity|, and the frequency
// (options.frequency, else the source's dominant frequency, the receiver's without a source).
// The picks' polarity as travel_times() takes it.
PulseContext trace_context(std::span<const double> source, std::span<const double> receiver,
                           double dt, const TravelTimeOptions& options = {});

// Every pick of one pulse judged against every rule. `compressional`: for an S pulse, the
// verdicts of the same axis' P pulse (only its admissible picks are compared with).
std::vector<Verdict> judge_pulse(std::span<const TravelTime> picks, const PulseContext& context,
                                 const AdmissibilityOptions& options = {},
                                 std::span<const Verdict> compressional = {});

// P-wave speed of an isotropic solid of shear modulus G (Pa), Poisson ratio ν and density ρ:
// sqrt(2 G (1 - ν) / ((1 - 2 ν) ρ)); NaN for inputs outside G > 0, ρ > 0, -1 < ν < 0.5.
double p_wave_speed(double shear_modulus, double poisson_ratio, double density);

}  // namespace grainwave::signal
