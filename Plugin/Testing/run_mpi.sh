#!/usr/bin/env bash
# 'gum Volume' under MPI: renders TestVolumeMPI.py's scene serially with pvbatch, then on two
# ranks (mpirun -np 2 pvbatch --symmetric, each rank with its own Xvfb), and lets rank 0 compare
# the two images. With --client-server, the run is client/server instead: pvpython as the
# client of mpirun -np 2 pvserver (run it inside run_netns.sh: pvserver listens on every
# interface), against the serial image a run without --client-server with the same
# SCRIPT-ARGs left in OUTDIR (ctest: the fixture gum_mpi_serial). Exits 125 (skip) where mpirun
# is absent.
#   usage: run_mpi.sh PVBATCH PLUGIN OUTDIR [--client-server PVPYTHON PVSERVER PORT]
#                     [SCRIPT-ARG...]
set -u
pvbatch=$1 plugin=$2 outdir=$3
shift 3
cs=()
if [ "${1:-}" = --client-server ]; then
  cs=("$2" "$3" "$4")
  shift 4
fi
here=$(cd "$(dirname "$0")" && pwd)
script="$here/TestVolumeMPI.py"
xvfb="$here/../../scripts/with-xvfb.sh"
if ! command -v mpirun >/dev/null 2>&1; then
  echo "SKIP: mpirun is not installed"
  exit 125
fi
if [ ${#cs[@]} -gt 0 ]; then
  exec "${cs[0]}" --force-offscreen-rendering "$script" "$plugin" "$outdir" \
    --pvserver "${cs[1]}" --port "${cs[2]}" --server-ranks 2 "$@"
fi
"$pvbatch" --force-offscreen-rendering "$script" "$plugin" "$outdir" --serial "$@" || exit 1
root=()
if [ "$(id -u)" = 0 ]; then root=(--allow-run-as-root); fi
exec mpirun "${root[@]}" --oversubscribe -np 2 "$xvfb" "$pvbatch" --symmetric \
  --force-offscreen-rendering "$script" "$plugin" "$outdir" "$@"
