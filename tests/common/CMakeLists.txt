grainwave_test(FILE test_hash.cpp LABELS unit LIBS grainwave::common)
grainwave_test(FILE test_atomic_file.cpp LABELS unit LIBS grainwave::common)
grainwave_test(FILE test_byte_stream.cpp LABELS unit LIBS grainwave::common)
