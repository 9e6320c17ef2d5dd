#pragma once
// Every picker's travel time and velocity between a source and a receiver trace, in one call:
// what the DEM's dynamic probe and `grainwave pick` both use.
//
// Single-trace pickers (first peak, threshold, AIC, STA/LTA, envelope peak) give
// travel time = pick(receiver) - pick(source): for the paper's single-cycle sine source the
// first-peak rule is t_peak - 1/(4f) (docs/theory.md §6.7). Cross-correlation gives the delay
// directly. With an empty source, the single-trace pickers' receiver times are returned (the
// source is taken to fire at the first sample) and cross-correlation gives no pick.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "signal/pickers.hpp"

namespace grainwave::signal {

enum class Method { first_peak, threshold, aic, sta_lta, cross_correlation, envelope_peak };

inline constexpr Method kAllMethods[] = {
    Method::first_peak, Method::threshold,         Method::aic,
    Method::sta_lta,    Method::cross_correlation, Method::envelope_peak};

// "first-peak", "threshold", "aic", "sta-lta", "cross-correlation", "envelope-peak".
std::string_view method_name(Method method);
std::optional<Method> parse_method(std::string_view name);
std::string method_names();  // comma-separated, for messages and help

struct TravelTime {
  Method method;
  double travel_time;  // s; NaN when a trace gave no pick
  double velocity;     // m/s, distance / travel_time; NaN without a distance or a pick
  // The smaller of the two traces' pick qualities (pickers.hpp: snr_quality) times the trace's
  // own admissibility (signal/admissibility.hpp): record_quality() of the record after the pick
  // and agreement_quality() with the median of the pickers run, so that a pick from a cut record
  // or one that disagrees with the others scores low however clean its trace is (with the
  // default AdmissibilityOptions; judge_pulse() applies the rules with any).
  double quality;
  double source_time;        // s from the first sample; NaN for cross-correlation / no source
  double receiver_time;      // s from the first sample; NaN for cross-correlation
  double snr_quality = 0.0;  // the smaller of the two traces' pick qualities alone
};

struct TravelTimeOptions {
  std::vector<Method> methods{std::begin(kAllMethods), std::end(kAllMethods)};
  PickOptions pick;
  // Take the polarity from the source's first motion (the receiver's without a source) rather
  // than pick.polarity.
  bool polarity_from_first_motion = true;
  // The pulse's centre frequency (Hz) for the record-length factor of the quality; <= 0: the
  // dominant frequency of the source (of the receiver without a source).
  double frequency = 0.0;
};

// options.pick with the polarity travel_times() uses.
PickOptions pick_options_for(std::span<const double> source, std::span<const double> receiver,
                             const TravelTimeOptions& options);

// distance in metres (<= 0: velocities are NaN). Both traces share one time axis, sample dt.
std::vector<TravelTime> travel_times(std::span<const double> source,
                                     std::span<const double> receiver, double dt, double distance,
                                     const TravelTimeOptions& options = {});

}  // namespace grainwave::signal
