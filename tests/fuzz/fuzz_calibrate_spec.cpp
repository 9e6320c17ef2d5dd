// Fuzz target: a calibration spec (YAML) through parse_calibrate_spec, which reads every test's
// case with its overrides and the parameters by read_case — documented errors ConfigError (file,
// line, key) and, as read_case's, SphereFileError.
#include "tests/fuzz/fuzz_support.hpp"
#include "verification/calibrate_spec.hpp"
#include "verification/config.hpp"
#include "verification/sphere_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace gv = grainwave::verification;
  try {
    (void)gv::parse_calibrate_spec(grainwave::fuzz::text_of(data, size), "calibrate.yaml");
  } catch (const gv::ConfigError&) {
  } catch (const gv::SphereFileError&) {
  }
  return 0;
}
