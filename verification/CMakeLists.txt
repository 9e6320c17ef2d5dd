# Suites, case files and their keys, case kinds, the case runner, measurements and checks.
include(EmbedSuites)
set(embedded_suites_cpp ${PROJECT_BINARY_DIR}/generated/embedded_suites.cpp)
grainwave_embed_suites(${embedded_suites_cpp})

file(GLOB lib_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(grainwave_verification STATIC ${lib_sources} ${embedded_suites_cpp}
  ${GRAINWAVE_GIT_INFO_CPP})
add_library(grainwave::verification ALIAS grainwave_verification)
add_dependencies(grainwave_verification grainwave_git_info)
target_link_libraries(grainwave_verification PUBLIC grainwave_options grainwave::lab
  grainwave::analytic grainwave::signal grainwave::results yaml-cpp nlohmann_json::nlohmann_json
  fmt::fmt)
grainwave_include_root(grainwave_verification PUBLIC verification)
target_compile_definitions(grainwave_verification PRIVATE
  GRAINWAVE_VERSION_STRING="${PROJECT_VERSION}")
# The header-only libraries nearly every file here parses (~3 s a file).
target_precompile_headers(grainwave_verification PRIVATE
  <nlohmann/json.hpp> <fmt/core.h> <Eigen/Core> <Eigen/Geometry>
  <algorithm> <cmath> <filesystem> <limits> <map> <string> <vector>)

