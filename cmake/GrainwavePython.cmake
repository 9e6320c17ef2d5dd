# The optional Python module (python/): built when pybind11 (pybind11-dev) and Debian's Python
# headers (python3-dev) are found, against the interpreter GRAINWAVE_PYTHON_EXECUTABLE (Debian's
# /usr/bin/python3 by default, not whichever python3 comes first on PATH: the module must load in
# the interpreter the tests and the README use). Sets GRAINWAVE_PYTHON_FOUND.
include_guard(GLOBAL)
set(GRAINWAVE_PYTHON_FOUND OFF)
if(NOT GRAINWAVE_PYTHON)
  return()
endif()
# A sanitized extension loads only into a python that preloads the sanitizer runtime, so the
# sanitizer and fuzz builds leave the module out.
if(GRAINWAVE_SANITIZE OR GRAINWAVE_FUZZ)
  message(STATUS "grainwave: Python module off in sanitizer builds")
  return()
endif()
set(GRAINWAVE_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "The Python interpreter the grainwave module is built for")
set(Python_EXECUTABLE ${GRAINWAVE_PYTHON_EXECUTABLE})
find_package(Python 3.9 QUIET COMPONENTS Interpreter Development.Module)
if(NOT Python_FOUND)
  message(STATUS "grainwave: Python module off (no Python headers for "
                 "${GRAINWAVE_PYTHON_EXECUTABLE}; Debian package python3-dev)")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "grainwave: Python module off (pybind11 not found; Debian package pybind11-dev)")
  return()
endif()
set(GRAINWAVE_PYTHON_FOUND ON)
message(STATUS "grainwave: Python module on (pybind11 ${pybind11_VERSION}, ${Python_EXECUTABLE})")
