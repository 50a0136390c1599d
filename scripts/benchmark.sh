#!/usr/bin/env bash
# Benchmarks (not tests): builds, runs every benchmark program build/bin/gumBench*, writes
# Documentation/benchmarks/<program>.csv, then the plots (Benchmarks/plot_*.py). Takes minutes;
# the machine should be otherwise idle. Programs that render run under a private Xvfb.
# Python benchmarks Benchmarks/gumBench*.py run the same way, with `repeats`, `maxCells` only
# where given here (otherwise their own default size) and $GUM_BENCH_PYTHON_ARGS, e.g.
#   GUM_BENCH_PYTHON_ARGS=--large scripts/benchmark.sh 5 2000000 Mapper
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
pymax=()
[ $# -ge 2 ] && pymax=("$max")
for script in "$src"/Benchmarks/gumBench*.py; do
  [ -e "$script" ] || continue
  name="$(basename "$script" .py)"
  [[ -z "$filter" || "$name" == *"$filter"* ]] || continue
  echo "== $name" >&2
  # shellcheck disable=SC2086  # GUM_BENCH_PYTHON_ARGS is a list of arguments
  PYTHONPATH="$build/lib/python3.11/site-packages:/usr/lib/python3/dist-packages" \
    "$src/scripts/with-xvfb.sh" /usr/bin/python3 "$script" "$repeats" "${pymax[@]}" \
    ${GUM_BENCH_PYTHON_ARGS:-} > "$out/$name.csv.tmp"
  mv "$out/$name.csv.tmp" "$out/$name.csv"
done
{ echo "cores: $(nproc)"; echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)";
  echo "date: $(date -u +%Y-%m-%d)";
  echo "commit: $(git -C "$src" rev-parse --short HEAD 2>/dev/null || echo none)"; } > "$out/machine.txt"
for plot in "$src"/Benchmarks/plot_*.py; do
  /usr/bin/python3 "$plot" "$out"
done
echo "benchmark results in $out" >&2
