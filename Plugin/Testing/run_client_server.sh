#!/usr/bin/env bash
# Runs TestClientServer.py in a private network namespace with only loopback up, so the test's
# pvserver (which listens on all interfaces) is unreachable from outside. Skips (125) where
# unprivileged namespaces are not available.
#   usage: run_client_server.sh PVPYTHON PVSERVER PLUGIN.so
set -u
here="$(cd "$(dirname "$0")" && pwd)"
if ! unshare -n true 2>/dev/null; then
  echo "SKIP: cannot create a network namespace (unshare -n) here"
  exit 125
fi
exec unshare -n sh -c 'ip link set lo up && exec "$0" --force-offscreen-rendering "$1" "$2" "$3" 11111' \
  "$1" "$here/TestClientServer.py" "$2" "$3"
