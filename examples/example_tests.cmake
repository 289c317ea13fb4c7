# CTest of the example programs (label `examples`), included by
# examples/CMakeLists.txt. Each example runs on its bundled input; a test
# passes when the output matches its PASS_REGULAR_EXPRESSION (the self-checking
# examples print "checks passed" only when every check held; CTest then ignores
# the exit status, so a failed check or a sanitizer report must print something
# that FAIL_REGULAR_EXPRESSION catches). No ';' in an expression: CMake would
# split it into a list of alternatives, any of which passes.

set(_intrinsic_example_data "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(_intrinsic_example_failure "check FAILED|[Ee]rror:|ERROR|runtime error")

# intrinsic_example_test(<example> PASS <regex> [ARGS <arg>...])
function(intrinsic_example_test example)
  cmake_parse_arguments(PARSE_ARGV 1 _t "" "PASS" "ARGS")
  if(NOT TARGET ${example})
    return()
  endif()
  add_test(NAME example_${example} COMMAND ${example} ${_t_ARGS})
  set_tests_properties(example_${example} PROPERTIES
    LABELS examples
    TIMEOUT 120
    PASS_REGULAR_EXPRESSION "${_t_PASS}"
    FAIL_REGULAR_EXPRESSION "${_intrinsic_example_failure}")
endfunction()

# The self-checking examples, on their defaults; the regular expressions also
# pin what the bundled inputs must give (cad_needles.off is closed of genus 2 and has
# creases to keep, flat_rectangles.off 6 x 8 cells whose 48 diagonals are exact ties).
intrinsic_example_test(common_subdivision
  PASS "common subdivision: [1-9][0-9]* vertices, [^\n]*\nEuler characteristic: -2 \\(input: -2\\)\nchecks passed")
intrinsic_example_test(refine_with_constraints
  PASS "\n[1-9][0-9]* crease edges, covered by [0-9]+ constrained intrinsic edges. 0 off a crease, 0 creases not tiled\nchecks passed")
intrinsic_example_test(simplify_and_prolong
  PASS "simplified to 60 [^\n]*\nprolongation 264 x 60: rows nonnegative: yes[^\n]*\nchecks passed")
intrinsic_example_test(function_transfer
  PASS "linear function reproduced by both transfers: yes\nchecks passed")
intrinsic_example_test(multigrid_poisson
  PASS "ellipsoid [^\n]*: 10242 vertices, levels 2560 640\n[^\n]*\nmultigrid: [0-9]+ cycles [^\n]*\n[^\n]*\nchecks passed")
intrinsic_example_test(exact_kernel
  PASS "exact : 0 flips, 48 ties found, 0 Delaunay tests disagreeing with the oracle\n[^\n]*\nchecks passed")

# The examples that report rather than check: their output is read here. The
# demo and the short Delaunay example must end with no non-Delaunay edge and no
# negative cotan weight, having started with some; the accuracy table must have
# its row, every entry a finite number.
intrinsic_example_test(demo_delaunay ARGS "${_intrinsic_example_data}/cad_needles.off"
  PASS "negative cotan weights +[1-9][0-9]* +0\n([^\n]*rounding only[^\n]*\n)?  non-Delaunay edges +[1-9][0-9]* +0\n")
intrinsic_example_test(delaunay_surface_mesh
  PASS "non-Delaunay edges: [1-9][0-9]* before, 0 after [1-9][0-9]* flips\nPoisson solve: ok")
intrinsic_example_test(simplification_accuracy ARGS "${_intrinsic_example_data}/cad_needles.off" 100
  PASS "\n\\| 100 \\|( [0-9]+\\.[0-9]+)+ \\| [0-9]+\\.[0-9]+ \\| [0-9]+\\.[0-9]+ / [0-9]+\\.[0-9]+ \\|\n")
intrinsic_example_test(vector_field ARGS "${_intrinsic_example_data}/cad_needles.off" "${CMAKE_CURRENT_BINARY_DIR}/smoothest_field.obj"
  PASS "\nwrote 264 segments to [^\n]*\nchecks passed")
