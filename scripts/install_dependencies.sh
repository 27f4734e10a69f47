#!/usr/bin/env bash
# Installs geoskel's build and test dependencies from Debian 12's archive.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libnanoflann-dev libeigen3-dev libcli11-dev liblzf-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-open3d  # the Python module
  python3-vtk9  # the writers' read-back test (tests/write/read_back_with_vtk.py)
  zlib1g-dev chromium python3  # viewer page and pictures; the page's test in headless Chromium
  clang-14 libclang-rt-14-dev libomp-14-dev  # the libFuzzer targets under fuzz/ (.ci/run)
)
# npm installs three.js for the viewer page (package-lock.json); Debian's nodejs and npm unless
# a node with npm is already there (e.g. from nodesource, whose nodejs carries its own npm).
if ! command -v npm >/dev/null 2>&1; then packages+=(nodejs npm); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# three.js, pinned by package-lock.json, into node_modules/ (git-ignored); the build inlines it
# into the viewer page. Skipped when the locked version is already there (works offline).
cd "$(dirname "$0")/.."
locked_three_installed() {
  node -e 'const lock = require("./package-lock.json").packages["node_modules/three"].version;
           process.exit(require("./node_modules/three/package.json").version === lock ? 0 : 1)' \
    2>/dev/null
}
if ! locked_three_installed; then
  npm ci --no-audit --no-fund --loglevel=error || {
    echo "install_dependencies.sh: npm ci failed: without node_modules/three, geoskel builds but" \
         "\`geoskel view\` cannot write pages" >&2
    exit 1
  }
fi
