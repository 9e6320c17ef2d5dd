# GoogleTest suites, one folder per module. Labels: unit (ms), regression (small runs vs stored
# numbers), verification (vs analytic results), long (kept out of CI).
# Every executable with unit tests (grainwave_test adds them): what the sanitizer preset builds.
add_custom_target(unit-tests)
add_subdirectory(common)
add_subdirectory(results)
add_subdirectory(dem)
add_subdirectory(lab)
add_subdirectory(golden)
add_subdirectory(analytic)
add_subdirectory(signal)
add_subdirectory(verification)
add_subdirectory(reports)
add_subdirectory(fuzz)
add_subdirectory(layering)

# No shell anywhere in the product (issue 25): the binary's imported calls are checked.
add_test(NAME NoShell.BinaryImportsNoShellCall
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DBINARY=$<TARGET_FILE:grainwave>
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_no_shell.cmake)
set_tests_properties(NoShell.BinaryImportsNoShellCall PROPERTIES LABELS unit)

# Comments and documents name only files that exist (tests/hygiene/check_file_references.py).
add_test(NAME Hygiene.file_references
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hygiene/check_file_references.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(Hygiene.file_references PROPERTIES LABELS regression)

# Hygiene: no source file over 800 lines and no function over 150 outside tests (Universal Ctags).
add_test(NAME Hygiene.sizes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hygiene/check_sizes.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(Hygiene.sizes PROPERTIES LABELS regression)

# The places the law table generates name no law themselves (README "Adding a contact law").
add_test(NAME Hygiene.law_registration
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hygiene/check_law_registration.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(Hygiene.law_registration PROPERTIES LABELS regression)
