#!/usr/bin/env bash
# Runs a command with DISPLAY set to a private Xvfb started once for it (Debian's VTK and
# ParaView are X11-only: every render needs a display). Uses the current DISPLAY if it works.
#   usage: scripts/with-xvfb.sh command args...
set -euo pipefail
if [ -n "${DISPLAY:-}" ] && xdpyinfo >/dev/null 2>&1; then
  exec "$@"
fi
# a display number nobody uses (no lock file, no socket)
for n in $(seq 90 190); do
  [ -e "/tmp/.X$n-lock" ] || [ -e "/tmp/.X11-unix/X$n" ] || break
done
# -noreset: without it the server resets whenever its last client disconnects, and a client
# connecting during the reset fails ("bad X server connection")
Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp -noreset >/dev/null 2>&1 &
xvfb_pid=$!
trap 'kill "$xvfb_pid" 2>/dev/null || true' EXIT
for _ in $(seq 1 50); do
  DISPLAY=":$n" xdpyinfo >/dev/null 2>&1 && break
  sleep 0.1
done
DISPLAY=":$n" "$@"
