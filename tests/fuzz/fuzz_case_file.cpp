// Fuzz target: a case file (YAML) through read_case — documented errors ConfigError (file, line,
// key) and SphereFileError (an import's packing).
#include "tests/fuzz/fuzz_support.hpp"
#include "verification/case_file.hpp"
#include "verification/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace gv = grainwave::verification;
  try {
    (void)gv::read_case(
        gv::ConfigSection::load_string(grainwave::fuzz::text_of(data, size), "case.yaml"));
  } catch (const gv::ConfigError&) {
  } catch (const gv::SphereFileError&) {
  }
  return 0;
}
