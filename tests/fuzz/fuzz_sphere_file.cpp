// Fuzz target: a packing through read_sphere_file — documented error SphereFileError.
#include "tests/fuzz/fuzz_support.hpp"
#include "verification/sphere_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace gv = grainwave::verification;
  const auto file = grainwave::fuzz::as_file(data, size, "spheres.txt");
  try {
    (void)gv::read_sphere_file(file.string());
  } catch (const gv::SphereFileError&) {
  }
  return 0;
}
