#!/usr/bin/env bash
# Step 5 stand test: groove-bridge (sim, lockstep) + groove-wbc (ground-truth state source) +
# stand-check (constant stand reference, activation, optional push, verdict). The bridge waits for
# the controller before tick 0, so the start order does not matter. Every process is stopped on exit.
# usage: run_stand.sh BIN_DIR TESTS_DIR CONFIG_DIR TERRAIN DOMAIN [stand-check options...]
set -uo pipefail
bin=$1 tests=$2 config=$3 terrain=$4
export GROOVE_DOMAIN_ID=$5
shift 5
pids=()
cleanup() { for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null; done; sleep 0.5; for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null; done; true; }
trap cleanup EXIT INT TERM

"$bin/groove-bridge" --driver sim --clock lockstep --config "$config/bridge.yaml" --set "sim.terrain=$terrain" > bridge.log 2>&1 &
pids+=($!)
"$bin/groove-wbc" --config "$config/wbc.yaml" --state-source ground-truth > wbc.log 2>&1 &
pids+=($!)
"$tests/stand-check" --terrain "$config/$terrain" "$@" > check.log 2>&1
code=$?
grep -v "^[a-z_]*\.[a-z_.]* = " check.log | tail -4
grep -E "stopping|ERROR" bridge.log wbc.log | cut -c1-240
exit $code
