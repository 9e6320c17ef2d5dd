#pragma once
// Trace files: CSV with a header row of column names, then one row per sample; a time column in
// seconds and one or more signal columns (a lab's ultrasonic traces, or the DEM's receiver
// records). Blank lines and lines starting with '#' are skipped; before the header row, comment
// lines of the form "# key: value [unit]" are the trace's metadata (TraceTable::header: e.g. the
// DEM probe's distance, frequency and amplitude), other comments are ignored. Every problem is
// reported as a TraceFileError whose message starts "FILE:LINE:".
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace grainwave::signal {

class TraceFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One "# key: value [unit]" line: value is the first word after the colon, unit the rest.
struct HeaderEntry {
  std::string key, value, unit;
  std::size_t line = 0;
};

struct TraceTable {
  std::string path;
  std::vector<std::string> names;            // header, one per column
  std::vector<std::vector<double>> columns;  // columns[c][row], all finite
  std::vector<std::size_t> lines;            // file line of each row (1-based)
  std::size_t header_line = 1;
  std::vector<HeaderEntry> header;  // metadata lines before the header row, in file order

  const HeaderEntry* header_entry(std::string_view key) const;  // nullptr if absent
  // The header number `key`, which must be given in `unit` (exactly: "m", "m/s", "Hz", "" for a
  // plain number); nullopt if absent; TraceFileError naming the line for a value that is not a
  // finite number or a unit other than `unit`.
  std::optional<double> header_number(std::string_view key, std::string_view unit) const;

  std::size_t rows() const { return lines.size(); }
  // A column by header name, or by 1-based position ("2"); `role` names it in the error
  // ("time", "source", "receiver"), which lists the columns there are.
  std::size_t column(std::string_view name_or_position, std::string_view role) const;
};

// Reads and checks the file: a header of >= 2 distinct names, every row with one finite number
// per column, at least kMinSamples rows.
inline constexpr std::size_t kMinSamples = 4;
TraceTable read_trace_table(const std::string& path);

// The time column as a uniform axis: strictly increasing, every step within 1 % of the first;
// dt is the mean step. The column's unit is its name's suffix after the last '_' (time_s,
// time_ms, time_us, time_ns; "µs" too); a name without '_' is read in seconds; any other suffix
// is refused, so a trace in microseconds is never read as seconds.
struct TimeAxis {
  double start;                   // s
  double dt;                      // s
  double seconds_per_unit = 1.0;  // of the column as written
};
// Seconds per unit of a time column named `name` (see above); TraceFileError for an unknown
// suffix, naming the column and the allowed ones.
double time_column_scale(const TraceTable& table, std::size_t time_column);
TimeAxis uniform_time_axis(const TraceTable& table, std::size_t time_column);

}  // namespace grainwave::signal
