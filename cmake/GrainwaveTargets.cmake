# Common compile options and the helpers every module folder uses.
include_guard(GLOBAL)

add_library(grainwave_options INTERFACE)
target_compile_options(grainwave_options INTERFACE -Wall -Wextra -Wpedantic)
# No fused multiply-add unless the code asks for one: GCC's default (-ffp-contract=fast) fuses
# where its optimiser sees a multiply feeding an add, so the AVX-512 kernels (and any -march
# build) rounded differently at -O1 and -O3 (tests/golden: the state hashes moved).
target_compile_options(grainwave_options INTERFACE -ffp-contract=off)
if(GRAINWAVE_WERROR)
  target_compile_options(grainwave_options INTERFACE -Werror)
endif()
if(GRAINWAVE_SANITIZE)
  target_compile_options(grainwave_options INTERFACE -fsanitize=address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(grainwave_options INTERFACE -fsanitize=address,undefined)
endif()
if(GRAINWAVE_FUZZ)
  # Every library instrumented for coverage-guided fuzzing, with the sanitizers that turn silent
  # corruption into a report; the targets themselves link -fsanitize=fuzzer (tests/fuzz/).
  target_compile_options(grainwave_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(grainwave_options INTERFACE -fsanitize=address,undefined)
endif()
if(GRAINWAVE_NATIVE)
  # GRAINWAVE_NATIVE_FLAGS: the bench-avx2 preset adds -mno-avx512f, an AVX2 machine's build.
  separate_arguments(native_flags UNIX_COMMAND "${GRAINWAVE_NATIVE_FLAGS}")
  target_compile_options(grainwave_options INTERFACE ${native_flags})
endif()

# grainwave_include_root(TARGET SCOPE NAME): NAME's include root, build/include/NAME, holding one
# link, NAME -> the folder NAME of the sources. A file sees "x/y.hpp" only for the libraries its
# target links (their roots come with them), so a wrong-way include (dem including lab, reports
# including the engine) fails to build. tests/hygiene/check_layers.py checks the same rules over
# the include graph, and the Layering tests build a wrong-way include to see it fail.
function(grainwave_include_root target scope name)
  set(root ${PROJECT_BINARY_DIR}/include/${name})
  if(NOT IS_SYMLINK ${root}/${name})
    file(MAKE_DIRECTORY ${root})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${name} ${root}/${name} SYMBOLIC)
  endif()
  target_include_directories(${target} ${scope} ${root})
endfunction()

# grainwave_module(NAME dem LIBS ...): library grainwave_<NAME> (alias grainwave::<NAME>) from
# every .cpp in the module folder (top level and subfolders), headers included as "<NAME>/x.hpp".
function(grainwave_module)
  cmake_parse_arguments(M "" "NAME" "LIBS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(grainwave_${M_NAME} STATIC ${sources})
  add_library(grainwave::${M_NAME} ALIAS grainwave_${M_NAME})
  target_link_libraries(grainwave_${M_NAME} PUBLIC grainwave_options ${M_LIBS})
  grainwave_include_root(grainwave_${M_NAME} PUBLIC ${M_NAME})
endfunction()

# The tests' own helpers, included as "tests/<folder>/x.hpp" (tests may use every layer; the
# probe bench borrows their specimen).
add_library(grainwave_test_headers INTERFACE)
grainwave_include_root(grainwave_test_headers INTERFACE tests)

# One precompiled header for every test executable: GoogleTest, nlohmann/json, Eigen, fmt and
# the standard headers the tests use. They take ~4 s of parsing per test file (a third to a half
# of its compile), eighty times per build. Every test gets the same usage requirements as this
# target (OpenMP, the header-only libraries), so that GCC accepts the header in each of them
# (-Winvalid-pch says so when it does not: the file then compiles without it, only slower).
if(GRAINWAVE_BUILD_TESTS)
  add_library(grainwave_test_pch OBJECT ${PROJECT_SOURCE_DIR}/cmake/test_pch.cpp)
  add_library(grainwave_test_pch_deps INTERFACE)
  target_link_libraries(grainwave_test_pch_deps INTERFACE grainwave_options grainwave_test_headers
                        GTest::gtest
                        nlohmann_json::nlohmann_json Eigen3::Eigen fmt::fmt OpenMP::OpenMP_CXX)
  target_compile_options(grainwave_test_pch_deps INTERFACE -Winvalid-pch)
  target_link_libraries(grainwave_test_pch PRIVATE grainwave_test_pch_deps)
  target_precompile_headers(grainwave_test_pch PRIVATE
    <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Core> <Eigen/Geometry> <fmt/core.h>
    <algorithm> <array> <cmath> <filesystem> <fstream> <limits> <map> <memory> <numbers>
    <sstream> <string> <vector>)
endif()

# grainwave_test(FILE test_x.cpp LABELS unit LIBS grainwave::dem): one GoogleTest executable per
# test file, each test case registered with ctest under the given labels.
function(grainwave_test)
  cmake_parse_arguments(T "" "FILE;TIMEOUT" "LABELS;LIBS" ${ARGN})
  get_filename_component(stem ${T_FILE} NAME_WE)
  get_filename_component(dir ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  set(target ${dir}_${stem})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  add_executable(${target} ${T_FILE})
  target_link_libraries(${target} PRIVATE grainwave_options ${T_LIBS} GTest::gtest_main
                        grainwave_test_pch_deps)
  target_precompile_headers(${target} REUSE_FROM grainwave_test_pch)
  # ctest -j2 runs two test processes on two cores, each with two OpenMP threads: libgomp's
  # default spin-waiting at barriers then burns the core the other process needs (two probe tests
  # side by side took 52 s each instead of 2 s). Results do not depend on the policy.
  gtest_discover_tests(${target}
    TEST_PREFIX "${dir}."
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT} ENVIRONMENT "OMP_WAIT_POLICY=passive"
    DISCOVERY_TIMEOUT 60)
  # The sanitizer run (make test-asan) builds only the executables of unit tests.
  if("unit" IN_LIST T_LABELS)
    add_dependencies(unit-tests ${target})
  endif()
endfunction()
