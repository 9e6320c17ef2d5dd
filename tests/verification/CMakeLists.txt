grainwave_test(FILE test_units.cpp LABELS unit LIBS grainwave::verification)
grainwave_test(FILE test_cli.cpp LABELS unit LIBS grainwave::verification)
target_compile_definitions(verification_test_cli PRIVATE GRAINWAVE_EXE="$<TARGET_FILE:grainwave>")
add_dependencies(verification_test_cli grainwave)
