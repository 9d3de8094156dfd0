#!/usr/bin/env bash
# groove-bridge in real-time mode with the test commander for 3 s of simulated time: it must
# pace itself by the wall clock (never run ahead of it) and report its loop statistics in the
# stop line. Whether every command arrives in time depends on the machine's load (a late one
# trips the watchdog), so the final mode is printed, not asserted.
# usage: run_bridge_realtime.sh BRIDGE MODE COMMANDER CONFIG DOMAIN
set -euo pipefail
bridge=$1 mode=$2 commander=$3 config=$4 domain=$5

pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  sleep 0.5
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT INT TERM
fail() { echo "FAIL: $*"; for f in bridge.log commander.log; do echo "--- $f"; tail -n 30 "$f"; done; exit 1; }

export GROOVE_DOMAIN_ID=$domain
"$commander" --config "$config" > commander.log 2>&1 &
pids+=($!)
"$bridge" --config "$config" --clock realtime --duration-s 3 > bridge.log 2>&1 &
bridge_pid=$!; pids+=("$bridge_pid")
"$mode" activate --requester realtime-test --wait-s 10 > mode.log 2>&1 || { cat mode.log; fail "activate not acknowledged"; }
wait "$bridge_pid" || fail "groove-bridge exited with status $?"
line=$(grep "stopping after" bridge.log) || fail "no stop line"
echo "$line"
read -r simulated wall < <(echo "$line" | sed -E 's/.*\(([0-9.]+) s simulated, ([0-9.]+) s wall.*/\1 \2/')
awk -v s="$simulated" -v w="$wall" 'BEGIN { exit !(s == 3.0 && w >= s) }' \
  || fail "real-time pacing: $simulated s simulated in $wall s wall"
echo "PASS: $simulated s simulated in $wall s wall"
