#!/usr/bin/env bash
# Installs the Debian packages the project needs, only those that are missing.
# Idempotent and quiet: when everything is installed it does nothing at all.
set -euo pipefail

packages=(
  cmake g++ make ninja-build
  libcgal-dev libcgal-demo zlib1g-dev
  libboost-graph-dev libgmp-dev libmpfr-dev libeigen3-dev
  googletest libgtest-dev libbenchmark-dev
  doxygen
  chromium  # the test of `intrinsic view` and scripts/make_pictures.sh: headless, WebGL on SwiftShader
  clang libclang-rt-dev  # scripts/fuzz.sh: libFuzzer
)

is_installed() {
  [[ "$(dpkg-query -W -f='${db:Status-Status}' "$1" 2>/dev/null || true)" == "installed" ]]
}

missing=()
for p in "${packages[@]}"; do
  is_installed "$p" || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

if [[ "$(id -u)" -eq 0 ]]; then
  sudo=()
elif command -v sudo >/dev/null 2>&1; then
  sudo=(sudo)
else
  echo "install-deps.sh: missing packages (${missing[*]}) and neither root nor sudo" >&2
  exit 1
fi

echo "install-deps.sh: installing ${missing[*]}"
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
