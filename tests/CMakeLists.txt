# GoogleTest suites, one folder per module. Labels: unit (ms), regression (small runs vs stored
# numbers), verification (vs analytic results), long (kept out of CI).
# Every executable with unit tests (grainwave_test adds them): what the sanitizer preset builds.
add_custom_target(unit-tests)
add_subdirectory(dem)
add_subdirectory(analytic)
add_subdirectory(signal)
add_subdirectory(verification)
add_subdirectory(reports)
