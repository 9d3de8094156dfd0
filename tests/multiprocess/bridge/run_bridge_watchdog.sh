#!/usr/bin/env bash
# groove-bridge (sim, lockstep) + a test commander holding the standing posture through
# wbc/command + a probe on hal/status and hal/state:
#   - groove-mode activates the bridge (exit 0: acknowledged);
#   - 5 NaN commands are rejected and counted in hal/status while the robot stays active;
#   - SIGKILL of the commander sends the bridge to damping within the watchdog limit, and the
#     robot settles with no NaN in hal/state (bridge_probe.cpp checks all of this).
# Every process is stopped on exit, also when this script fails or is interrupted.
# usage: run_bridge_watchdog.sh BRIDGE MODE COMMANDER PROBE CONFIG DOMAIN
set -euo pipefail
bridge=$1 mode=$2 commander=$3 probe=$4 config=$5 domain=$6

pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  sleep 0.5
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT INT TERM
fail() { echo "FAIL: $*"; for f in bridge.log commander.log probe.log; do echo "--- $f"; tail -n 40 "$f"; done; exit 1; }

export GROOVE_DOMAIN_ID=$domain
# 5 ms per tick while the dead commander's writer is still matched (until its DDS lease expires),
# so the trip and the settling take seconds, not minutes.
"$bridge" --config "$config" --driver sim --clock lockstep --start standing \
  --set bridge.lockstep_timeout_s=0.005 > bridge.log 2>&1 &
bridge_pid=$!; pids+=("$bridge_pid")
"$probe" --expect-rejected 5 --settle-ticks 2000 --phase-timeout-s 60 > probe.log 2>&1 &
probe_pid=$!; pids+=("$probe_pid")
"$commander" --config "$config" --nan-after 1000 --nan-count 5 > commander.log 2>&1 &
commander_pid=$!; pids+=("$commander_pid")

"$mode" activate --requester bridge-test --reason "multiprocess test" --wait-s 20 > mode.log 2>&1 \
  || { cat mode.log; fail "groove-mode activate was not acknowledged"; }
grep -q "acknowledged" mode.log || fail "groove-mode printed no acknowledgment"

for _ in $(seq 900); do
  grep -q "probe: ready" probe.log && break
  kill -0 "$probe_pid" 2>/dev/null || break
  sleep 0.1
done
grep -q "probe: ready" probe.log || fail "the bridge never was active with 5 rejected commands"
kill -KILL "$commander_pid"
echo "commander killed"

status=0
wait "$probe_pid" || status=$?
kill -INT "$bridge_pid"
wait "$bridge_pid" || fail "groove-bridge exited with status $?"
pids=()
cat probe.log
[ "$status" -eq 0 ] || fail "the probe's checks failed (status $status)"
grep -q "wbc/command tick [0-9]* rejected: field tau_ff is NaN or Inf" bridge.log || fail "the bridge did not log the NaN rejection"
grep -q "activate requested by bridge-test (multiprocess test)" bridge.log || fail "the bridge did not log the activation"
if grep -q " ERROR " bridge.log; then fail "errors in the bridge log"; fi
grep "stopping after" bridge.log
echo "PASS: activation, NaN rejection, watchdog trip to damping and settling"
