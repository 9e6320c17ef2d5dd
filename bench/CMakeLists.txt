# Benchmarks: grainwave-bench (whole-run engine timings) is defined here with the engine.
# Never run as tests; see README.md beside this file.
add_executable(grainwave-bench grainwave_bench.cpp)
target_link_libraries(grainwave-bench PRIVATE grainwave_options grainwave::dem)
set_target_properties(grainwave-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# grainwave-probe-bench: wall cost of one dynamic probe (P + two S) at 4509 elements.
add_executable(grainwave-probe-bench probe_bench.cpp)
target_link_libraries(grainwave-probe-bench PRIVATE grainwave_options grainwave::lab
                      grainwave_test_headers)
set_target_properties(grainwave-probe-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# grainwave-strain-bench: wall cost of one local strain slice (paper Fig 16) at 4509 elements.
add_executable(grainwave-strain-bench strain_slice_bench.cpp)
target_link_libraries(grainwave-strain-bench PRIVATE grainwave_options grainwave::lab)
set_target_properties(grainwave-strain-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# grainwave-genesis-bench: specimen genesis phase by phase (steps, wall and CPU seconds, stats).
add_executable(grainwave-genesis-bench genesis_bench.cpp)
target_link_libraries(grainwave-genesis-bench PRIVATE grainwave_options grainwave::lab)
set_target_properties(grainwave-genesis-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
