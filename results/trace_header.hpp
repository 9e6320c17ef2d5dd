#pragma once
// The header of a probe trace file (DIR/<case>/traces/<stage>_<pulse>.csv): "# key: value unit"
// lines before the CSV header row. The probe writes them (verification/dynamic_probe.cpp),
// `grainwave pick` reads them back (signal::TraceTable::header), and the report marks each
// picker's arrival from them (trace_picks) without picking again.
#include <filesystem>
#include <string>
#include <vector>

namespace grainwave::results {

namespace trace_header {
inline constexpr const char* kStage = "stage";
inline constexpr const char* kPulse = "pulse";  // P_zz, S_zx, ...
inline constexpr const char* kDistance = "distance";
inline constexpr const char* kFrontDistance = "front_distance";
inline constexpr const char* kFrequency = "frequency";
inline constexpr const char* kDt = "dt";
inline constexpr const char* kAmplitude = "amplitude";
inline constexpr const char* kGrainSpeed = "grain_speed";
inline constexpr const char* kPeakReceiverVelocity = "peak_receiver_velocity";
inline constexpr const char* kSigma[] = {"sigma_x", "sigma_y", "sigma_z"};
// "p_velocity@first-peak": the same axis' admissible P velocity by that picker (S traces).
inline std::string p_velocity(const std::string& picker) {
  return "p_velocity@" + picker;
}
// "arrival@first-peak": that picker's arrival at the receiver, on the file's time axis (s); a
// picker that gives a delay and no arrival (cross-correlation) has none.
inline std::string arrival(const std::string& picker) {
  return "arrival@" + picker;
}
// "admissible@first-peak": 1 if the stage judged that pick admissible, else 0.
inline std::string admissible(const std::string& picker) {
  return "admissible@" + picker;
}
}  // namespace trace_header

// One picker's arrival as the trace's header records it.
struct TracePick {
  std::string picker;
  double arrival_s = 0.0;
  bool admissible = false;
};

// The arrivals in a trace file's header, in header order (none in a trace written before the
// header carried them). Throws std::runtime_error naming FILE:LINE for an arrival or
// admissible line that is no number.
std::vector<TracePick> trace_picks(const std::filesystem::path& file);

}  // namespace grainwave::results
