# Golden tests (README.md here): stored runs replayed for every pair-kernel path of the host.
grainwave_test(FILE test_golden.cpp LABELS unit golden LIBS grainwave::dem)
target_compile_definitions(golden_test_golden PRIVATE
                           GRAINWAVE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
