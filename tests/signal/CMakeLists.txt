grainwave_test(FILE test_dependencies.cpp LABELS unit LIBS grainwave::signal)
grainwave_test(FILE test_fft.cpp LABELS unit LIBS grainwave::signal)
grainwave_test(FILE test_wavelets.cpp LABELS unit LIBS grainwave::signal)
grainwave_test(FILE test_pickers.cpp LABELS unit LIBS grainwave::signal)
