#!/usr/bin/env bash
# The demo: intrinsic Delaunay flips on a badly tessellated CAD-like part.
#
#   scripts/demo.sh [--mesh FILE] [--out-dir DIR]
#
# Installs the missing dependencies (scripts/install-deps.sh), configures
# build/ in Release as scripts/test.sh does, builds only the two programs it
# runs (`intrinsic` and `demo_delaunay`), then on FILE (default: the bundled
# examples/data/cad_needles.off, a plate with holes and a boss tessellated with
# needles and obtuse slivers):
#   1. demo_delaunay prints a before/after table (min/max angle, negative cotan
#      weights, non-Delaunay edges, flips, times) and writes DIR/demo_delaunay.json;
#   2. `intrinsic delaunay FILE --out DIR/<name>.itri` writes the intrinsic
#      Delaunay triangulation and its one-line JSON statistics (DIR/intrinsic_delaunay.json).
# DIR defaults to demo-output/ at the top of the source tree; relative paths
# given on the command line are relative to the current directory.
#
# Environment: JOBS (default: nproc); CMAKE_GENERATOR (default: Ninja, when
# installed). Exits non-zero on any failure.
set -euo pipefail

caller_dir="$PWD"
root="$(cd "$(dirname "$0")/.." && pwd)"

mesh="$root/examples/data/cad_needles.off"
out_dir="$root/demo-output"
absolute() { case "$1" in /*) printf '%s\n' "$1" ;; *) printf '%s\n' "$caller_dir/$1" ;; esac; }
while (($#)); do
  case "$1" in
    --mesh) [[ $# -ge 2 ]] || { echo "demo.sh: --mesh needs a file" >&2; exit 2; }
            mesh="$(absolute "$2")"; shift 2 ;;
    --out-dir) [[ $# -ge 2 ]] || { echo "demo.sh: --out-dir needs a directory" >&2; exit 2; }
               out_dir="$(absolute "$2")"; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "demo.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[[ -f "$mesh" ]] || { echo "demo.sh: no such mesh '$mesh'" >&2; exit 1; }

cd "$root"
source ./scripts/common.sh
install_dependencies
build="build"
configure_args=("${release_configure_args[@]}")
configure_build_tree

phase "build intrinsic demo_delaunay (-j$jobs)"
cmake --build "$build" -j "$jobs" --target intrinsic demo_delaunay

name="$(basename "$mesh")"
name="${name%.*}"
mkdir -p "$out_dir"

phase "demo_delaunay $(basename "$mesh")"
"$build/bin/demo_delaunay" "$mesh" --out-dir "$out_dir"

phase "intrinsic delaunay $(basename "$mesh") --out $name.itri"
"$build/bin/intrinsic" delaunay "$mesh" --out "$out_dir/$name.itri" >"$out_dir/intrinsic_delaunay.json"
cat "$out_dir/intrinsic_delaunay.json"

phase "done"
echo "outputs in $out_dir:"
for f in "$out_dir/demo_delaunay.json" "$out_dir/intrinsic_delaunay.json" "$out_dir/$name.itri"; do
  printf '  %-24s %8d bytes\n' "$(basename "$f")" "$(wc -c <"$f")"
done
