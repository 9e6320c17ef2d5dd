// `grainwave pick TRACE.csv`: every picker's travel time and velocity on a user's own traces
// (signal/travel_times.hpp), and optionally the cross-spectrum phase velocity curve.
#include <fmt/core.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "signal/admissibility.hpp"
#include "signal/spectra.hpp"
#include "signal/trace_csv.hpp"
#include "signal/travel_times.hpp"
#include "verification/cli/command.hpp"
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
  bool json = false;
  bool spectral = false;
};

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::string number_or_dash(double v, const char* format) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : std::string("-");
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

  if (args.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const Verdict& v : verdicts) {
      list.push_back({{"method", std::string(method_name(v.method))},
                      {"travel_time_s", number_or_null(v.travel_time)},
                      {"velocity_m_s", number_or_null(v.velocity)},
                      {"quality", v.quality},
                      {"admissible", v.admissible()},
                      {"reason", reason_text(v.reasons)}});
    }
    if (!args.spectral) {
      std::cout << list.dump(2) << "\n";
      return 0;
    }
    nlohmann::json points = nlohmann::json::array();
    for (const PhaseVelocityPoint& p : curve.points) {
      points.push_back({{"frequency_Hz", p.frequency},
                        {"phase_velocity_m_s", p.phase_velocity},
                        {"coherence", p.coherence}});
    }
    std::cout << nlohmann::json{{"picks", list}, {"phase_velocity", points}}.dump(2) << "\n";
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
  std::cout << fmt::format("{:<18} {:>16} {:>15} {:>8} {:>10}  {}\n", "method", "travel time (s)",
                           "velocity (m/s)", "quality", "admissible", "reason");
  for (const Verdict& v : verdicts) {
    std::cout << fmt::format("{:<18} {:>16} {:>15} {:>8.4f} {:>10}  {}\n", method_name(v.method),
                             number_or_dash(v.travel_time, "{:.6e}"),
                             number_or_dash(v.velocity, "{:.1f}"), v.quality,
                             v.admissible() ? "yes" : "no", reason_text(v.reasons));
  }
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
    std::cout << fmt::format("{:>14} {:>15} {:>15} {:>9}\n", "frequency (Hz)", "V_phase (m/s)",
                             "V_group (m/s)", "coherence");
    const std::size_t rows = std::min<std::size_t>(12, curve.points.size());
    for (std::size_t r = 0; r < rows; ++r) {
      const std::size_t i = rows == 1 ? 0 : r * (curve.points.size() - 1) / (rows - 1);
      const PhaseVelocityPoint& p = curve.points[i];
      std::cout << fmt::format("{:>14.6g} {:>15.1f} {:>15.1f} {:>9.4f}\n", p.frequency,
                               p.phase_velocity, p.group_velocity, p.coherence);
    }
  }
  return 0;
}

const Registration kPick{
    "pick", "picks wave arrivals in a CSV of traces: travel time and velocity by every method",
    [](CLI::App& sub) -> Action {
      auto args = std::make_shared<PickArguments>();
      sub.add_option("TRACE.csv", args->file,
                     "CSV with a header row: a time column in seconds and signal columns")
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
      sub.add_flag("--json", args->json,
                   "print [{method, travel_time_s, velocity_m_s, quality, admissible, reason}]; "
                   "with --spectral "
                   "{\"picks\": [...], \"phase_velocity\": [{frequency_Hz, phase_velocity_m_s, "
                   "coherence}]}");
      sub.add_flag("--spectral", args->spectral,
                   "also the phase velocity vs frequency from the cross-spectrum (needs a source "
                   "and --distance)");
      return [args]() { return run_pick(*args); };
    }};

}  // namespace
}  // namespace grainwave::cli
