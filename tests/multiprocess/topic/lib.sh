# Shared by the groove-topic test scripts: processes started here are always stopped (SIGTERM,
# then SIGKILL), also when a script fails or is interrupted; waits are bounded.
set -euo pipefail

pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  sleep 0.5
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT INT TERM

fail() {
  echo "FAIL: $*"
  exit 1
}

# start LOG COMMAND...: runs COMMAND in the background with its output in LOG; sets LAST_PID.
start() {
  local log=$1
  shift
  "$@" > "$log" 2>&1 &
  LAST_PID=$!
  pids+=("$LAST_PID")
}

# wait_for LOG PATTERN SECONDS: until LOG has a line matching PATTERN.
wait_for() {
  local deadline=$((SECONDS + $3))
  until grep -q -- "$2" "$1" 2>/dev/null; do
    [ "$SECONDS" -lt "$deadline" ] || { cat "$1"; fail "'$2' did not appear in $1 within $3 s"; }
    sleep 0.1
  done
}

# wait_for_count LOG PATTERN COUNT SECONDS: until LOG has COUNT lines matching PATTERN.
wait_for_count() {
  local deadline=$((SECONDS + $4))
  until [ "$(grep -c -- "$2" "$1" 2>/dev/null)" -ge "$3" ]; do
    [ "$SECONDS" -lt "$deadline" ] || { cat "$1"; fail "fewer than $3 lines '$2' in $1 within $4 s"; }
    sleep 0.1
  done
}

# finish PID NAME [LOG]: waits for the process; on a non-zero exit prints LOG and fails.
finish() {
  local status=0
  wait "$1" || status=$?
  if [ "$status" -ne 0 ]; then
    [ -z "${3:-}" ] || cat "$3"
    fail "$2 exited with status $status"
  fi
}

# realtime PRIORITY: "chrt -f PRIORITY" where this user may use SCHED_FIFO, else nothing. The
# recorder (and a load generator standing in for the real-time bridge) run with it: on a machine
# loaded past its cores, a recorder left unscheduled for ~50 ms loses samples at 11 kHz (see
# apps/groove-topic/README.md), and these tests check that nothing is lost.
realtime() {
  if chrt -f "$1" true 2>/dev/null; then echo "chrt -f $1"; fi
}

# field KEY FILE: the value of a "KEY=value" line (the output of mcap_counts.mjs).
field() { sed -n "s/^$1=//p" "$2" | head -1; }

# info_value LABEL FILE: the value of a "Label:   value" line of `groove-topic info`.
info_value() { sed -n "s/^$1: *//p" "$2" | head -1; }
