// `grainwave pick TRACE.csv`: every picker's travel time and velocity on a user's own traces
// (signal/travel_times.hpp), and optionally the cross-spectrum phase velocity curve.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "app/output_table.hpp"
#include "signal/admissibility.hpp"
#include "signal/spectra.hpp"
#include "signal/trace_csv.hpp"
#include "signal/travel_times.hpp"
#include "verification/dynamic_probe.hpp"
#include "verification/units.hpp"

namespace grainwave::cli {
namespace {

struct PickArguments {
  std::string file;
  std::string time_column;
  std::string source_column;
  std::string receiver_column;
  std::string distance;
  std::vector<std::string> methods;
  OutputFormat format = OutputFormat::text;
  bool spectral = false;
};

std::string number_or_dash(double v, const char* format) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : std::string("-");
}

// One row per picker; the same columns in the text, the CSV and the JSON.
OutputTable pick_table(const std::vector<signal::Verdict>& verdicts) {
  OutputTable t({"method", "travel_time_s", "velocity_m_s", "quality", "admissible", "reason"});
  for (const signal::Verdict& v : verdicts) {
    const std::string reason = signal::reason_text(v.reasons);
    t.add_row({std::string(signal::method_name(v.method)), v.travel_time, v.velocity, v.quality,
               v.admissible(), reason.empty() ? "-" : reason});
  }
  return t;
}

// The cross-spectrum curve; with `at_most`, that many bins spread over the band.
OutputTable phase_table(const signal::PhaseVelocityCurve& curve,
                        std::size_t at_most = std::numeric_limits<std::size_t>::max()) {
  OutputTable t({"frequency_Hz", "phase_velocity_m_s", "group_velocity_m_s", "coherence"});
  const std::size_t rows = std::min(at_most, curve.points.size());
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t i = rows == 1 ? 0 : r * (curve.points.size() - 1) / (rows - 1);
    const signal::PhaseVelocityPoint& p = curve.points[i];
    t.add_row({p.frequency, p.phase_velocity, p.group_velocity, p.coherence});
  }
  return t;
}

