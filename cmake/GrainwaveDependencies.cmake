# Every dependency is a Debian 12 package; a missing one stops configuration naming the package.
include_guard(GLOBAL)

function(grainwave_missing what debian_package)
  message(FATAL_ERROR
    "grainwave: ${what} not found. Install the Debian package '${debian_package}':\n"
    "  apt-get install ${debian_package}\n"
    "or run scripts/setup (it installs everything grainwave needs).")
endfunction()

find_package(Eigen3 3.4 CONFIG QUIET)
if(NOT Eigen3_FOUND)
  grainwave_missing("Eigen3" libeigen3-dev)
endif()

find_package(SUNDIALS 6 CONFIG QUIET COMPONENTS cvode nvecserial)
if(NOT SUNDIALS_FOUND)
  grainwave_missing("SUNDIALS (CVODE, v6)" libsundials-dev)
endif()

find_package(PkgConfig QUIET)
if(NOT PKG_CONFIG_FOUND)
  grainwave_missing("pkg-config" pkg-config)
endif()
pkg_check_modules(FFTW3 QUIET IMPORTED_TARGET fftw3)
if(NOT FFTW3_FOUND)
  grainwave_missing("FFTW3" libfftw3-dev)
endif()

find_package(GSL QUIET)
if(NOT GSL_FOUND)
  grainwave_missing("GSL" libgsl-dev)
endif()

find_package(yaml-cpp CONFIG QUIET)
if(NOT yaml-cpp_FOUND)
  grainwave_missing("yaml-cpp" libyaml-cpp-dev)
endif()

find_package(nlohmann_json 3 CONFIG QUIET)
if(NOT nlohmann_json_FOUND)
  grainwave_missing("nlohmann-json" nlohmann-json3-dev)
endif()

find_package(CLI11 CONFIG QUIET)
if(NOT CLI11_FOUND)
  grainwave_missing("CLI11" libcli11-dev)
endif()

find_package(fmt CONFIG QUIET)
if(NOT fmt_FOUND)
  grainwave_missing("fmt" libfmt-dev)
endif()

find_package(OpenMP QUIET COMPONENTS CXX)
if(NOT OpenMP_CXX_FOUND)
  grainwave_missing("OpenMP (libgomp)" g++)
endif()

find_program(GNUPLOT_EXECUTABLE gnuplot)
if(NOT GNUPLOT_EXECUTABLE)
  grainwave_missing("gnuplot (report figures)" gnuplot-nox)
endif()

if(GRAINWAVE_BUILD_TESTS)
  find_package(GTest CONFIG QUIET)
  if(NOT GTest_FOUND)
    grainwave_missing("GoogleTest" libgtest-dev)
  endif()
  include(GoogleTest)
endif()

# The versions actually linked, for `grainwave --version` (runtime versions are queried too).
set(GRAINWAVE_DEP_VERSIONS
  "Eigen ${Eigen3_VERSION}; SUNDIALS ${SUNDIALS_VERSION}; FFTW ${FFTW3_VERSION}; GSL ${GSL_VERSION}; yaml-cpp ${yaml-cpp_VERSION}; nlohmann-json ${nlohmann_json_VERSION}; CLI11 ${CLI11_VERSION}; fmt ${fmt_VERSION}; OpenMP ${OpenMP_CXX_VERSION}")
