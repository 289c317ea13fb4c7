# Intrinsic Triangulations for CGAL -- top-level build.
#
# Header-only package: the library itself is the INTERFACE target
# CGAL::Intrinsic_triangulations. Examples (including the `intrinsic` CLI),
# tests and benchmarks are built on top of it. All executables land in
# ${CMAKE_BINARY_DIR}/bin.
cmake_minimum_required(VERSION 3.20)

project(Intrinsic_triangulations
  VERSION 0.1.0
  DESCRIPTION "Intrinsic triangulations of surfaces for CGAL"
  LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(INTRINSIC_IS_TOP_LEVEL ON)
else()
  set(INTRINSIC_IS_TOP_LEVEL OFF)
endif()

# Default build type (single-config generators only).
get_property(_intrinsic_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(NOT _intrinsic_multi_config AND NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING
    "Build type: Release, Debug, RelWithDebInfo or MinSizeRel" FORCE)
endif()

include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(INTRINSIC_IS_TOP_LEVEL)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endif()

# ---------------------------------------------------------------------------
# Dependencies
# ---------------------------------------------------------------------------
# CGAL's targets are IMPORTED, so their include directories are SYSTEM
# includes for our targets; keep it that way.
set(CMAKE_NO_SYSTEM_FROM_IMPORTED OFF)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED COMPONENTS Core)
# CGAL appends its own Find modules to CMAKE_MODULE_PATH; ask for Eigen's
# package configuration explicitly so that Eigen3::Eigen is defined.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.66 REQUIRED) # Boost.Graph is header-only

find_package(benchmark QUIET)
find_package(Doxygen QUIET)

# ---------------------------------------------------------------------------
# Options
# ---------------------------------------------------------------------------
option(INTRINSIC_BUILD_TESTS "Build the GoogleTest suites" ${INTRINSIC_IS_TOP_LEVEL})
option(INTRINSIC_BUILD_EXAMPLES "Build the examples and the intrinsic CLI" ${INTRINSIC_IS_TOP_LEVEL})
if(benchmark_FOUND AND INTRINSIC_IS_TOP_LEVEL)
  set(_intrinsic_bench_default ON)
else()
  set(_intrinsic_bench_default OFF)
endif()
option(INTRINSIC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${_intrinsic_bench_default})
option(INTRINSIC_SANITIZE "Build our targets with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(INTRINSIC_WERROR "Turn warnings into errors on our own targets" ON)

# ---------------------------------------------------------------------------
# The library: header-only INTERFACE target
# ---------------------------------------------------------------------------
add_library(Intrinsic_triangulations INTERFACE)
add_library(CGAL::Intrinsic_triangulations ALIAS Intrinsic_triangulations)
set_target_properties(Intrinsic_triangulations PROPERTIES
  EXPORT_NAME Intrinsic_triangulations)
target_include_directories(Intrinsic_triangulations INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(Intrinsic_triangulations INTERFACE cxx_std_20)
# CGAL_EIGEN3_ENABLED is what CGAL::Eigen3_support defines: it enables the
# parts of CGAL that need Eigen.
target_compile_definitions(Intrinsic_triangulations INTERFACE CGAL_EIGEN3_ENABLED)
target_link_libraries(Intrinsic_triangulations INTERFACE
  CGAL::CGAL
  CGAL::CGAL_Core
  Eigen3::Eigen
  Boost::headers)

# ---------------------------------------------------------------------------
# Flags for our own code (never exported)
# ---------------------------------------------------------------------------
include(cmake/IntrinsicTargets.cmake)

# ---------------------------------------------------------------------------
# Test corpus: CGAL's data meshes (Debian package libcgal-demo)
# ---------------------------------------------------------------------------
include(cmake/IntrinsicCorpus.cmake)

# ---------------------------------------------------------------------------
# Installation and package configuration
# ---------------------------------------------------------------------------
include(CMakePackageConfigHelpers)

set(INTRINSIC_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/Intrinsic_triangulations"
  CACHE STRING "Where to install the CMake package configuration")

install(DIRECTORY include/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")
install(TARGETS Intrinsic_triangulations EXPORT Intrinsic_triangulationsTargets)
install(EXPORT Intrinsic_triangulationsTargets
  NAMESPACE CGAL::
  DESTINATION ${INTRINSIC_INSTALL_CMAKEDIR})

configure_package_config_file(
  cmake/Intrinsic_triangulationsConfig.cmake.in
  "${PROJECT_BINARY_DIR}/Intrinsic_triangulationsConfig.cmake"
  INSTALL_DESTINATION ${INTRINSIC_INSTALL_CMAKEDIR})
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/Intrinsic_triangulationsConfigVersion.cmake"
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion
  ARCH_INDEPENDENT)
install(FILES
  "${PROJECT_BINARY_DIR}/Intrinsic_triangulationsConfig.cmake"
  "${PROJECT_BINARY_DIR}/Intrinsic_triangulationsConfigVersion.cmake"
  DESTINATION ${INTRINSIC_INSTALL_CMAKEDIR})

# ---------------------------------------------------------------------------
# Sub-projects. examples/ comes first so that tests can see the CLI target.
# ---------------------------------------------------------------------------
if(INTRINSIC_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(INTRINSIC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

if(INTRINSIC_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()

# ---------------------------------------------------------------------------
# Documentation: `cmake --build <dir> --target doc` (fails on any warning)
# ---------------------------------------------------------------------------
if(DOXYGEN_FOUND AND INTRINSIC_IS_TOP_LEVEL)
  set(INTRINSIC_DOC_DIR "${PROJECT_BINARY_DIR}/doc")
  configure_file(doc/Doxyfile.in "${INTRINSIC_DOC_DIR}/Doxyfile" @ONLY)
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND}
      -DDOXYGEN_EXECUTABLE=${DOXYGEN_EXECUTABLE}
      -DDOXYFILE=${INTRINSIC_DOC_DIR}/Doxyfile
      -DWARN_LOG=${INTRINSIC_DOC_DIR}/doxygen-warnings.log
      -P ${PROJECT_SOURCE_DIR}/cmake/run_doxygen.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Building the Doxygen manual into ${INTRINSIC_DOC_DIR}/html"
    VERBATIM)
endif()

message(STATUS "Intrinsic_triangulations ${PROJECT_VERSION}: build type '${CMAKE_BUILD_TYPE}', "
  "tests=${INTRINSIC_BUILD_TESTS} examples=${INTRINSIC_BUILD_EXAMPLES} "
  "benchmarks=${INTRINSIC_BUILD_BENCHMARKS} sanitize=${INTRINSIC_SANITIZE} werror=${INTRINSIC_WERROR}")
