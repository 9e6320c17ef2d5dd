# Library: suites, runner, cross-checks, units. Executable `grainwave`: one file per subcommand in
# cli/, each registering itself, so adding a command touches no shared file.
include(EmbedSuites)
set(embedded_suites_cpp ${PROJECT_BINARY_DIR}/generated/embedded_suites.cpp)
grainwave_embed_suites(${embedded_suites_cpp})

file(GLOB lib_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(grainwave_verification STATIC ${lib_sources} ${embedded_suites_cpp}
  ${GRAINWAVE_GIT_INFO_CPP})
add_library(grainwave::verification ALIAS grainwave_verification)
add_dependencies(grainwave_verification grainwave_git_info)
target_link_libraries(grainwave_verification PUBLIC grainwave_options grainwave::dem
  grainwave::analytic grainwave::signal yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(grainwave_verification PRIVATE
  GRAINWAVE_VERSION_STRING="${PROJECT_VERSION}")
# The header-only libraries nearly every file here parses (~3 s a file).
target_precompile_headers(grainwave_verification PRIVATE
  <nlohmann/json.hpp> <fmt/core.h> <Eigen/Core> <Eigen/Geometry>
  <algorithm> <cmath> <filesystem> <limits> <map> <string> <vector>)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(grainwave ${cli_sources})
target_link_libraries(grainwave PRIVATE grainwave::verification grainwave::reports CLI11::CLI11)
target_compile_definitions(grainwave PRIVATE
  GRAINWAVE_VERSION="${PROJECT_VERSION}"
  GRAINWAVE_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  GRAINWAVE_YAML_CPP_VERSION="${yaml-cpp_VERSION}")
set_target_properties(grainwave PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The command-line front end only parses options and calls the libraries: -O1 cuts the cost of
# compiling its header-only dependencies (CLI11, fmt, nlohmann/json) by a third (-O3: 26 CPU s for
# cli/fjaer.cpp) without slowing any run.
target_compile_options(grainwave PRIVATE -O1)
target_precompile_headers(grainwave PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <fmt/core.h>)
