# Fuzz targets (tests/fuzz/README.md). Under the fuzz preset (GRAINWAVE_FUZZ, clang) each is a
# libFuzzer executable fuzz_<target>; in every other build it is linked with regression_main.cpp
# and run by ctest on its stored inputs: the seed corpus and every crash fuzzing found.
set(fuzz_targets case_file suite_file sphere_file trace_csv results_folder snapshot path_state
  sweep_spec calibrate_spec)
add_custom_target(fuzz-targets)
foreach(t ${fuzz_targets})
  if(GRAINWAVE_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE grainwave::verification grainwave_test_headers)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz-targets fuzz_${t})
  else()
    add_executable(fuzz_regression_${t} fuzz_${t}.cpp regression_main.cpp)
    target_link_libraries(fuzz_regression_${t} PRIVATE grainwave::verification grainwave_test_headers)
    add_test(NAME fuzz.${t}.stored-inputs
             COMMAND fuzz_regression_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set_tests_properties(fuzz.${t}.stored-inputs PROPERTIES LABELS unit TIMEOUT 300)
    add_dependencies(unit-tests fuzz_regression_${t})
  endif()
endforeach()
