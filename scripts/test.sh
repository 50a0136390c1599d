#!/usr/bin/env bash
# Install + build (if needed), then run every test (core, filters, Python, ParaView plugin,
# image regression) under one private Xvfb. One line per phase, and the total time at the end;
# ctest prints one line per test and the output of the tests that fail.
#   usage: scripts/test.sh [extra ctest args]
set -euo pipefail
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${GUM_BUILD_DIR:-$src/build}"
# shellcheck source=scripts/gum_phases.sh
. "$src/scripts/gum_phases.sh"
"$src/scripts/setup.sh"
cd "$build"
gum_phase "testing: $(ctest -N "$@" | sed -n 's/^Total Tests: //p') tests on $(nproc) cores" \
  "(ctest; a few minutes)"
status=0
"$src/scripts/with-xvfb.sh" ctest --output-on-failure -j "$(nproc)" "$@" || status=$?
gum_total
exit "$status"
