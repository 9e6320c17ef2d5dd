// Fuzz target: a sweep spec (YAML) through parse_sweep_spec, which reads every run's case file
// with its overrides by read_case — documented errors ConfigError (file, line, key) and, as
// read_case's, SphereFileError.
#include "tests/fuzz/fuzz_support.hpp"
#include "verification/config.hpp"
#include "verification/sphere_file.hpp"
#include "verification/sweep_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace gv = grainwave::verification;
  try {
    (void)gv::parse_sweep_spec(grainwave::fuzz::text_of(data, size), "sweep.yaml");
  } catch (const gv::ConfigError&) {
  } catch (const gv::SphereFileError&) {
  }
  return 0;
}
