grainwave_test(FILE test_units.cpp LABELS unit LIBS grainwave::verification)
grainwave_test(FILE test_cli.cpp LABELS unit LIBS grainwave::verification)
target_compile_definitions(verification_test_cli PRIVATE GRAINWAVE_EXE="$<TARGET_FILE:grainwave>")
add_dependencies(verification_test_cli grainwave)
grainwave_test(FILE test_moduli.cpp LABELS unit LIBS grainwave::verification)
grainwave_test(FILE test_sphere_file.cpp LABELS unit LIBS grainwave::verification)
target_compile_definitions(verification_test_sphere_file PRIVATE
  GRAINWAVE_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
grainwave_test(FILE test_config.cpp LABELS unit LIBS grainwave::verification)
