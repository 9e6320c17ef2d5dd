# The `grainwave` program: one file per subcommand, each registering itself (command.hpp), so
# adding a command touches no shared file.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(grainwave ${cli_sources})
target_link_libraries(grainwave PRIVATE grainwave::verification grainwave::reports CLI11::CLI11)
target_compile_definitions(grainwave PRIVATE
  GRAINWAVE_VERSION="${PROJECT_VERSION}"
  GRAINWAVE_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  GRAINWAVE_YAML_CPP_VERSION="${yaml-cpp_VERSION}")
set_target_properties(grainwave PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The command-line front end only parses options and calls the libraries: -O1 cuts the cost of
# compiling its header-only dependencies (CLI11, fmt, nlohmann/json) by a third (-O3: 26 CPU s for
# app/fjaer.cpp) without slowing any run.
target_compile_options(grainwave PRIVATE -O1)
target_precompile_headers(grainwave PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <fmt/core.h>)
grainwave_include_root(grainwave PRIVATE app)
