#!/usr/bin/env bash
# Message faults on the bridge's two streams (GROOVE_FAULTS on groove-bridge only: the commands
# it takes, the states it publishes), in the V-groove crawl on ground truth, judged by
# groove-scenario. Below the documented loss the robot crawls the distance with every scenario
# limit holding; far beyond it the bridge's watchdog sends the joints to damping and the planner
# goes back to idle, with no invalid sample anywhere, and the safety layer lowers the robot no
# faster than MAX_SINK m/s (fault_check on a recording of that run).
# The two fault plans are README "Faults"' figures: what the crawl is documented to survive, and
# a loss far beyond it.
# usage: run_loss.sh BIN TESTS CONFIG DOMAIN MAX_SINK
BIN=$1 TESTS=$2 CONFIG=$3 DOMAIN=$4 MAX_SINK=$5
walk_faults="in:wbc/command:drop=0.2,delay=1,reorder=0.05;out:hal/state:drop=0.05"
beyond_faults="in:wbc/command:drop=0.8"
ESTIMATOR=0
# No process dies here: the shipped timeouts, so that no tick of a slow but live chain is skipped
# and the run is the same every time.
LOCKSTEP_TIMEOUT_S=0.5 INPUT_TIMEOUT_S=0.5
source "$(dirname "$0")/lib.sh"

# run_with FAULTS [record]: one crawl of 0.3 m with the bridge under FAULTS, in the current
# folder; with "record", every topic recorded to run.mcap (the bridge then waits for 4 readers).
run_with() {
  local faults=$1 record=${2:-} readers=3
  start_planner --auto-start crawl --set scenario.distance_m=0.3
  start_wbc
  start scenario "$BIN/groove-scenario" --config "$CONFIG/scenario.yaml" --summary scenario.json \
    --set scenario.time_limit_s=60 --set limits.require_crawl_end=true --set limits.min_distance_m=0.25
  if [ "$record" = record ]; then start_recorder; readers=4; fi
  GROOVE_FAULTS=$faults start_bridge $readers
  await "fault injection on wbc/command" bridge 60
  wait "${pid_of[scenario]}"
  unset "pid_of[scenario]"
  # wall: the judge ends a run once the CoM is 15 cm low; a damped robot goes on lowering to rest
  if [ "$record" = record ]; then sleep 3; fi
  stop_one bridge
  stop_one planner
  stop_one wbc
  if [ "$record" = record ]; then stop_one recorder; fi
}

mkdir -p walk beyond
starts_of=()
pushd walk > /dev/null && run_with "$walk_faults" && popd > /dev/null
python3 - walk/scenario.json <<'PY' || fail "the crawl did not hold its limits with '$walk_faults'"
import json, sys
v = json.load(open(sys.argv[1]))
s = v["summary"]
print(f"figure: walk_distance_m {s['distance_m']}\nfigure: walk_max_stance_slip_m {s['max_stance_slip_m']}\nend: {v['end']}")
sys.exit(0 if v["passed"] and v["end"] == "crawl_ended" else 1)
PY
grep -h "fault injection on\|stopping after" walk/bridge.1.log | cut -c25-400

starts_of=()
pushd beyond > /dev/null && run_with "$beyond_faults" record && popd > /dev/null
grep -q "watchdog trips" beyond/bridge.1.log || fail "no stop line from the bridge"
grep -qE "mode damping, [1-9][0-9]* watchdog trips" beyond/bridge.1.log || fail "the bridge did not damp with '$beyond_faults'"
grep -q "the bridge left active" beyond/planner.1.log || fail "the planner did not go back to idle"
grep -h "fault injection on\|stopping after" beyond/bridge.1.log | cut -c25-400
"$TESTS/fault_check" beyond/run.mcap --watchdog-ticks "$(cd beyond && watchdog_ticks)" --expect lowered \
  --max-sink-speed "$MAX_SINK" | tee beyond/check.txt
grep -q "^PASS" beyond/check.txt || fail "fault_check with '$beyond_faults'"
grep -iw "nan" walk/*.log beyond/*.log | grep -v "fault injection on" && fail "a log mentions NaN"
for f in walk/scenario.json beyond/scenario.json; do grep -qE '"finite": *true' $f || fail "invalid samples in $f"; done
echo "PASS: walks with '$walk_faults'; damping with '$beyond_faults'"
