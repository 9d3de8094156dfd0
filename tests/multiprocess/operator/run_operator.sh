#!/usr/bin/env bash
# The operator's start-up sequence of the README, step by step, as an operator runs it: the
# simulated bridge (lockstep) starts in damping with groove-wbc and groove-planner (no
# --auto-start, ground truth); groove-mode then sends activate, stand, crawl, stop, sit-down and
# damping, and each step must show in the logs as the README says before the next is sent.
# usage: run_operator.sh BIN_DIR CONFIG_DIR DOMAIN
set -uo pipefail
bin=$1 config=$2
export GROOVE_DOMAIN_ID=$3
pids=()
cleanup() { for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null; done; sleep 0.5; for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null; done; true; }
trap cleanup EXIT INT TERM
fail() { echo "FAIL: $*"; grep -hE "WARN|ERROR" planner.log wbc.log bridge.log | cut -c1-240 | tail -20; exit 1; }
# Waits up to $2 s (wall) for the extended regex $1 in the log $3.
await() { for _ in $(seq $(($2 * 10))); do grep -qE "$1" "$3" && return 0; sleep 0.1; done; fail "no '$1' in $3 within $2 s"; }
mode() { "$bin/groove-mode" "$@" --wait-s 10 >> mode.log 2>&1 || fail "groove-mode $* failed: $(tail -1 mode.log)"; }

"$bin/groove-planner" --config "$config/planner.yaml" --state-source ground-truth > planner.log 2>&1 &
pids+=($!)
"$bin/groove-wbc" --config "$config/wbc.yaml" --state-source ground-truth > wbc.log 2>&1 &
pids+=($!)
"$bin/groove-bridge" --driver sim --clock lockstep --config "$config/bridge.yaml" --set bridge.start_readers=2 > bridge.log 2>&1 &
pids+=($!)
await "lockstep: controller and 2 hal/state reader\(s\) matched" 30 bridge.log

mode activate --reason "operator test"
await "activate requested by groove-mode" 10 bridge.log
mode stand
await "idle -> stand-up" 10 planner.log
await "stand-up -> stand" 30 planner.log
mode crawl --step-length 0.10
await "stand -> crawl" 10 planner.log
sleep 12   # a few steps (the lockstep sim runs at about real time here)
mode stop
await "crawl -> stopping" 10 planner.log
await "stopping -> stand" 30 planner.log
mode sit-down
await "stand -> sit-down" 10 planner.log
await "sit-down -> idle" 30 planner.log
mode damping --reason "operator test done"
await "damping requested by groove-mode" 10 bridge.log

grep -q "halted" planner.log && fail "the planner halted"
grep -qE "watchdog at tick|lockstep timeouts" bridge.log && fail "watchdog trip or lockstep timeout"
steps=$(grep -oE "stopping -> stand \(([0-9]+) steps" planner.log | grep -oE "[0-9]+ steps")
echo "PASS: activate, stand-up, stand, crawl ($steps), stop, sit-down, damping"
