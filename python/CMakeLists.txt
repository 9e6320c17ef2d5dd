# The grainwave Python module: the extension grainwave._core (pybind11, one binding file per
# concern in src/) beside the pure-Python package grainwave/, both in the build folder's python/
# (copied there at every build), so that build/release/python is an importable folder:
# scripts/python-path points Debian's python at it, the ctest below sets PYTHONPATH to it.
file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation or stripping, like the rest of the build.
pybind11_add_module(grainwave_python MODULE NO_EXTRAS ${binding_sources})
set(GRAINWAVE_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set(package_dir ${GRAINWAVE_PYTHON_DIR}/grainwave)
set_target_properties(grainwave_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(grainwave_python PRIVATE grainwave_options grainwave::verification)
grainwave_include_root(grainwave_python PRIVATE python)
target_compile_definitions(grainwave_python PRIVATE GRAINWAVE_VERSION="${PROJECT_VERSION}")
# The static libraries it links go into a shared object: position-independent code for them
# (the executables and tests keep their flags).
set_target_properties(grainwave_common grainwave_results grainwave_dem grainwave_lab
                      grainwave_analytic grainwave_signal grainwave_verification
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/grainwave/*.py)
set(package_copies)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${package_dir}/${name}
                     DEPENDS ${source} VERBATIM)
  list(APPEND package_copies ${package_dir}/${name})
endforeach()
add_custom_target(grainwave_python_package ALL DEPENDS ${package_copies})
add_dependencies(grainwave_python grainwave_python_package)

# The pytest suite (python/tests), with the interpreter the module was built for (Debian's
# /usr/bin/python3 by default) and this build's module first on its path.
if(GRAINWAVE_BUILD_TESTS)
  add_test(NAME Python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  # The README's example runs as written (into the build folder).
  add_test(NAME Python.example
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python_tour.py
                   ${PROJECT_BINARY_DIR}/python-tour
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(Python.pytest Python.example PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${GRAINWAVE_PYTHON_DIR};GRAINWAVE_BINARY=$<TARGET_FILE:grainwave>;OMP_WAIT_POLICY=passive")
endif()
