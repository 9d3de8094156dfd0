#!/usr/bin/env bash
# groove-launch --print-chain: the shipped V-groove launch's per-tick chain from the ports its
# processes declare (bridge, estimator, planner, wbc in that order, the estimator taking the
# planner's reference of tick k-1), the ground-truth crawl's wbc reading sim/ground_truth, and a
# launch whose chain cannot run refused with the input nobody publishes. Starts no process.
# usage: print_chain.sh GROOVE_LAUNCH SOURCE_DIR
set -uo pipefail
launch=$1 source=$2
fail() { echo "FAIL: $*"; exit 1; }

"$launch" "$source/deploy/launch/vgroove.yaml" --print-chain > vgroove.txt 2>&1 || { cat vgroove.txt; fail "vgroove.yaml refused"; }
cat vgroove.txt
order=$(grep -E '^  [0-9]+\. ' vgroove.txt | awk '{print $2}' | tr '\n' ' ')
[ "$order" = "bridge estimator planner wbc " ] || fail "chain order '$order'"
grep -q "estimator  <- hal/state k, planner/reference k-1 (or without it)" vgroove.txt || fail "the estimator's lagged input"
grep -q "bridge     <- wbc/command k-1" vgroove.txt || fail "the bridge's input"
grep -q "outside the chain (no ports declared): recorder (groove-topic), scenario (groove-scenario)" vgroove.txt ||
  fail "the watchers"

"$launch" "$source/tests/multiprocess/crawl/crawl.launch.yaml" --print-chain > crawl.txt 2>&1 || { cat crawl.txt; fail "crawl refused"; }
grep -q "wbc .*<- hal/state k, sim/ground_truth k, planner/reference k" crawl.txt || { cat crawl.txt; fail "--state-source ground-truth"; }

if "$launch" "$(dirname "$0")/no_planner.launch.yaml" --print-chain > broken.txt 2>&1; then
  cat broken.txt; fail "a chain with an unpublished input was accepted"
fi
grep -q "input planner/reference of wbc: no process of the launch publishes it" broken.txt || { cat broken.txt; fail "unclear refusal"; }
echo "PASS: the V-groove chain printed in order, the state source followed, the broken chain refused"
