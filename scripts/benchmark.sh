#!/usr/bin/env bash
# Benchmarks (not tests): builds, runs every benchmark program, writes CSVs and plots into
# Documentation/benchmarks/. Takes a few minutes; the machine should be otherwise idle.
#   usage: scripts/benchmark.sh [repeats=5] [maxCells=1000000]
set -euo pipefail
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${GUM_BUILD_DIR:-$src/build}"
"$src/scripts/setup.sh" >/dev/null
out="$src/Documentation/benchmarks"
mkdir -p "$out"
repeats="${1:-5}"
max="${2:-1000000}"
"$build/bin/gumBenchMeshModel" "$repeats" "$max" | tee "$out/mesh_model.csv"
"$build/bin/gumBenchFiltersVsVTK" "$repeats" "$max" | tee "$out/filters_vs_vtk.csv"
{ echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)";
  echo "# date: $(date -u +%Y-%m-%d)"; echo "# commit: $(git -C "$src" rev-parse --short HEAD 2>/dev/null || echo none)"; } > "$out/machine.txt"
/usr/bin/python3 "$src/Benchmarks/plot_benchmarks.py" "$out"
echo "benchmark results in $out"
