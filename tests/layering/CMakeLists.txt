# The layers are enforced by the build (each library's include root, cmake/GrainwaveTargets.cmake):
# a wrong-way include must fail to compile, with the compiler saying the header is not there. Each
# case is an object library outside `all`, built by its ctest; the controls must build.
function(layering_case name library expect)
  add_library(layering_${name} OBJECT EXCLUDE_FROM_ALL ${name}.cpp)
  target_link_libraries(layering_${name} PRIVATE ${library})
  add_test(NAME Layering.${name}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target layering_${name})
  # One build of the tree at a time (two ninja runs in one folder would race on its logs).
  set_tests_properties(Layering.${name} PROPERTIES LABELS regression RESOURCE_LOCK build-tree
                       TIMEOUT 300)
  if(expect STREQUAL "refused")
    set_tests_properties(Layering.${name} PROPERTIES
                         PASS_REGULAR_EXPRESSION "No such file or directory")
  endif()
endfunction()

layering_case(reports_includes_engine grainwave::reports refused)
layering_case(reports_includes_verification grainwave::reports refused)
layering_case(dem_includes_lab grainwave::dem refused)
layering_case(results_includes_signal grainwave::results refused)
layering_case(reports_includes_results grainwave::reports builds)
layering_case(lab_includes_engine grainwave::lab builds)

# The same rules over the whole include graph, with what a link cannot tell apart (the engine's
# private headers, '..' paths): tests/hygiene/check_layers.py, and its own test.
add_test(NAME Layering.include_graph
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/hygiene/check_layers.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME Layering.include_graph_rules
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/hygiene/test_check_layers.py)
set_tests_properties(Layering.include_graph Layering.include_graph_rules PROPERTIES
                     LABELS regression)

# The report links the results schema and nothing of the engine, the lab, the reference models,
# the signal module or the verification layer (its link libraries, as the build sees them).
add_test(NAME Layering.reports_links_only_results
         COMMAND ${CMAKE_COMMAND} "-DLIBS=$<TARGET_PROPERTY:grainwave_reports,LINK_LIBRARIES>"
                 "-DDEPS=$<TARGET_PROPERTY:grainwave_results,LINK_LIBRARIES>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_report_links.cmake)
set_tests_properties(Layering.reports_links_only_results PROPERTIES LABELS regression)
