# Benchmarks (Google Benchmark): every benchmark/*.cpp is one executable,
# named after the file, prefixed with `bench_` unless it already starts
# with `bench`. Run them from ${CMAKE_BINARY_DIR}/bin.

if(NOT benchmark_FOUND)
  find_package(benchmark QUIET)
endif()
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: benchmarks are not built (apt-get install libbenchmark-dev)")
  return()
endif()

file(GLOB _intrinsic_benchmark_sources CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(_src IN LISTS _intrinsic_benchmark_sources)
  get_filename_component(_name "${_src}" NAME_WE)
  if(NOT _name MATCHES "^bench")
    set(_name "bench_${_name}")
  endif()
  intrinsic_add_executable(${_name} "${_src}")
  target_link_libraries(${_name} PRIVATE benchmark::benchmark)
  target_compile_definitions(${_name} PRIVATE
    INTRINSIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    INTRINSIC_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/test/data"
    INTRINSIC_CGAL_MESHES_DIR="${INTRINSIC_CGAL_MESHES_DIR}")
endforeach()
