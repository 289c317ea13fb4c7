# Examples: every examples/*.cpp is one executable named after the file;
# examples/cli/*.cpp together form the `intrinsic` command-line tool.
# Executables land in ${CMAKE_BINARY_DIR}/bin.

# INTRINSIC_BUILD_EXAMPLE_PROGRAMS=OFF builds the CLI only (the sanitizer build
# of scripts/test.sh: the examples call the library the tests already check
# there, and each is a translation unit of its own). Examples read their
# default inputs from INTRINSIC_EXAMPLES_DATA_DIR (examples/data).
option(INTRINSIC_BUILD_EXAMPLE_PROGRAMS "Build the example programs (the CLI is built with INTRINSIC_BUILD_EXAMPLES)" ON)
if(INTRINSIC_BUILD_EXAMPLE_PROGRAMS)
  file(GLOB _intrinsic_example_sources CONFIGURE_DEPENDS
    "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  foreach(_src IN LISTS _intrinsic_example_sources)
    get_filename_component(_name "${_src}" NAME_WE)
    intrinsic_add_executable(${_name} "${_src}")
    target_compile_definitions(${_name} PRIVATE INTRINSIC_EXAMPLES_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
    set_property(GLOBAL APPEND PROPERTY INTRINSIC_EXAMPLE_TARGETS ${_name})
  endforeach()
  if(INTRINSIC_BUILD_TESTS)
    # CTest runs each example on its bundled input and reads its output: an
    # example checks its own results and prints "checks passed" only when they
    # hold. (Testing is enabled here because the top level enables it after
    # this directory.)
    enable_testing()
    include(example_tests.cmake)
  endif()
endif()

file(GLOB _intrinsic_cli_sources CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
if(_intrinsic_cli_sources)
  intrinsic_add_executable(intrinsic ${_intrinsic_cli_sources})
  target_include_directories(intrinsic PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/cli")
  target_compile_definitions(intrinsic PRIVATE INTRINSIC_VERSION="${PROJECT_VERSION}")
  # three.js, compiled in for `intrinsic view` (cmake/IntrinsicThreeJs.cmake).
  include("${PROJECT_SOURCE_DIR}/cmake/IntrinsicThreeJs.cmake")
  intrinsic_add_three_js(intrinsic)
  install(TARGETS intrinsic RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
