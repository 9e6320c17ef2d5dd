grainwave_test(FILE test_dependencies.cpp LABELS unit LIBS grainwave::dem)
