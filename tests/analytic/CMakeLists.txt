foreach(test dependencies contact_laws plastic_overlap effective_medium physics_tables fjaer_model
        fits least_squares)
  grainwave_test(FILE test_${test}.cpp LABELS unit LIBS grainwave::analytic)
endforeach()

# The `grainwave emt` and `grainwave fjaer` commands, run as a user would.
grainwave_test(FILE test_cli_models.cpp LABELS unit LIBS grainwave::analytic
               nlohmann_json::nlohmann_json)
target_compile_definitions(analytic_test_cli_models PRIVATE GRAINWAVE_EXE="$<TARGET_FILE:grainwave>")
add_dependencies(analytic_test_cli_models grainwave)
grainwave_test(FILE test_lattice.cpp LABELS unit LIBS grainwave::analytic)
grainwave_test(FILE test_plane_chain.cpp LABELS unit LIBS grainwave::analytic grainwave::signal)
