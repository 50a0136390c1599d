#!/usr/bin/env bash
# Runs a command with DISPLAY set to a private Xvfb started once for it (Debian's VTK and
# ParaView are X11-only: every render needs a display). Uses the current DISPLAY if it works.
#   usage: scripts/with-xvfb.sh command args...
set -euo pipefail
if [ -n "${DISPLAY:-}" ] && xdpyinfo >/dev/null 2>&1; then
  exec "$@"
fi
# Xvfb picks a free display itself and writes its number to fd 3 once it accepts connections
# (-displayfd): two jobs started at the same moment (the ranks of an mpirun) can no longer pick
# the same number, where probing for lock files let both choose it and share one server
numfile=$(mktemp)
# -noreset: without it the server resets whenever its last client disconnects, and a client
# connecting during the reset fails ("bad X server connection")
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset 3>"$numfile" >/dev/null 2>&1 &
xvfb_pid=$!
trap 'kill "$xvfb_pid" 2>/dev/null || true; rm -f "$numfile"' EXIT
n=""
for _ in $(seq 1 100); do
  n=$(tr -dc '0-9' <"$numfile")
  [ -n "$n" ] && break
  kill -0 "$xvfb_pid" 2>/dev/null || break
  sleep 0.1
done
if [ -z "$n" ]; then
  echo "with-xvfb.sh: Xvfb did not start" >&2
  exit 1
fi
DISPLAY=":$n" "$@"
