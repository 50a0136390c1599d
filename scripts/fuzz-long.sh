#!/usr/bin/env bash
# The long-run fuzz test (issue 14 item 4; not part of ctest, which runs 300 seeds as Core.Fuzz):
# gumFuzz over ITERATIONS seeds from FIRST_SEED, then the committed corpus. Every failure is
# printed as "FAIL seed S: ..." (replay: gumFuzz --iterations 1 --seed S --verbose; keep it:
# gumFuzz --write-case S Testing/Data/FuzzCorpus/NAME.txt). Exit status 1 on any failure.
#   usage: scripts/fuzz-long.sh [ITERATIONS=100000] [FIRST_SEED=1000] [--sanitizers]
#   --sanitizers: the ASan + UBSan build of gumFuzz that Sanitizers.Core leaves in
#                 build/sanitizers (run `ctest -R Sanitizers.Core` once first)
# Measured: 200 seeds in 0.6 s (Release, 2 shared cores at load 6): 100 000 in a few minutes.
set -euo pipefail
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${GUM_BUILD_DIR:-$src/build}"
iterations=100000 seed=1000 fuzz="$build/bin/gumFuzz" positional=0
for a in "$@"; do
  case "$a" in
    --sanitizers)
      fuzz="$build/sanitizers/bin/gumFuzz"
      export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
      ;;
    *)
      if [ "$positional" -eq 0 ]; then iterations="$a"; else seed="$a"; fi
      positional=$((positional + 1))
      ;;
  esac
done
if [ ! -x "$fuzz" ]; then
  echo "fuzz-long.sh: $fuzz is not built (scripts/setup.sh; for --sanitizers: ctest -R Sanitizers.Core)" >&2
  exit 2
fi
echo "fuzz-long.sh: $fuzz, $iterations seeds from $seed, then the corpus"
status=0
"$fuzz" --iterations "$iterations" --seed "$seed" || status=1
"$fuzz" --corpus "$src/Testing/Data/FuzzCorpus" --iterations 0 || status=1
exit "$status"
