# Tests (GoogleTest).
#
# Convention: every directory test/<theme>/ (except support/, data/ and
# consumer/) whose *.cpp files are globbed becomes ONE executable
# test_<theme>, linked with GTest::gtest_main, the package, the warnings and,
# when test/support/*.cpp exist, the static library intrinsic_test_support.
# Every test is labelled <theme>, except a test whose full name (Suite.Test)
# contains "Slow", which is labelled <theme>_slow instead. ctest matches labels
# by regular expression, so `-L <theme>` selects both and `-LE slow` skips the
# slow ones (as `scripts/test.sh --sanitize` does). One label only: lists do
# not survive gtest_discover_tests' PROPERTIES.
#
# Compile definitions available to every test translation unit:
#   INTRINSIC_SOURCE_DIR       the source tree
#   INTRINSIC_BINARY_DIR       the build tree (scratch files go below it)
#   INTRINSIC_TEST_DATA_DIR    test/data
#   INTRINSIC_CGAL_MESHES_DIR  CGAL's data meshes (may not exist: skip then)
#   INTRINSIC_CLI_PATH         path of the `intrinsic` executable (only when
#                              the CLI target exists)
# `#include "support/<header>.h"` reaches test/support/.

find_package(GTest REQUIRED)
include(GoogleTest)

set(_intrinsic_test_definitions
  INTRINSIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  INTRINSIC_BINARY_DIR="${PROJECT_BINARY_DIR}"
  INTRINSIC_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/test/data"
  INTRINSIC_CGAL_MESHES_DIR="${INTRINSIC_CGAL_MESHES_DIR}")
if(TARGET intrinsic)
  list(APPEND _intrinsic_test_definitions INTRINSIC_CLI_PATH="$<TARGET_FILE:intrinsic>")
endif()

