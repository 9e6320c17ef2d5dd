grainwave_test(FILE test_dependencies.cpp LABELS unit LIBS grainwave::dem)
grainwave_test(FILE test_li_fjaer_law.cpp LABELS unit LIBS grainwave::dem)
grainwave_test(FILE test_li_fjaer_failure.cpp LABELS unit LIBS grainwave::dem)
