#include "signal/admissibility.hpp"

#include <algorithm>
#include <cmath>

#include "common/nan.hpp"
#include "signal/spectra.hpp"

namespace grainwave::signal {
namespace {

constexpr std::pair<Reason, const char*> kReasonNames[] = {
    {kNoPick, "no_pick"},
    {kShearNotBelowP, "s_not_below_p"},
    {kAboveGrainSpeed, "above_grain_speed"},
    {kBeforeFastestPath, "before_fastest_path"},
    {kRecordTooShort, "record_too_short"},
    {kPickersDisagree, "pickers_disagree"},
    {kWaveStrainOutOfBand, "wave_strain_out_of_band"},
};

// Rules whose failure means the pick cannot be the wave at all (quality 0).
constexpr std::uint32_t kPhysicalBounds =
    kNoPick | kShearNotBelowP | kAboveGrainSpeed | kBeforeFastestPath | kWaveStrainOutOfBand;

bool known(double v) {
  return std::isfinite(v);
}

// 1 inside the rule, (allowed / actual)^2 outside; both > 0.
double squared_shortfall(double allowed, double actual) {
  if (!(actual > allowed)) return 1.0;
  return (allowed / actual) * (allowed / actual);
}

// Velocity-like rate of a pick: 1 / travel time (the distance is common to all pickers).
double rate_of(const TravelTime& t) {
  return t.travel_time > 0.0 ? 1.0 / t.travel_time : kNaN;
}

}  // namespace

std::string reason_text(std::uint32_t reasons) {
  if (reasons == 0) return "ok";
  std::string s;
  for (const auto& [bit, name] : kReasonNames) {
    if (!(reasons & bit)) continue;
    if (!s.empty()) s += "+";
    s += name;
  }
  return s;
}

bool shear_below_compressional(double vs, double vp) {
  return !(known(vs) && known(vp)) || vs < vp;
}

bool within_grain_speed(double velocity, double grain_speed) {
  return !(known(velocity) && known(grain_speed)) || velocity <= grain_speed;
}

bool after_fastest_path(double travel_time, double front_distance, double grain_speed) {
  if (!(travel_time > 0.0)) return false;
  if (!(known(front_distance) && known(grain_speed) && grain_speed > 0.0)) return true;
  return travel_time >= front_distance / grain_speed;
}

double record_needed(double arrival, double receiver_first_peak, double frequency,
                     const AdmissibilityOptions& options) {
  if (!(frequency > 0.0)) return kNaN;
  const double period = 1.0 / frequency;
  double end = arrival + (0.25 + options.record_margin_periods) * period;
  if (known(receiver_first_peak))
    end = std::max(end, receiver_first_peak + options.record_margin_periods * period);
  return end;
}

bool record_holds_arrival(double arrival, double receiver_first_peak, double record_end,
                          double frequency, const AdmissibilityOptions& options) {
  const double needed = record_needed(arrival, receiver_first_peak, frequency, options);
  return !(known(needed) && known(record_end) && known(arrival)) || record_end >= needed;
}

bool pickers_agree(double velocity, double median, const AdmissibilityOptions& options) {
  if (!(known(velocity) && median > 0.0)) return true;
  return std::abs(velocity / median - 1.0) <= options.agreement_band;
}

bool wave_strain_in_band(double received_strain, double transmitted_strain,
                         const AdmissibilityOptions& options) {
  if (!(known(received_strain) && transmitted_strain > 0.0)) return true;
  const double ratio = received_strain / transmitted_strain;
  return ratio >= options.wave_strain_min_ratio && ratio <= options.wave_strain_max_ratio;
}

double picker_median(std::span<const double> values, const AdmissibilityOptions& options) {
  std::vector<double> v;
  for (double x : values)
    if (known(x) && x > 0.0) v.push_back(x);
  if (v.empty() || v.size() < options.agreement_min_pickers) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

double record_quality(double arrival, double receiver_first_peak, double record_end,
                      double frequency, const AdmissibilityOptions& options) {
  const double needed = record_needed(arrival, receiver_first_peak, frequency, options);
  if (!(known(needed) && known(record_end) && known(arrival))) return 1.0;
  if (record_end >= needed) return 1.0;
  const double fraction = std::clamp((record_end - arrival) / (needed - arrival), 0.0, 1.0);
  return fraction * fraction;
}

double agreement_quality(double velocity, double median, const AdmissibilityOptions& options) {
  if (!(known(velocity) && median > 0.0)) return 1.0;
  return squared_shortfall(options.agreement_band, std::abs(velocity / median - 1.0));
}

PulseContext trace_context(std::span<const double> source, std::span<const double> receiver,
                           double dt, const TravelTimeOptions& options) {
  PulseContext c;
  const PickOptions pick = pick_options_for(source, receiver, options);
  c.record_end = receiver.empty() ? kNaN : static_cast<double>(receiver.size() - 1) * dt;
  c.source_onset = 0.0;
  if (!source.empty()) {
    const Pick onset = threshold_onset(source, dt, pick);
    if (onset.found()) c.source_onset = onset.time;
  }
  c.receiver_first_peak = first_peak(receiver, dt, pick).time;
  double peak = 0.0;
  for (double v : receiver) peak = std::max(peak, std::abs(v));
  c.peak_receiver_velocity = peak;
  c.frequency = options.frequency > 0.0
                    ? options.frequency
                    : dominant_frequency(source.empty() ? receiver : source, dt);
  return c;
}

std::vector<Verdict> judge_pulse(std::span<const TravelTime> picks, const PulseContext& context,
                                 const AdmissibilityOptions& options,
                                 std::span<const Verdict> compressional) {
  std::vector<double> rates;
  for (const TravelTime& t : picks) rates.push_back(rate_of(t));
  const double median = picker_median(rates, options);
  const double shortest = known(context.front_distance) ? context.front_distance : context.distance;
  std::vector<Verdict> out;
  for (const TravelTime& t : picks) {
    Verdict v{t.method, t.velocity, t.travel_time, t.quality, 0};
    if (std::isnan(t.travel_time)) {
      v.reasons = kNoPick;
      v.quality = 0.0;
      out.push_back(v);
      continue;
    }
    if (context.shear)
      for (const Verdict& p : compressional)
        if (p.method == t.method && p.admissible() &&
            !shear_below_compressional(t.velocity, p.velocity))
          v.reasons |= kShearNotBelowP;
    if (!within_grain_speed(t.velocity, context.grain_speed)) v.reasons |= kAboveGrainSpeed;
    if (!after_fastest_path(t.travel_time, shortest, context.grain_speed))
      v.reasons |= kBeforeFastestPath;
    if (!record_holds_arrival(context.source_onset + t.travel_time, context.receiver_first_peak,
                              context.record_end, context.frequency, options))
      v.reasons |= kRecordTooShort;
    if (!pickers_agree(rate_of(t), median, options)) v.reasons |= kPickersDisagree;
    // The ratio of the strains is v_peak / v0 whatever velocity divides both.
    if (!wave_strain_in_band(context.peak_receiver_velocity, context.amplitude, options))
      v.reasons |= kWaveStrainOutOfBand;
    if (v.reasons & kPhysicalBounds) v.quality = 0.0;
    out.push_back(v);
  }
  return out;
}

double p_wave_speed(double shear_modulus, double poisson_ratio, double density) {
  if (!(shear_modulus > 0.0 && density > 0.0 && poisson_ratio > -1.0 && poisson_ratio < 0.5))
    return kNaN;
  return std::sqrt(2.0 * shear_modulus * (1.0 - poisson_ratio) /
                   ((1.0 - 2.0 * poisson_ratio) * density));
}

}  // namespace grainwave::signal
