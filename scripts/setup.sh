#!/usr/bin/env bash
# Installs what is missing (Debian 12, as root or with sudo), configures and builds gum.
# Idempotent: a second run installs nothing and rebuilds only what changed.
#   usage: scripts/setup.sh            (build directory: $GUM_BUILD_DIR or ./build)
set -euo pipefail
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${GUM_BUILD_DIR:-$src/build}"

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
if [ "${#missing[@]}" -gt 0 ]; then
  echo "gum setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo_cmd apt-get update -qq
  if ! dpkg-query -W -f='${Status}' python3-paraview 2>/dev/null | grep -q "install ok installed"; then
    $sudo_cmd apt-get install -y -qq --no-install-recommends libvtk9-dev python3-vtk9 paraview \
      paraview-dev >/dev/null
  fi
  $sudo_cmd apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
fi

if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DPython3_EXECUTABLE=/usr/bin/python3
fi
cmake --build "$build" -j "$(nproc)"