int run_pick(const PickArguments& args) {
  using namespace grainwave::signal;
  TraceTable table;
  try {
    table = read_trace_table(args.file);
  } catch (const TraceFileError& e) {
    throw UsageError(e.what());
  }

  // Columns: time first by default; then the source and the receiver are the next two columns
  // (with only two columns, the second is the receiver and there is no source).
  std::size_t time = 0;
  std::optional<std::size_t> source;
  std::size_t receiver = 0;
  try {
    time = args.time_column.empty() ? 0 : table.column(args.time_column, "time");
    auto next_free = [&](std::optional<std::size_t> also_taken) {
      for (std::size_t c = 0; c < table.names.size(); ++c) {
        if (c != time && (!also_taken || c != *also_taken)) return std::optional<std::size_t>(c);
      }
      return std::optional<std::size_t>();
    };
    if (args.source_column == "none") {
      source.reset();
    } else if (!args.source_column.empty()) {
      source = table.column(args.source_column, "source");
    } else if (table.names.size() >= 3) {
      source = next_free(std::nullopt);
    }
    if (!args.receiver_column.empty()) {
      receiver = table.column(args.receiver_column, "receiver");
    } else {
      const std::optional<std::size_t> free = next_free(source);
      if (!free) throw UsageError(args.file + ": no column left for the receiver; give --receiver");
      receiver = *free;
    }
    if (receiver == time || (source && (*source == time || *source == receiver))) {
      throw UsageError(args.file + ": the time, source and receiver columns must differ");
    }
  } catch (const TraceFileError& e) {
    throw UsageError(e.what());
  }
  TimeAxis axis{};
  try {
    axis = uniform_time_axis(table, time);
  } catch (const TraceFileError& e) {
    throw UsageError(e.what());
  }

  double distance = 0.0;
  if (!args.distance.empty()) {
    try {
      distance = verification::parse_quantity(args.distance, verification::Dimension::length);
    } catch (const verification::UnitError& e) {
      throw UsageError(std::string("--distance: ") + e.what());
    }
    if (!(distance > 0.0)) throw UsageError("--distance must be positive, got " + args.distance);
  }

  TravelTimeOptions options;
  if (!args.methods.empty()) {
    options.methods.clear();
    for (const std::string& name : args.methods) {
      const std::optional<Method> m = parse_method(name);
      if (!m)
        throw UsageError("--method: unknown method '" + name + "'; allowed: " + method_names());
      options.methods.push_back(*m);
    }
  }
  const std::vector<double> empty;
  const std::vector<double>& source_trace = source ? table.columns[*source] : empty;
  const std::vector<double>& receiver_trace = table.columns[receiver];
  verification::TraceJudgement judged;
  try {
    judged =
        verification::judge_trace(table, source_trace, receiver_trace, axis.dt, distance, options);
  } catch (const TraceFileError& e) {
    throw UsageError(e.what());
  }
  const std::vector<Verdict>& verdicts = judged.verdicts;
  const PulseContext& context = judged.context;
  if (distance <= 0.0 && std::isfinite(context.distance)) distance = context.distance;
  if (args.spectral && (!source || distance <= 0.0)) {
    throw UsageError("--spectral needs a source column and --distance");
  }
  PhaseVelocityCurve curve;
  if (args.spectral) curve = phase_velocity(source_trace, receiver_trace, axis.dt, distance);

  const OutputTable picks = pick_table(verdicts);
  const OutputTable phase = phase_table(curve);
  if (args.format == OutputFormat::json) {
    nlohmann::json out = json_document(
        "pick",
        {{"file", args.file},
         {"time_column", table.names[time]},
         {"source_column", source ? table.names[*source] : ""},
         {"receiver_column", table.names[receiver]},
         {"distance_m", distance > 0.0 ? nlohmann::json(distance) : nlohmann::json(nullptr)}});
    out["rows"] = picks.rows_json();
    if (args.spectral) out["phase_velocity"] = phase.rows_json();
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  if (args.format == OutputFormat::csv) {
    std::cout << picks.csv();
    return 0;
  }

  std::cout << fmt::format("{}: {} samples, dt = {:.6g} s, time '{}', ", args.file, table.rows(),
                           axis.dt, table.names[time]);
  std::cout << (source ? fmt::format("source '{}'", table.names[*source])
                       : std::string("no source (times from the first sample)"));
  std::cout << fmt::format(", receiver '{}'", table.names[receiver]);
  std::cout << (distance > 0.0 ? fmt::format(", distance {:.6g} m{}\n", distance,
                                             args.distance.empty() ? " (header)" : "")
                               : std::string(", no distance (no velocities)\n"));
  if (!judged.pulse.empty() || !judged.stage.empty())
    std::cout << fmt::format(
        "probe trace: stage {}, pulse {}, frequency {} Hz, amplitude {} m/s, "
        "grain speed {} m/s\n",
        judged.stage.empty() ? "-" : judged.stage, judged.pulse.empty() ? "-" : judged.pulse,
        number_or_dash(context.frequency, "{:.6g}"), number_or_dash(context.amplitude, "{:.6g}"),
        number_or_dash(context.grain_speed, "{:.1f}"));
  std::cout << picks.text();
  if (args.spectral) {
    if (curve.points.empty()) {
      std::cout << "phase velocity: no band with coherence >= 0.9 and enough amplitude\n";
      return 0;
    }
    std::cout << fmt::format(
        "phase velocity over {:.6g}-{:.6g} Hz ({} bins, bulk delay {:.6e} s; every bin with "
        "--json):\n",
        curve.points.front().frequency, curve.points.back().frequency, curve.points.size(),
        curve.bulk_delay);
    std::cout << phase_table(curve, 12).text();
  }
  return 0;
}

const Registration kPick{
    "pick", "picks wave arrivals in a CSV of traces: travel time and velocity by every method",
    [](CLI::App& sub) -> Action {
      auto args = std::make_shared<PickArguments>();
      sub.add_option("TRACE.csv", args->file,
                     "CSV with a header row: a time column (its unit the name's suffix: time_s, "
                     "time_us, ...; seconds without one) and signal columns")
          ->required();
      sub.add_option("--time", args->time_column,
                     "time column, name or 1-based position "
                     "(default: the first column)");
      sub.add_option("--source", args->source_column,
                     "source column (default: the first signal column when there are two or "
                     "more; 'none' for a receiver alone, times then count from the first sample)");
      sub.add_option("--receiver", args->receiver_column,
                     "receiver column (default: the next signal column)");
      sub.add_option("--distance", args->distance,
                     "source-receiver distance, e.g. \"20 mm\" (default: the trace header's "
                     "'# distance: ... m', as grainwave's probe traces have it; units: " +
                         verification::allowed_units(verification::Dimension::length) + ")");
      sub.add_option(
             "--method", args->methods,
             "pickers to run (repeat or comma-separate; default all): " + signal::method_names())
          ->delimiter(',');
      add_format_flags(sub, args->format);
      sub.add_flag("--spectral", args->spectral,
                   "also the phase velocity vs frequency from the cross-spectrum (needs a source "
                   "and --distance)");
      return [args]() { return run_pick(*args); };
    }};

}  // namespace
}  // namespace grainwave::cli
