# Sourced by setup.sh, demo.sh and test.sh: one line per phase for the person watching, the
# full log of a phase kept in $GUM_LOG_DIR and printed in full when the phase fails, and the
# total time at the end.
#   gum_phase TEXT             prints "gum: TEXT"
#   gum_logged NAME CMD...     runs CMD with its output in $GUM_LOG_DIR/NAME.log; on failure
#                              prints that log in full and exits with CMD's status
#   gum_build NAME CMD...      as gum_logged, for a ninja build: shows ninja's [n/N] as a
#                              percentage (on one updating line on a terminal, else every 10 %)
#   gum_total                  prints the time since the first script of the run started
: "${GUM_START_EPOCH:=$(date +%s)}"
export GUM_START_EPOCH

gum_phase() {
  echo "gum: $*"
}

gum_fail() { # NAME LOG STATUS
  echo "gum: $1 failed (exit status $3); its full log ($2):" >&2
  cat "$2" >&2
  echo "gum: $1 failed (exit status $3); the log above is $2" >&2
  exit "$3"
}

gum_logged() {
  local name="$1"
  shift
  mkdir -p "$GUM_LOG_DIR"
  local log="$GUM_LOG_DIR/$name.log"
  local status=0
  "$@" >"$log" 2>&1 || status=$?
  [ "$status" -eq 0 ] || gum_fail "$name" "$log" "$status"
}

gum_build() {
  local name="$1"
  shift
  mkdir -p "$GUM_LOG_DIR"
  local log="$GUM_LOG_DIR/$name.log"
  local tty=0 shown=-10 printed=0 line n total percent
  [ -t 1 ] && tty=1
  : >"$log"
  local status=0
  while IFS= read -r line; do
    printf '%s\n' "$line" >>"$log"
    if [[ "$line" =~ ^\[([0-9]+)/([0-9]+)\] ]]; then
      n="${BASH_REMATCH[1]}"
      total="${BASH_REMATCH[2]}"
      [ "$n" -gt 0 ] || continue # ninja's "[0/N] Re-checking globbed directories..."
      percent=$((100 * n / total))
      if [ "$tty" -eq 1 ]; then
        printf '\rgum:   %d/%d steps (%d %%)' "$n" "$total" "$percent"
        printed=1
      elif [ "$percent" -ge $((shown + 10)) ]; then
        shown=$((percent / 10 * 10))
        echo "gum:   $n/$total steps ($percent %)"
      fi
    fi
  done < <("$@" 2>&1; echo "gum-build-status $?")
  [ "$printed" -eq 0 ] || printf '\n'
  status="$(tail -n 1 "$log" | sed -n 's/^gum-build-status //p')"
  [ -n "$status" ] || status=1
  [ "$status" -eq 0 ] || gum_fail "$name" "$log" "$status"
  if grep -q "no work to do" "$log"; then
    gum_phase "  up to date"
  fi
}

gum_total() {
  local s=$(($(date +%s) - GUM_START_EPOCH))
  gum_phase "done in $((s / 60)) min $((s % 60)) s"
}
