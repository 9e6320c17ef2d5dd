// The arrival pickers (signal/pickers.hpp, signal/travel_times.hpp) on numpy arrays, every pick
// judged by the admissibility rules (signal/admissibility.hpp) as `grainwave pick` judges it,
// on arrays or on a trace file with its header (verification::judge_trace).

#include <optional>
#include <string>
#include <vector>

#include "python/src/bindings.hpp"
#include "signal/admissibility.hpp"
#include "signal/pickers.hpp"
#include "signal/trace_csv.hpp"
#include "signal/travel_times.hpp"
#include "signal/wavelets.hpp"
#include "verification/dynamic_probe.hpp"

namespace grainwave::python {

namespace {

using verification::Dimension;

signal::Method method_named(const std::string& name) {
  const std::optional<signal::Method> method = signal::parse_method(name);
  if (!method)
    throw py::value_error("unknown picker '" + name + "'; allowed: " + signal::method_names());
  return *method;
}

signal::TravelTimeOptions travel_time_options(const std::vector<std::string>& methods,
                                              double frequency) {
  signal::TravelTimeOptions options;
  if (!methods.empty()) {
    options.methods.clear();
    for (const std::string& name : methods) options.methods.push_back(method_named(name));
  }
  options.frequency = frequency;
  return options;
}

// One row per picker, the columns of `grainwave pick --json` plus the pickers' raw times.
py::dict judgement_table(const verification::TraceJudgement& judged) {
  std::vector<std::string> method, reason;
  std::vector<double> time, velocity, quality, snr, source_time, receiver_time;
  py::array_t<bool> admissible(static_cast<py::ssize_t>(judged.verdicts.size()));
  for (std::size_t i = 0; i < judged.verdicts.size(); ++i) {
    const signal::Verdict& v = judged.verdicts[i];
    const signal::TravelTime& p = judged.picks[i];
    method.emplace_back(signal::method_name(v.method));
    time.push_back(v.travel_time);
    velocity.push_back(v.velocity);
    quality.push_back(v.quality);
    snr.push_back(p.snr_quality);
    source_time.push_back(p.source_time);
    receiver_time.push_back(p.receiver_time);
    admissible.mutable_at(static_cast<py::ssize_t>(i)) = v.admissible();
    reason.push_back(signal::reason_text(v.reasons));
  }
  py::dict table;
  table["method"] = method;
  table["travel_time_s"] = to_array(time);
  table["velocity_m_s"] = to_array(velocity);
  table["quality"] = to_array(quality);
  table["snr_quality"] = to_array(snr);
  table["source_time_s"] = to_array(source_time);
  table["receiver_time_s"] = to_array(receiver_time);
  table["admissible"] = admissible;
  table["reason"] = reason;
  return table;
}

verification::TraceJudgement judge_arrays(const py::object& source, const py::object& receiver,
                                          const py::object& dt, const py::object& distance,
                                          const std::vector<std::string>& methods,
                                          const py::object& frequency) {
  const std::vector<double> s =
      source.is_none() ? std::vector<double>{} : from_array(source, "source");
  const std::vector<double> r = from_array(receiver, "receiver");
  if (!s.empty() && s.size() != r.size())
    throw py::value_error("source and receiver differ in length: " + std::to_string(s.size()) +
                          " and " + std::to_string(r.size()) + " samples");
  const double step = si_quantity(dt, Dimension::time, "dt");
  if (!(step > 0.0)) throw py::value_error("dt must be positive");
  const double d = distance.is_none() ? 0.0 : si_quantity(distance, Dimension::length, "distance");
  const double f =
      frequency.is_none() ? 0.0 : si_quantity(frequency, Dimension::frequency, "frequency");
  const signal::TraceTable no_header;
  const signal::TravelTimeOptions options = travel_time_options(methods, f);
  py::gil_scoped_release release;
  return verification::judge_trace(no_header, s, r, step, d, options);
}

// The CLI's column choice (app/pick.cpp): time first, then source and receiver.
verification::TraceJudgement judge_file(const std::string& path, const std::string& time_column,
                                        const std::string& source_column,
                                        const std::string& receiver_column,
                                        const py::object& distance,
                                        const std::vector<std::string>& methods) {
  const signal::TraceTable table = signal::read_trace_table(path);
  const std::size_t time = time_column.empty() ? 0 : table.column(time_column, "time");
  auto first_free = [&](std::optional<std::size_t> taken) -> std::optional<std::size_t> {
    for (std::size_t c = 0; c < table.names.size(); ++c)
      if (c != time && (!taken || c != *taken)) return c;
    return std::nullopt;
  };
  std::optional<std::size_t> source;
  if (!source_column.empty() && source_column != "none")
    source = table.column(source_column, "source");
  else if (source_column.empty() && table.names.size() >= 3)
    source = first_free(std::nullopt);
  std::optional<std::size_t> receiver = first_free(source);
  if (!receiver_column.empty()) receiver = table.column(receiver_column, "receiver");
  if (!receiver) throw py::value_error(path + ": no column left for the receiver; give receiver=");
  if (*receiver == time || (source && (*source == time || *source == *receiver)))
    throw py::value_error(path + ": the time, source and receiver columns must differ");
  const signal::TimeAxis axis = signal::uniform_time_axis(table, time);
  const double d = distance.is_none() ? 0.0 : si_quantity(distance, Dimension::length, "distance");
  const std::vector<double> empty;
  const signal::TravelTimeOptions options = travel_time_options(methods, 0.0);
  py::gil_scoped_release release;
  return verification::judge_trace(table, source ? table.columns[*source] : empty,
                                   table.columns[*receiver], axis.dt, d, options);
}

signal::Pick single_pick(const std::string& method, const py::object& x, const py::object& dt,
                         int polarity) {
  const std::vector<double> trace = from_array(x, "trace");
  const double step = si_quantity(dt, Dimension::time, "dt");
  if (!(step > 0.0)) throw py::value_error("dt must be positive");
  signal::PickOptions options;
  options.polarity = polarity == 0 ? signal::first_motion_polarity(trace) : polarity;
  switch (method_named(method)) {
    case signal::Method::first_peak:
      return signal::first_peak(trace, step, options);
    case signal::Method::threshold:
      return signal::threshold_onset(trace, step, options);
    case signal::Method::aic:
      return signal::aic_onset(trace, step, options);
    case signal::Method::sta_lta:
      return signal::sta_lta_trigger(trace, step, options);
    case signal::Method::envelope_peak:
      return signal::envelope_peak(trace, step, options);
    case signal::Method::cross_correlation:
      break;
  }
  throw py::value_error("cross-correlation needs two traces: use cross_correlation_delay");
}

signal::WaveletKind wavelet_kind(const std::string& name) {
  if (name == "ricker") return signal::WaveletKind::ricker;
  if (name == "single-cycle-sine") return signal::WaveletKind::single_cycle_sine;
  if (name == "hann-tone-burst") return signal::WaveletKind::hann_tone_burst;
  throw py::value_error("unknown wavelet '" + name +
                        "'; allowed: ricker, single-cycle-sine, hann-tone-burst");
}

}  // namespace

void bind_pickers(py::module_& m) {
  m.def("picker_names", [] {
    std::vector<std::string> names;
    for (signal::Method method : signal::kAllMethods)
      names.emplace_back(signal::method_name(method));
    return names;
  });
  m.def(
      "pick",
      [](const std::string& method, const py::object& x, const py::object& dt, int polarity) {
        const signal::Pick p = single_pick(method, x, dt, polarity);
        return py::make_tuple(p.time, p.quality);
      },
      py::arg("method"), py::arg("trace"), py::arg("dt"), py::arg("polarity") = 0);
  m.def(
      "cross_correlation_delay",
      [](const py::object& source, const py::object& receiver, const py::object& dt) {
        const std::vector<double> s = from_array(source, "source");
        const std::vector<double> r = from_array(receiver, "receiver");
        const double step = si_quantity(dt, Dimension::time, "dt");
        if (!(step > 0.0)) throw py::value_error("dt must be positive");
        const signal::Pick p = signal::cross_correlation_delay(s, r, step);
        return py::make_tuple(p.time, p.quality);
      },
      py::arg("source"), py::arg("receiver"), py::arg("dt"));
  m.def(
      "travel_times",
      [](const py::object& source, const py::object& receiver, const py::object& dt,
         const py::object& distance, const std::vector<std::string>& methods,
         const py::object& frequency) {
        return judgement_table(judge_arrays(source, receiver, dt, distance, methods, frequency));
      },
      py::arg("source"), py::arg("receiver"), py::arg("dt"), py::arg("distance"),
      py::arg("methods"), py::arg("frequency"));
  m.def(
      "pick_file",
      [](const std::string& path, const std::string& time, const std::string& source,
         const std::string& receiver, const py::object& distance,
         const std::vector<std::string>& methods) {
        return judgement_table(judge_file(path, time, source, receiver, distance, methods));
      },
      py::arg("path"), py::arg("time"), py::arg("source"), py::arg("receiver"), py::arg("distance"),
      py::arg("methods"));
  m.def("noise_rms", [](const py::object& x) { return signal::noise_rms(from_array(x, "trace")); });
  m.def(
      "wavelet",
      [](const std::string& kind, const py::object& frequency, const py::object& dt,
         std::size_t count, const py::object& onset, double cycles) {
        const signal::Wavelet w{wavelet_kind(kind),
                                si_quantity(frequency, Dimension::frequency, "frequency"), cycles,
                                si_quantity(onset, Dimension::time, "onset")};
        const double step = si_quantity(dt, Dimension::time, "dt");
        if (!(step > 0.0) || !(w.frequency > 0.0))
          throw py::value_error("dt and frequency must be positive");
        return to_array(signal::sample(w, step, count));
      },
      py::arg("kind"), py::arg("frequency"), py::arg("dt"), py::arg("count"), py::arg("onset"),
      py::arg("cycles"));
}

}  // namespace grainwave::python
