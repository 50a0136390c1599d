#!/usr/bin/env bash
# The main job: install + build (if needed), then render the default unpleasant mesh (a trefoil
# tube: non-convex, genus 1) with the best renderer gum has today, and print where the PNG is.
#   usage: scripts/demo.sh [output.png] [--cells N]
set -euo pipefail
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${GUM_BUILD_DIR:-$src/build}"
"$src/scripts/setup.sh" >/dev/null
out="${1:-$build/gum-demo.png}"
[ $# -gt 0 ] && shift
PYTHONPATH="$build/lib/python3/dist-packages:$build/lib/python3.11/site-packages:/usr/lib/python3/dist-packages" \
  "$src/scripts/with-xvfb.sh" /usr/bin/python3 "$src/scripts/gum_demo.py" --output "$out" "$@"
