#include "app/version.hpp"

#include <fmt/core.h>
#include <CLI/Version.hpp>

#include <nlohmann/json.hpp>
#include <string>

#include "analytic/dependencies.hpp"
#include "dem/engine/dependencies.hpp"
#include "reports/dependencies.hpp"
#include "signal/dependencies.hpp"
#include "verification/build_info.hpp"

namespace grainwave::cli {

std::string version_text() {
  std::string compiler;
#if defined(__clang__)
  compiler = fmt::format("Clang {}.{}.{}", __clang_major__, __clang_minor__, __clang_patchlevel__);
#elif defined(__GNUC__)
  compiler = fmt::format("GCC {}.{}.{}", __GNUC__, __GNUC_MINOR__, __GNUC_PATCHLEVEL__);
#else
  compiler = "unknown compiler";
#endif
  const std::string json_version =
      fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                  NLOHMANN_JSON_VERSION_PATCH);
  const std::string fmt_version =
      fmt::format("{}.{}.{}", FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100);
  std::string s;
  s += fmt::format("grainwave {} (commit {})\n", GRAINWAVE_VERSION,
                   grainwave::verification::git_commit());
  s += fmt::format("compiler: {}, C++{}, {} build\n", compiler, __cplusplus / 100 % 100,
                   GRAINWAVE_BUILD_TYPE);
  s += "linked:\n";
  s += "  dem:          " + grainwave::dem::dependency_versions() + "\n";
  s += "  analytic:     " + grainwave::analytic::dependency_versions() + "\n";
  s += "  signal:       " + grainwave::signal::dependency_versions() + "\n";
  s += "  verification: yaml-cpp " GRAINWAVE_YAML_CPP_VERSION ", nlohmann-json " + json_version +
       ", CLI11 " CLI11_VERSION ", fmt " + fmt_version + "\n";
  s += "  reports:      " + grainwave::reports::dependency_versions() + "\n";
  return s;
}

}  // namespace grainwave::cli
