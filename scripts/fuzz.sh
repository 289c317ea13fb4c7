#!/usr/bin/env bash
# Builds the libFuzzer targets of test/fuzz/ and runs each on a copy of its
# kept corpus (test/fuzz/corpus/<target>/; see test/fuzz/README.md).
#
#   scripts/fuzz.sh [--merge] [--build-only] [TARGET...]
#
#   TARGET        off obj ply stl itri lengths (default: all)
#   --build-only  build build-fuzz/fuzz_<target>, do not run
#   --merge       after the runs, merge the inputs that add coverage into
#                 test/fuzz/corpus/<target>/ (libFuzzer -merge=1; by hand only,
#                 never in CI)
#
# Environment: FUZZ_SECONDS per target (default 10; 0: build only), FUZZ_SEED
# (default 1: the same mutations on every run, so that CI is reproducible), CXX
# (default clang++).
# Exits non-zero on any crash, leak, timeout (-timeout=5: a hang), memory
# excess or sanitizer report, and prints the path of the reproducer.
set -euo pipefail
cd "$(dirname "$0")/.."

all_targets=(off obj ply stl itri lengths)
targets=()
merge=0
build_only=0
for arg in "$@"; do
  case "$arg" in
    --merge) merge=1 ;;
    --build-only) build_only=1 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    off|obj|ply|stl|itri|lengths) targets+=("$arg") ;;
    *) echo "fuzz.sh: unknown argument '$arg'" >&2; exit 2 ;;
  esac
done
((${#targets[@]})) || targets=("${all_targets[@]}")

seconds="${FUZZ_SECONDS:-10}"
cxx="${CXX:-clang++}"
out="build-fuzz"
start=$SECONDS
phase() { printf '\n=== %s (t=%ds)\n' "$1" $((SECONDS - start)); }

# The sanitizers as in the project's sanitizer build (CMake's intrinsic_sanitize):
# signed overflow recoverable only for the suppression of CGAL's CORE (extLong).
flags=(-std=c++20 -O1 -g -fno-omit-frame-pointer
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fsanitize-recover=signed-integer-overflow
  -Wall -Wextra -Wpedantic -Werror
  -DCGAL_EIGEN3_ENABLED -Iinclude -isystem /usr/include/eigen3)
libs=(-lgmp -lmpfr)

mkdir -p "$out/obj"
# One object holds every entry point (the only translation unit with CGAL in
# it); each target adds its LLVMFuzzerTestOneInput. Rebuilt when a header of
# the package or a source of test/fuzz/ is newer.
entry="$out/obj/entry_points.o"
if [[ ! -f "$entry" ]] ||
   [[ -n "$(find include test/fuzz scripts/fuzz.sh -newer "$entry" \( -name '*.h' -o -name '*.cpp' -o -name fuzz.sh \) -print -quit)" ]]; then
  phase "build $entry"
  t=$SECONDS
  "$cxx" "${flags[@]}" -c test/fuzz/entry_points.cpp -o "$entry.tmp"
  mv "$entry.tmp" "$entry"
  echo "entry points compiled in $((SECONDS - t)) s"
fi
phase "link the targets"
for target in "${targets[@]}"; do
  "$cxx" "${flags[@]}" test/fuzz/fuzz_"$target".cpp "$entry" "${libs[@]}" -o "$out/fuzz_$target"
done
echo "built: ${targets[*]} in $((SECONDS - start)) s"
((build_only)) || [[ "$seconds" == 0 ]] && exit 0

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$PWD/test/ubsan-suppressions.txt}"
# The readers take a path: each input goes through a file in memory.
scratch=$(mktemp -d "$( [[ -d /dev/shm ]] && echo /dev/shm || echo "${TMPDIR:-/tmp}")/intrinsic-fuzz.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
export INTRINSIC_FUZZ_TMPDIR="$scratch"

failed=()
for target in "${targets[@]}"; do
  case "$target" in
    lengths) max_len=1024 ;;
    *) max_len=4096 ;;
  esac
  work="$out/corpus/$target"
  artifacts="$out/artifacts/$target"
  log="$out/logs/$target.log"
  rm -rf "$work"
  mkdir -p "$work" "$artifacts" "$out/logs"
  cp test/fuzz/corpus/"$target"/* "$work"/
  phase "fuzz_$target for ${seconds} s ($(ls "$work" | wc -l) seeds)"
  rc=0
  "$out/fuzz_$target" "$work" -max_len="$max_len" -timeout=5 -rss_limit_mb=2048 \
    -max_total_time="$seconds" -seed="${FUZZ_SEED:-1}" -print_final_stats=1 -artifact_prefix="$artifacts/" \
    >"$log" 2>&1 || rc=$?
  grep -E '^(#[0-9]+[[:space:]]+(INITED|DONE)|stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb))' "$log" || true
  if ((rc != 0)) || grep -qE 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:' "$log"; then
    failed+=("$target")
    echo "FAILED: fuzz_$target (exit $rc); log: $log"
    grep -E 'ERROR:|runtime error:|finding:|SUMMARY:' "$log" | head -n 5 || true
    grep -E 'Test unit written to' "$log" | sed 's/.*Test unit written to /reproducer: /' || true
  fi
  if ((merge)) && ((rc == 0)); then
    "$out/fuzz_$target" -merge=1 -max_len="$max_len" -timeout=5 -rss_limit_mb=2048 \
      test/fuzz/corpus/"$target" "$work" >>"$log" 2>&1
    echo "merged into test/fuzz/corpus/$target: $(ls test/fuzz/corpus/"$target" | wc -l) files"
  fi
done

phase "done"
if ((${#failed[@]})); then
  echo "fuzz.sh: findings in: ${failed[*]}"
  exit 1
fi
echo "fuzz.sh: no finding in ${targets[*]} (${seconds} s each)"
