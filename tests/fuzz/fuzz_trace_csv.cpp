// Fuzz target: a trace CSV through read_trace_table and its time axis — documented error
// TraceFileError.
#include "signal/trace_csv.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace gs = grainwave::signal;
  const auto file = grainwave::fuzz::as_file(data, size, "trace.csv");
  try {
    const gs::TraceTable t = gs::read_trace_table(file.string());
    (void)t.header_number("distance", "m");
    if (!t.columns.empty()) (void)gs::uniform_time_axis(t, 0);
  } catch (const gs::TraceFileError&) {
  }
  return 0;
}
