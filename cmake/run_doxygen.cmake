# Runs Doxygen and fails when it reports any warning.
#   cmake -DDOXYGEN_EXECUTABLE=... -DDOXYFILE=... -DWARN_LOG=... -P run_doxygen.cmake
# The Doxyfile sets WARN_AS_ERROR=FAIL_ON_WARNINGS and WARN_LOGFILE=${WARN_LOG};
# the log is checked as well, so that a warning can never pass silently.
foreach(var DOXYGEN_EXECUTABLE DOXYFILE WARN_LOG)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_doxygen.cmake: ${var} is not set")
  endif()
endforeach()

file(REMOVE "${WARN_LOG}")
execute_process(
  COMMAND "${DOXYGEN_EXECUTABLE}" "${DOXYFILE}"
  RESULT_VARIABLE result
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)

set(warnings "")
if(EXISTS "${WARN_LOG}")
  file(READ "${WARN_LOG}" warnings)
  string(STRIP "${warnings}" warnings)
endif()
string(STRIP "${err}" err)

if(NOT result EQUAL 0 OR NOT warnings STREQUAL "" OR NOT err STREQUAL "")
  message("${out}")
  if(NOT err STREQUAL "")
    message("${err}")
  endif()
  if(NOT warnings STREQUAL "")
    message("Doxygen warnings (${WARN_LOG}):\n${warnings}")
  endif()
  message(FATAL_ERROR "Doxygen failed (exit code ${result}) or reported warnings")
endif()
message(STATUS "Doxygen manual built without warnings")
