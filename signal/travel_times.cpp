#include "signal/travel_times.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/nan.hpp"
#include "signal/admissibility.hpp"

namespace grainwave::signal {
namespace {

Pick single_trace_pick(Method method, std::span<const double> x, double dt,
                       const PickOptions& options) {
  switch (method) {
    case Method::first_peak:
      return first_peak(x, dt, options);
    case Method::threshold:
      return threshold_onset(x, dt, options);
    case Method::aic:
      return aic_onset(x, dt, options);
    case Method::sta_lta:
      return sta_lta_trigger(x, dt, options);
    case Method::envelope_peak:
      return envelope_peak(x, dt, options);
    case Method::cross_correlation:
      break;
  }
  return {};
}

// The trace-intrinsic rules of signal/admissibility.hpp as quality factors: the record after
// each pick, and each pick's agreement with the median of all (as inverse travel times).
void scale_quality_by_admissibility(std::vector<TravelTime>& picks, const PulseContext& context) {
  std::vector<double> rates;
  for (const TravelTime& t : picks)
    rates.push_back(t.travel_time > 0.0 ? 1.0 / t.travel_time : kNaN);
  const double median = picker_median(rates);
  for (std::size_t i = 0; i < picks.size(); ++i) {
    TravelTime& t = picks[i];
    if (!(t.travel_time > 0.0)) continue;
    t.quality *= record_quality(context.source_onset + t.travel_time, context.receiver_first_peak,
                                context.record_end, context.frequency) *
                 agreement_quality(rates[i], median);
  }
}

}  // namespace

std::string_view method_name(Method method) {
  switch (method) {
    case Method::first_peak:
      return "first-peak";
    case Method::threshold:
      return "threshold";
    case Method::aic:
      return "aic";
    case Method::sta_lta:
      return "sta-lta";
    case Method::cross_correlation:
      return "cross-correlation";
    case Method::envelope_peak:
      return "envelope-peak";
  }
  return "";
}

std::optional<Method> parse_method(std::string_view name) {
  for (Method m : kAllMethods) {
    if (method_name(m) == name) return m;
  }
  return std::nullopt;
}

std::string method_names() {
  std::string s;
  for (Method m : kAllMethods) {
    if (!s.empty()) s += ", ";
    s += method_name(m);
  }
  return s;
}

PickOptions pick_options_for(std::span<const double> source, std::span<const double> receiver,
                             const TravelTimeOptions& options) {
  PickOptions pick = options.pick;
  if (options.polarity_from_first_motion)
    pick.polarity = first_motion_polarity(source.empty() ? receiver : source);
  return pick;
}

std::vector<TravelTime> travel_times(std::span<const double> source,
                                     std::span<const double> receiver, double dt, double distance,
                                     const TravelTimeOptions& options) {
  const PickOptions pick = pick_options_for(source, receiver, options);
  std::vector<TravelTime> out;
  out.reserve(options.methods.size());
  for (Method method : options.methods) {
    TravelTime t{method, kNaN, kNaN, 0.0, kNaN, kNaN};
    if (method == Method::cross_correlation) {
      if (!source.empty()) {
        const Pick delay = cross_correlation_delay(source, receiver, dt, pick);
        t.travel_time = delay.time;
        t.quality = delay.quality;
      }
    } else {
      const Pick at_receiver = single_trace_pick(method, receiver, dt, pick);
      t.receiver_time = at_receiver.time;
      if (source.empty()) {
        t.travel_time = at_receiver.time;
        t.quality = at_receiver.quality;
      } else {
        const Pick at_source = single_trace_pick(method, source, dt, pick);
        t.source_time = at_source.time;
        t.travel_time = at_receiver.time - at_source.time;
        t.quality = std::min(at_source.quality, at_receiver.quality);
      }
    }
    if (std::isnan(t.travel_time)) t.quality = 0.0;
    if (distance > 0.0 && t.travel_time > 0.0) t.velocity = distance / t.travel_time;
    t.snr_quality = t.quality;
    out.push_back(t);
  }
  scale_quality_by_admissibility(out, trace_context(source, receiver, dt, options));
  return out;
}

}  // namespace grainwave::signal
