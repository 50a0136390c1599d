#!/usr/bin/env bash
# Benchmarks (not tests): builds, runs every benchmark program build/bin/gumBench*, writes
# Documentation/benchmarks/<program>.csv, then the plots (Benchmarks/plot_*.py). Takes minutes;
# the machine should be otherwise idle. Programs that render run under a private Xvfb.
#   usage: scripts/benchmark.sh [repeats=5] [maxCells=1000000] [program-name-filter]
set -euo pipefail
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${GUM_BUILD_DIR:-$src/build}"
"$src/scripts/setup.sh" >/dev/null
out="$src/Documentation/benchmarks"
mkdir -p "$out"
repeats="${1:-5}"
max="${2:-1000000}"
filter="${3:-}"
for program in "$build"/bin/gumBench*; do
  name="$(basename "$program")"
  [[ -z "$filter" || "$name" == *"$filter"* ]] || continue
  echo "== $name" >&2
  "$src/scripts/with-xvfb.sh" "$program" "$repeats" "$max" > "$out/$name.csv.tmp"
  mv "$out/$name.csv.tmp" "$out/$name.csv"
done
{ echo "cores: $(nproc)"; echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)";
  echo "date: $(date -u +%Y-%m-%d)";
  echo "commit: $(git -C "$src" rev-parse --short HEAD 2>/dev/null || echo none)"; } > "$out/machine.txt"
for plot in "$src"/Benchmarks/plot_*.py; do
  /usr/bin/python3 "$plot" "$out"
done
echo "benchmark results in $out" >&2
