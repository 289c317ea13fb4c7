# CTest `install_consumer`: installs the project from its build tree into a
# scratch prefix, then configures, builds and runs test/consumer against the
# installed package (find_package(Intrinsic_triangulations)).
#
#   cmake -DINTRINSIC_BINARY_DIR=<build> -DCONSUMER_SOURCE_DIR=<test/consumer>
#         -DWORK_DIR=<scratch> [-DCONFIG=<cfg>] [-DGENERATOR=<gen>]
#         [-DMAKE_PROGRAM=<prog>] [-DCXX_COMPILER=<cxx>] -P run_consumer_test.cmake
foreach(var INTRINSIC_BINARY_DIR CONSUMER_SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer_test.cmake: ${var} is not set")
  endif()
endforeach()

set(prefix "${WORK_DIR}/prefix")
set(build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run step)
  execute_process(COMMAND ${ARGN}
    RESULT_VARIABLE result
    OUTPUT_VARIABLE out
    ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "install_consumer: ${step} failed (${result})\n"
      "command: ${cmd}\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

# 1. Install.
set(config_args "")
if(DEFINED CONFIG AND NOT CONFIG STREQUAL "")
  set(config_args --config "${CONFIG}")
endif()
run("install" "${CMAKE_COMMAND}" --install "${INTRINSIC_BINARY_DIR}" --prefix "${prefix}" ${config_args})

foreach(f
    "include/CGAL/Intrinsic_triangulations/exceptions.h")
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "install_consumer: ${f} was not installed")
  endif()
endforeach()

# 2. Configure the consumer against the installed package only. An empty
#    build type compiles without optimisation: the fastest build.
set(configure_args -S "${CONSUMER_SOURCE_DIR}" -B "${build}"
  "-DCMAKE_PREFIX_PATH=${prefix}"
  "-DCMAKE_BUILD_TYPE=")
if(DEFINED GENERATOR AND NOT GENERATOR STREQUAL "")
  list(APPEND configure_args -G "${GENERATOR}")
endif()
if(DEFINED MAKE_PROGRAM AND NOT MAKE_PROGRAM STREQUAL "")
  list(APPEND configure_args "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
if(DEFINED CXX_COMPILER AND NOT CXX_COMPILER STREQUAL "")
  list(APPEND configure_args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
run("configure" "${CMAKE_COMMAND}" ${configure_args})

# 3. Build.
run("build" "${CMAKE_COMMAND}" --build "${build}" ${config_args})

# 4. Run.
set(consumer_exe "")
foreach(candidate "${build}/consumer" "${build}/${CONFIG}/consumer"
                  "${build}/consumer.exe" "${build}/${CONFIG}/consumer.exe")
  if(NOT consumer_exe AND EXISTS "${candidate}" AND NOT IS_DIRECTORY "${candidate}")
    set(consumer_exe "${candidate}")
  endif()
endforeach()
if(NOT consumer_exe)
  message(FATAL_ERROR "install_consumer: consumer executable not found in ${build}")
endif()
run("run" "${consumer_exe}")
message(STATUS "install_consumer: ${step_output}")