# --- shared support code -------------------------------------------------
file(GLOB _intrinsic_support_sources CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp")
list(FILTER _intrinsic_support_sources EXCLUDE REGEX "/precompiled_headers\\.cpp$")
if(_intrinsic_support_sources)
  add_library(intrinsic_test_support STATIC ${_intrinsic_support_sources})
  intrinsic_configure_target(intrinsic_test_support)
  target_include_directories(intrinsic_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(intrinsic_test_support PUBLIC GTest::gtest)
  target_compile_definitions(intrinsic_test_support PRIVATE ${_intrinsic_test_definitions})
endif()

# --- precompiled headers ------------------------------------------------------
# One precompiled header (support/precompiled_headers.h) built by an object
# library with the test executables' flags and reused by all of them: it saves
# the parsing of CGAL, GoogleTest and the package in each translation unit,
# a third of the sanitizer build. -Winvalid-pch (an error with -Werror) says
# when a target's flags no longer match it.
option(INTRINSIC_PRECOMPILED_HEADERS "Precompile the headers common to the tests" ON)
if(INTRINSIC_PRECOMPILED_HEADERS)
  add_library(intrinsic_test_precompiled OBJECT support/precompiled_headers.cpp)
  intrinsic_configure_target(intrinsic_test_precompiled)
  target_include_directories(intrinsic_test_precompiled PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(intrinsic_test_precompiled PRIVATE GTest::gtest)
  target_compile_definitions(intrinsic_test_precompiled PRIVATE ${_intrinsic_test_definitions})
  target_precompile_headers(intrinsic_test_precompiled PRIVATE
    "${CMAKE_CURRENT_SOURCE_DIR}/support/precompiled_headers.h")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(intrinsic_test_precompiled PRIVATE -Winvalid-pch)
  endif()
endif()

# --- the CLI's tests from another build ------------------------------------
# The CLI tests only drive the `intrinsic` executable (a subprocess): what the
# sanitizers must instrument is the CLI, not the drivers. With
# INTRINSIC_CLI_TEST_DRIVER (a test_cli executable of another build, as
# scripts/test.sh --sanitize passes the Release one), test/cli is not built
# here; the driver runs against this build's CLI, in shards, without its slow
# tests (labels cli, like the built ones).
set(INTRINSIC_CLI_TEST_DRIVER "" CACHE FILEPATH
  "A test_cli executable of another build to run against this build's CLI instead of building test/cli")
set(INTRINSIC_CLI_TEST_SHARDS 4 CACHE STRING "ctest entries the CLI test driver is split into")
function(intrinsic_add_cli_test_shards)
  if(NOT TARGET intrinsic)
    message(FATAL_ERROR "INTRINSIC_CLI_TEST_DRIVER needs the CLI (INTRINSIC_BUILD_EXAMPLES=ON)")
  endif()
  if(NOT EXISTS "${INTRINSIC_CLI_TEST_DRIVER}")
    message(FATAL_ERROR "INTRINSIC_CLI_TEST_DRIVER: no file '${INTRINSIC_CLI_TEST_DRIVER}'")
  endif()
  set(_sanitized 0)
  if(INTRINSIC_SANITIZE)
    set(_sanitized 1)
  endif()
  math(EXPR _last "${INTRINSIC_CLI_TEST_SHARDS} - 1")
  foreach(_i RANGE ${_last})
    add_test(NAME cli_driver_shard_${_i}
      COMMAND "${INTRINSIC_CLI_TEST_DRIVER}" "--gtest_filter=-*Slow*")
    set_tests_properties(cli_driver_shard_${_i} PROPERTIES
      LABELS cli
      ENVIRONMENT "INTRINSIC_CLI=$<TARGET_FILE:intrinsic>;INTRINSIC_CLI_SANITIZED=${_sanitized};GTEST_TOTAL_SHARDS=${INTRINSIC_CLI_TEST_SHARDS};GTEST_SHARD_INDEX=${_i}")
  endforeach()
endfunction()

# --- one executable per theme ----------------------------------------------
file(GLOB _intrinsic_test_children LIST_DIRECTORIES true CONFIGURE_DEPENDS
  RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT _intrinsic_test_children)
foreach(_theme IN LISTS _intrinsic_test_children)
  if(NOT IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${_theme}"
     OR _theme MATCHES "^(support|data|consumer)$" OR _theme MATCHES "^\\.")
    continue()
  endif()
  file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${_theme}/*.cpp")
  # The libFuzzer targets (fuzz/fuzz_<target>.cpp) are built by scripts/fuzz.sh.
  list(FILTER _sources EXCLUDE REGEX "/fuzz/fuzz_[^/]*\\.cpp$")
  # Under the sanitizers the slow tests are not run (scripts/test.sh): a file
  # holding only slow tests is not compiled there either.
  if(INTRINSIC_SANITIZE)
    foreach(_source IN LISTS _sources)
      file(STRINGS "${_source}" _tests REGEX "^(TEST|TEST_F|TEST_P|TYPED_TEST)\\(")
      set(_fast "${_tests}")
      list(FILTER _fast EXCLUDE REGEX "Slow")
      if(_tests AND NOT _fast)
        list(REMOVE_ITEM _sources "${_source}")
      endif()
    endforeach()
  endif()
  if(NOT _sources)
    continue()
  endif()
  set(_target test_${_theme})
  if(_theme STREQUAL "cli" AND INTRINSIC_CLI_TEST_DRIVER)
    intrinsic_add_cli_test_shards()
    continue()
  endif()
  intrinsic_add_executable(${_target} ${_sources})
  target_include_directories(${_target} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${_target} PRIVATE GTest::gtest GTest::gtest_main)
  if(TARGET intrinsic_test_support)
    target_link_libraries(${_target} PRIVATE intrinsic_test_support)
  endif()
  target_compile_definitions(${_target} PRIVATE ${_intrinsic_test_definitions})
  if(INTRINSIC_PRECOMPILED_HEADERS)
    target_precompile_headers(${_target} REUSE_FROM intrinsic_test_precompiled)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${_target} PRIVATE -Winvalid-pch)
    endif()
  endif()
  if(TARGET intrinsic)
    # The tests run the CLI; only the link waits for it, not the compilation
    # (add_dependencies would hold every test translation unit until the CLI,
    # the longest one, is built).
    set_property(TARGET ${_target} APPEND PROPERTY LINK_DEPENDS "$<TARGET_FILE:intrinsic>")
  endif()
  gtest_discover_tests(${_target}
    TEST_FILTER "-*Slow*"
    DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS "${_theme}")
  gtest_discover_tests(${_target}
    TEST_FILTER "*Slow*"
    DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS "${_theme}_slow")
endforeach()

# test/cli/test_cli_view.cpp decodes Chromium's PNG screenshots with zlib.
if(TARGET test_cli)
  find_package(ZLIB REQUIRED)
  target_link_libraries(test_cli PRIVATE ZLIB::ZLIB)
endif()

# --- install + find_package consumer -----------------------------------------
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DINTRINSIC_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
    -DCONFIG=$<CONFIG>
    -DGENERATOR=${CMAKE_GENERATOR}
    -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 600)
