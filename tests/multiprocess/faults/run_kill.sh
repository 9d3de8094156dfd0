#!/usr/bin/env bash
# One cell of the kill matrix: during the V-groove crawl (lockstep, base state from the
# estimator), SIGKILL VICTIM (estimator, planner or wbc). The bridge's watchdog must trip to
# damping and the safety layer lower the robot and hold it (hal/hyq/safety.yaml); VICTIM is
# restarted, groove-mode stand and activate follow, and the robot must stand again. fault_check
# judges the recording (damping latency, sink speed and tilt while lowered, torque step after the
# re-activation, standing again, no invalid sample); the logs must hold no NaN.
# CLOCK=realtime (lib.sh) runs the same cell with the bridge on the wall clock (by hand, not in
# CI; README "Faults" has the figures).
# usage: run_kill.sh BIN TESTS CONFIG DOMAIN VICTIM MAX_SINK_M_S MAX_TORQUE_STEP_NM
BIN=$1 TESTS=$2 CONFIG=$3 DOMAIN=$4 victim=$5 max_sink=$6 max_step=$7
source "$(dirname "$0")/lib.sh"

# Polls sim/ground_truth until the base sinks slower than 1 cm/s (the robot is down).
await_down() {
  for _ in $(seq 60); do
    local v
    v=$(timeout 10 "$BIN/groove-topic" echo sim/ground_truth --field base_linear_velocity.z --once 2>/dev/null |
        head -1 | tr -dc '0-9.eE+-')
    [ -n "$v" ] && python3 -c "import sys; sys.exit(0 if abs($v) < 0.01 else 1)" && return 0
    sleep 0.5
  done
  fail "the robot did not come down in damping"
}
await_status() {  # await_status MODE: hal/status shows the bridge in MODE
  for _ in $(seq 120); do
    timeout 10 "$BIN/groove-topic" echo hal/status --field mode --once 2>/dev/null | grep -q "$1" && return 0
    sleep 0.5
  done
  fail "the bridge never reported $1"
}

# The planner's standing height: the CoM above the mean foot-centre height.
stand_height() { grep -E "^ +com_height_m:" "$CONFIG/planner.yaml" | head -1 | sed -E 's/^[^:]+: *([0-9.]+).*/\1/'; }

start_crawl
sleep 3   # wall: a few steps of crawl
kill_hard "$victim"
await_status DAMPING
echo "bridge in damping"
await_down
echo "robot down"

case $victim in
  estimator) start_estimator ;;
  planner) start_planner ;;
  wbc) start_wbc ;;
esac
await "DDS participant" "$victim" 30
sleep 3   # wall: discovery of the restarted process by the others
# Stand first: the planner holds it while the bridge is not active and starts the stand-up at the
# activation, so the controller takes over the lowered robot with a plan (an idle planner's
# reference is joint damping, under which the lowered robot would collapse).
stand
activate "recovery after $victim was killed"
await "-> stand \(" planner 60
sleep 2   # wall: some ticks of standing
stop_one bridge
for name in estimator planner wbc recorder; do [ -n "${pid_of[$name]:-}" ] && stop_one $name; done
grep -iw "nan" ./*.log | grep -v "fault injection on" && fail "a log mentions NaN"
"$TESTS/fault_check" run.mcap --watchdog-ticks "$(watchdog_ticks)" --expect damping \
  --max-sink-speed "$max_sink" --max-torque-step "$max_step" --stand-height-m "$(stand_height)" --stand-tolerance-m 0.02 | tee check.txt
grep -q "^PASS" check.txt || fail "fault_check"
echo "PASS: $victim killed: damping, lowered, restarted, standing again"
