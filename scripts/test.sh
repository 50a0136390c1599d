#!/usr/bin/env bash
# Install + build (if needed), then run every test (core, filters, Python, ParaView plugin,
# image regression) under one private Xvfb.
#   usage: scripts/test.sh [extra ctest args]
set -euo pipefail
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${GUM_BUILD_DIR:-$src/build}"
"$src/scripts/setup.sh"
cd "$build"
"$src/scripts/with-xvfb.sh" ctest --output-on-failure -j "$(nproc)" "$@"
