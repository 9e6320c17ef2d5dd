foreach(test dependencies contact_laws plastic_overlap effective_medium physics_tables fjaer_model
        fits)
  grainwave_test(FILE test_${test}.cpp LABELS unit LIBS grainwave::analytic)
endforeach()
