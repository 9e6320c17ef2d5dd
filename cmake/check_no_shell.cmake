# ctest -P script: the binary BINARY imports none of the C library calls that start a shell
# (popen, system) or search PATH for a program to exec; external programs start with
# posix_spawn and an argument vector (common/program.hpp). NM: the toolchain's nm.
execute_process(COMMAND ${NM} -D --undefined-only ${BINARY}
                RESULT_VARIABLE status OUTPUT_VARIABLE symbols ERROR_VARIABLE error)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${BINARY}: ${error}")
endif()
if(NOT symbols MATCHES "posix_spawn")
  message(FATAL_ERROR "${BINARY} does not import posix_spawn: is this the grainwave binary?")
endif()
foreach(call popen system execlp execvp execvpe wordexp)
  if(symbols MATCHES "[ \t]${call}(@|\n)")
    message(FATAL_ERROR "${BINARY} imports ${call}: external programs must start without a shell")
  endif()
endforeach()
message(STATUS "${BINARY}: no shell-starting call imported")
