#!/usr/bin/env bash
# The main job: install + build (if needed), then render the default unpleasant mesh (a trefoil
# tube: non-convex, genus 1) with the best renderer gum has today, and print where the PNG is.
# One line per phase, and the total time at the end.
#   usage: scripts/demo.sh [output.png] [--cells N]
set -euo pipefail
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${GUM_BUILD_DIR:-$src/build}"
GUM_LOG_DIR="$build/logs"
# shellcheck source=scripts/gum_phases.sh
. "$src/scripts/gum_phases.sh"
"$src/scripts/setup.sh"
out="${1:-$build/gum-demo.png}"
[ $# -gt 0 ] && shift
gum_phase "rendering the trefoil-knot tube with gum's pre-integrated mapper"
export PYTHONPATH="$build/lib/python3/dist-packages:$build/lib/python3.11/site-packages:/usr/lib/python3/dist-packages"
gum_logged render "$src/scripts/with-xvfb.sh" /usr/bin/python3 "$src/scripts/gum_demo.py" \
  --output "$out" "$@"
cat "$GUM_LOG_DIR/render.log"
gum_total
