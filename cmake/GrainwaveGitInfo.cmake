# Writes build_info_generated.cpp at every build (only touched when the commit changes), so
# `grainwave --version` names the commit actually built without re-running CMake.
include_guard(GLOBAL)
set(GRAINWAVE_GIT_INFO_CPP ${PROJECT_BINARY_DIR}/generated/git_info.cpp)
add_custom_target(grainwave_git_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${GRAINWAVE_GIT_INFO_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteGitInfo.cmake
  BYPRODUCTS ${GRAINWAVE_GIT_INFO_CPP}
  COMMENT "" VERBATIM)
