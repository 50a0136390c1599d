#!/usr/bin/env bash
# Installs what is missing (Debian 12, as root or with sudo), configures and builds gum, saying
# what it does: one line per phase, the build's progress, each phase's full log in
# $build/logs/ (printed in full when the phase fails).
# Idempotent: a second run installs nothing and rebuilds only what changed.
#   usage: scripts/setup.sh            (build directory: $GUM_BUILD_DIR or ./build)
set -euo pipefail
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${GUM_BUILD_DIR:-$src/build}"
GUM_LOG_DIR="$build/logs"
# shellcheck source=scripts/gum_phases.sh
. "$src/scripts/gum_phases.sh"

# The ParaView 5.11 stack with its bundled VTK 9.2 (see Documentation/architecture.md). Debian's
# python3-paraview conflicts with python3-vtk9, and paraview-dev's CMake config needs the -dev
# packages that libvtk9-dev pulls in, hence two steps: the second swaps python3-vtk9 out.
packages=(paraview paraview-dev python3-paraview python3-numpy python3-matplotlib
  libcgal-dev libtet1.5-dev libopenmesh-dev libosmesa6-dev libglm-dev libgtest-dev
  xvfb xauth mesa-utils libgl1-mesa-dri ninja-build cmake g++ git)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
install_packages() {
  local sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo_cmd apt-get update -q
  if ! dpkg-query -W -f='${Status}' python3-paraview 2>/dev/null | grep -q "install ok installed"; then
    $sudo_cmd apt-get install -y -q --no-install-recommends libvtk9-dev python3-vtk9 paraview \
      paraview-dev
  fi
  $sudo_cmd apt-get install -y -q --no-install-recommends "${packages[@]}"
}
if [ "${#missing[@]}" -gt 0 ]; then
  gum_phase "installing ${#missing[@]} Debian packages with their dependencies (about 2 minutes," \
    "2.6 GB): ${missing[*]}"
  gum_logged install install_packages
else
  gum_phase "packages: all ${#packages[@]} installed"
fi

if [ ! -f "$build/build.ninja" ]; then
  gum_phase "configuring (CMake, build directory $build)"
  launcher=()
  if command -v ccache >/dev/null 2>&1; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi
  gum_logged configure cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DPython3_EXECUTABLE=/usr/bin/python3 "${launcher[@]}"
fi
gum_phase "building on $(nproc) cores (a few minutes the first time; then only what changed)"
gum_build build cmake --build "$build" -j "$(nproc)"
