// Fuzz target: a stress path's saved state (what a checkpoint keeps besides the engine) through
// StressPath::restore_state — documented error SnapshotError, after which the path is unchanged.
#include "lab/stress_path.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace gd = grainwave::dem;
  namespace lab = grainwave::lab;
  lab::StressPath path(lab::triaxial_path(5e6, 5e8, 0.2, 0.01), {});
  try {
    path.restore_state(std::vector<unsigned char>(data, data + size));
    (void)path.save_state();
    (void)path.next_stage();
  } catch (const gd::SnapshotError&) {
  }
  return 0;
}
