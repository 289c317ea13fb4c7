# Examples: every examples/*.cpp is one executable named after the file;
# examples/cli/*.cpp together form the `intrinsic` command-line tool.
# Executables land in ${CMAKE_BINARY_DIR}/bin.

file(GLOB _intrinsic_example_sources CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(_src IN LISTS _intrinsic_example_sources)
  get_filename_component(_name "${_src}" NAME_WE)
  intrinsic_add_executable(${_name} "${_src}")
  set_property(GLOBAL APPEND PROPERTY INTRINSIC_EXAMPLE_TARGETS ${_name})
endforeach()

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
