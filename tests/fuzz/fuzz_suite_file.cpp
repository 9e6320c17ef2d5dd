// Fuzz target: a suite file (YAML) through parse_suite — documented error ConfigError.
#include "tests/fuzz/fuzz_support.hpp"
#include "verification/config.hpp"
#include "verification/sphere_file.hpp"
#include "verification/suite.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace gv = grainwave::verification;
  try {
    (void)gv::parse_suite(
        gv::ConfigSection::load_string(grainwave::fuzz::text_of(data, size), "suite.yaml"));
  } catch (const gv::ConfigError&) {
  } catch (const gv::SphereFileError&) {
  }
  return 0;
}
