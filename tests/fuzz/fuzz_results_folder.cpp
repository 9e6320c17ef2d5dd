// Fuzz target: what a results folder holds — summary.json (read_summary), checks.json
// (read_checks) and a stages table (StageTable::read) — from one input: documented error
// std::runtime_error naming the file.
#include "results/results_folder.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = grainwave::fuzz::as_file(data, size, "results");
  for (int reader = 0; reader < 3; ++reader) {
    try {
      if (reader == 0) (void)grainwave::results::read_summary(file);
      if (reader == 1) (void)grainwave::results::read_checks(file);
      if (reader == 2) {
        const grainwave::results::StageTable t = grainwave::results::StageTable::read(file);
        for (const std::string& name : t.columns()) (void)t.column(name);
      }
    } catch (const std::runtime_error&) {
    }
  }
  return 0;
}
