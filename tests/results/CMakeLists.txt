grainwave_test(FILE test_results_folder.cpp LABELS unit LIBS grainwave::results)
