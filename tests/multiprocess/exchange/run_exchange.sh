#!/usr/bin/env bash
# Runs the two groove-exchange processes against each other on one DDS profile and domain, and
# fails unless both report a complete, exact exchange. Both processes are always stopped, also
# when this script fails or is interrupted.
# usage: run_exchange.sh GROOVE_EXCHANGE CONFIG PROFILE DOMAIN
set -euo pipefail
exe=$1 config=$2 profile=$3 domain=$4

pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  sleep 0.5
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT INT TERM

export GROOVE_DDS_PROFILE=$profile GROOVE_DOMAIN_ID=$domain
shm_before=$(ls /dev/shm | grep -c '^fast' || true)

"$exe" --role command --config "$config" > command.log 2>&1 &
pids+=($!)
"$exe" --role state --config "$config" > state.log 2>&1 &
pids+=($!)

status=0
wait "${pids[1]}" || status=$?
wait "${pids[0]}" || status=$((status == 0 ? $? : status))
pids=()
cat command.log state.log
[ "$status" -eq 0 ] || { echo "FAIL: a groove-exchange process exited with status $status"; exit 1; }
grep -q 'exchange ok: 10000 hal/state sent, 10000 wbc/command received' state.log || { echo "FAIL: state side did not confirm"; exit 1; }
grep -q 'exchange ok: 10000 hal/state received once each' command.log || { echo "FAIL: command side did not confirm"; exit 1; }

# Clean shutdown leaves no shared-memory segment behind.
shm_after=$(ls /dev/shm | grep -c '^fast' || true)
[ "$shm_after" -le "$shm_before" ] || { echo "FAIL: $((shm_after - shm_before)) /dev/shm segments left behind"; ls -la /dev/shm; exit 1; }
echo "PASS: 10000 ticks each way over $profile"
