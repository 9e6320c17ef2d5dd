grainwave_test(FILE test_dependencies.cpp LABELS unit LIBS grainwave::reports)
grainwave_test(FILE test_report.cpp LABELS unit LIBS grainwave::reports)
grainwave_test(FILE test_results_report.cpp LABELS unit LIBS grainwave::reports)
grainwave_test(FILE test_confinement_figures.cpp LABELS unit LIBS grainwave::reports)
