#!/usr/bin/env bash
# Runs a command in a private network namespace with only loopback up, so that a test's pvserver
# (which listens on every interface) cannot be reached from outside. Exits 125 (skip) where
# unprivileged network namespaces are not available.
#   usage: run_netns.sh COMMAND [ARG...]
set -u
if ! unshare -n true 2>/dev/null; then
  echo "SKIP: cannot create a network namespace (unshare -n) here"
  exit 125
fi
exec unshare -n sh -c 'ip link set lo up && exec "$@"' sh "$@"
