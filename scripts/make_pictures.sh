#!/usr/bin/env bash
# Makes the manual's pictures (doc/images/*.png): pages of `intrinsic view`
# photographed by headless Chromium (WebGL on SwiftShader).
#
#   scripts/make_pictures.sh [BUILD_DIR]   (default build/; needs its bin/intrinsic
#                                           and the CGAL data meshes it extracted)
#
# Environment: CHROMIUM (default: chromium). Writes doc/images/view_*.png.
set -euo pipefail
cd "$(dirname "$0")/.."

build="${1:-build}"
intrinsic="$build/bin/intrinsic"
meshes="$build/cgal-data/data/meshes"
chromium="${CHROMIUM:-chromium}"
[[ -x "$intrinsic" ]] || { echo "make_pictures.sh: no $intrinsic (build the target intrinsic)" >&2; exit 1; }
[[ -d "$meshes" ]] || { echo "make_pictures.sh: no CGAL data meshes in $meshes (configure $build)" >&2; exit 1; }
command -v "$chromium" >/dev/null || { echo "make_pictures.sh: no $chromium (scripts/install-deps.sh)" >&2; exit 1; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p doc/images

# picture NAME MESH [VIEW OPTIONS...] [-- FRAGMENT]: doc/images/view_NAME.png of
# `intrinsic view MESH OPTIONS`; FRAGMENT (e.g. zoom=3) is the page's view setting.
picture() {
  local name="$1" mesh="$2"
  shift 2
  local options=() fragment=""
  while (($#)); do
    if [[ "$1" == "--" ]]; then fragment="#$2"; shift 2; else options+=("$1"); shift; fi
  done
  "$intrinsic" view "$mesh" "${options[@]}" --out "$work/$name.html" >"$work/$name.json"
  "$chromium" --headless --no-sandbox --no-first-run --disable-extensions --disable-dev-shm-usage --hide-scrollbars \
    --use-gl=angle --use-angle=swiftshader --enable-unsafe-swiftshader \
    --user-data-dir="$work/profile" --virtual-time-budget=5000 --window-size=800,600 \
    --screenshot="$work/$name.png" "file://$work/$name.html$fragment" 2>/dev/null >/dev/null
  mv "$work/$name.png" "doc/images/view_$name.png"
  echo "doc/images/view_$name.png: $(stat -c %s "doc/images/view_$name.png") bytes"
}

picture delaunay "$meshes/fandisk.off"
picture refinement "$meshes/cactus.off" --refine 30 -- zoom=1.3
picture common_subdivision "$meshes/fandisk.off" -- zoom=4
picture simplification "$meshes/elephant.off" --simplify 300 -- zoom=1.4
