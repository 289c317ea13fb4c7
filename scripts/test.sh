#!/usr/bin/env bash
# Builds and tests the project.
#
#   scripts/test.sh             build/       Release: build, ctest, Doxygen manual
#   scripts/test.sh --sanitize  build-asan/  RelWithDebInfo (-O0 -g1, assertions
#                                            on) + ASan/UBSan: build, ctest
#                                            -LE 'slow|^install$'; the CLI
#                                            tests are build/'s test_cli run
#                                            against build-asan/'s CLI
#
# Environment: JOBS (default: nproc); CMAKE_GENERATOR (default: Ninja, when
# installed). Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."

sanitize=0
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=1 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "test.sh: unknown argument '$arg'" >&2; exit 2 ;;
  esac
done

source ./scripts/common.sh
install_dependencies

if ((sanitize)); then
  # The CLI tests only drive the CLI: the Release build's test_cli runs against
  # the instrumented CLI (INTRINSIC_CLI_TEST_DRIVER), so the sanitizers'
  # compile time goes to code they check. Built here when missing or stale.
  build="build"
  configure_args=("${release_configure_args[@]}")
  [[ -f build/build.ninja || -f build/Makefile ]] || configure_build_tree
  phase "build build/ test_cli (the CLI tests' driver, -j$jobs)"
  cmake --build build -j "$jobs" --target test_cli

  build="build-asan"
  configure_args=(
    -DINTRINSIC_CLI_TEST_DRIVER="$PWD/build/bin/test_cli"
    -DCMAKE_BUILD_TYPE=RelWithDebInfo
    # Without -DNDEBUG: assertions (assert, CGAL_assertion) stay on. -O0 -g1
    # (line tables for the sanitizers' stack traces) compiles the instrumented
    # CGAL templates in 0.4 of the time -O1 -g takes; the tests run longer, but
    # the build dominates the sanitizer half of CI.
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O0 -g1"
    -DINTRINSIC_SANITIZE=ON
    # GCC 12 with -fsanitize gives false -Wmaybe-uninitialized warnings inside
    # CGAL's and libstdc++'s headers (Constant_property_map, std::regex); the
    # Release build keeps -Werror for our code.
    -DINTRINSIC_WERROR=OFF
    -DINTRINSIC_BUILD_TESTS=ON
    -DINTRINSIC_BUILD_EXAMPLES=ON
    # The CLI only (its tests need it): the example programs call the library
    # that the tests check here, and each costs a translation unit.
    -DINTRINSIC_BUILD_EXAMPLE_PROGRAMS=OFF
    -DINTRINSIC_BUILD_BENCHMARKS=OFF
  )
  # Tests labelled slow are skipped under sanitizers, and so is the install
  # test (it builds a separate, uninstrumented consumer).
  ctest_filter=(-LE 'slow|^install$')
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_init_order=1:check_initialization_order=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$PWD/test/ubsan-suppressions.txt}"
else
  build="build"
  # The benchmarks are built (so that they keep compiling), not run: their
  # targets are measured by hand (benchmark/).
  configure_args=("${release_configure_args[@]}")
  ctest_filter=()
fi

configure_build_tree

phase "build $build (-j$jobs)"
cmake --build "$build" -j "$jobs"

phase "ctest $build"
ctest --test-dir "$build" --output-on-failure -j "$jobs" "${ctest_filter[@]}" 2>&1 |
  tee "$build/ctest-output.log"

if ((!sanitize)); then
  phase "documentation"
  cmake --build "$build" --target doc
fi

phase "done: $build passed in $((SECONDS - start)) s"
