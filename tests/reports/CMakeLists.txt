grainwave_test(FILE test_dependencies.cpp LABELS unit LIBS grainwave::reports)
grainwave_test(FILE test_report.cpp LABELS unit LIBS grainwave::reports)
grainwave_test(FILE test_results_report.cpp LABELS unit LIBS grainwave::reports)
grainwave_test(FILE test_confinement_figures.cpp LABELS unit LIBS grainwave::reports)

# A small real suite's report opened in headless Chromium at 1 400 px: verdict first, links
# resolve, no horizontal overflow, no blank figure
# (tests/reports/scripts/check_report_in_browser.py).
add_test(NAME Reports.browser
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_report_in_browser.py
    --run-suite ${CMAKE_CURRENT_SOURCE_DIR}/data/browser-suite.yaml
    --grainwave $<TARGET_FILE:grainwave> --work ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(Reports.browser PROPERTIES LABELS regression TIMEOUT 600)
grainwave_test(FILE test_case_figures.cpp LABELS unit LIBS grainwave::reports)
grainwave_test(FILE test_program.cpp LABELS unit LIBS grainwave::reports)
grainwave_test(FILE test_line_fit.cpp LABELS unit LIBS grainwave::reports grainwave::analytic)
