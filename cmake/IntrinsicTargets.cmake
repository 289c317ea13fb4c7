# Build settings for the project's own targets (examples, CLI, tests,
# benchmarks). Nothing here is exported or installed.
#
#   intrinsic_warnings   INTERFACE target: -Wall -Wextra -Wpedantic [-Werror]
#   intrinsic_sanitize   INTERFACE target: ASan + UBSan when INTRINSIC_SANITIZE
#   intrinsic_configure_target(<target>)
#                        links the package, the warnings and the sanitizers
#   intrinsic_add_executable(<name> <sources>...)
#                        add_executable + intrinsic_configure_target
#
# Third-party headers (CGAL, Eigen, Boost, GTest, benchmark) come from IMPORTED
# targets, hence are SYSTEM includes: their warnings do not count.

add_library(intrinsic_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(intrinsic_warnings INTERFACE -Wall -Wextra -Wpedantic)
  if(INTRINSIC_WERROR)
    target_compile_options(intrinsic_warnings INTERFACE -Werror)
  endif()
elseif(MSVC)
  target_compile_options(intrinsic_warnings INTERFACE /W4)
  if(INTRINSIC_WERROR)
    target_compile_options(intrinsic_warnings INTERFACE /WX)
  endif()
endif()

add_library(intrinsic_sanitize INTERFACE)
if(INTRINSIC_SANITIZE)
  set(_intrinsic_sanitize_flags
    -fsanitize=address,undefined
    -fno-omit-frame-pointer
    -fno-sanitize-recover=all
    # Recoverable only so that test/ubsan-suppressions.txt can silence a known
    # overflow inside CGAL's bundled CORE library (extLong); everywhere else
    # halt_on_error=1 (scripts/test.sh) still stops at the first report.
    -fsanitize-recover=signed-integer-overflow)
  target_compile_options(intrinsic_sanitize INTERFACE ${_intrinsic_sanitize_flags})
  target_link_options(intrinsic_sanitize INTERFACE ${_intrinsic_sanitize_flags})
  target_compile_definitions(intrinsic_sanitize INTERFACE INTRINSIC_SANITIZE=1)
endif()

function(intrinsic_configure_target target)
  get_target_property(_type ${target} TYPE)
  if(_type STREQUAL "STATIC_LIBRARY" OR _type STREQUAL "SHARED_LIBRARY" OR _type STREQUAL "OBJECT_LIBRARY")
    # Users of a helper library need the same sanitizer flags to link it.
    target_link_libraries(${target} PUBLIC CGAL::Intrinsic_triangulations intrinsic_sanitize)
    target_link_libraries(${target} PRIVATE intrinsic_warnings)
  else()
    target_link_libraries(${target} PRIVATE
      CGAL::Intrinsic_triangulations intrinsic_warnings intrinsic_sanitize)
  endif()
endfunction()

function(intrinsic_add_executable name)
  add_executable(${name} ${ARGN})
  intrinsic_configure_target(${name})
endfunction()
