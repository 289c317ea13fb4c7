# Shared by scripts/test.sh and scripts/demo.sh (sourced, not run): job count,
# phase banners, dependency installation, generator choice and configuring a
# build tree. The caller sets `build` and `configure_args` before calling
# `configure_build_tree`, and runs from the top of the source tree.

jobs="${JOBS:-$(nproc 2>/dev/null || echo 2)}"
start=$SECONDS
phase() { printf '\n=== %s (t=%ds)\n' "$1" $((SECONDS - start)); }

install_dependencies() {
  phase "dependencies"
  ./scripts/install-deps.sh
  install_npm
}

# npm, with which CMake fetches three.js (pinned in cmake/IntrinsicThreeJs.cmake)
# at configure time for `intrinsic view`: Debian's package, unless a Node.js
# distribution already brings npm (Debian's would conflict with it).
install_npm() {
  command -v npm >/dev/null 2>&1 && return 0
  local sudo=()
  [[ "$(id -u)" -eq 0 ]] || sudo=(sudo)
  echo "common.sh: installing npm"
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y -qq --no-install-recommends npm >/dev/null
}

# CMAKE_GENERATOR if set, else Ninja when installed, else Unix Makefiles.
if [[ -n "${CMAKE_GENERATOR:-}" ]]; then
  generator="$CMAKE_GENERATOR"
elif command -v ninja >/dev/null 2>&1; then
  generator=Ninja
else
  generator="Unix Makefiles"
fi

# The Release options shared by test.sh and demo.sh, so that the two share
# build/ without reconfiguring each other's options.
release_configure_args=(
  -DCMAKE_BUILD_TYPE=Release
  -DINTRINSIC_SANITIZE=OFF
  -DINTRINSIC_BUILD_TESTS=ON
  -DINTRINSIC_BUILD_EXAMPLES=ON
)

configure_build_tree() {
  # A build tree configured with another generator cannot be reused.
  if [[ -f "$build/CMakeCache.txt" ]] &&
     ! grep -qxF "CMAKE_GENERATOR:INTERNAL=$generator" "$build/CMakeCache.txt"; then
    rm -rf "$build"
  fi
  phase "configure $build"
  mkdir -p "$build"
  cmake -S . -B "$build" -G "$generator" "${configure_args[@]}" >"$build/configure.log" 2>&1 ||
    { cat "$build/configure.log"; exit 1; }
  grep -E '^-- Intrinsic_triangulations' "$build/configure.log" || true
}
