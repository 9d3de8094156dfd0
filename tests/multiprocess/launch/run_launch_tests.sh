#!/usr/bin/env bash
# groove-launch against the exchange launch file: success, a failing required process, an unknown
# --set key, --host groups, and a clean stop on SIGINT with nothing left running.
# usage: run_launch_tests.sh GROOVE_LAUNCH LAUNCH_FILE DOMAIN
set -uo pipefail
launch=$1 file=$2
export GROOVE_DOMAIN_ID=$3
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
launch_pid=
cleanup() { [ -n "$launch_pid" ] && kill -KILL "$launch_pid" 2>/dev/null; true; }
trap cleanup EXIT

# 1. A complete run ends when the ends_launch process exits 0; logs are collected.
"$launch" "$file" --set exchange.messages=500 --out run1 > run1.txt 2>&1
code=$?
[ $code -eq 0 ] || fail "complete run exited $code"
grep -q "\[state\].*exchange ok: 500 hal/state sent" run1.txt || fail "no prefixed exchange result"
grep -q "exchange ok: 500 hal/state received" run1/commander.log || fail "commander.log not collected"

# 2. A required process that fails fails the launch, naming it and its exit code.
"$launch" "$file" --set exchange.reply_timeout_s=-1 --out run2 > run2.txt 2>&1
code=$?
[ $code -ne 0 ] || fail "a failing required process did not fail the launch"
grep -q "required process 'commander' exited with code 1" run2.txt || fail "failure does not name the process and code"

# 3. An unknown --set key is an error before anything starts.
"$launch" "$file" --set exchange.no_such_key=1 --out run3 > run3.txt 2>&1
code=$?
[ $code -ne 0 ] || fail "unknown --set key accepted"
grep -q "no process of this launch has a parameter 'exchange.no_such_key'" run3.txt || fail "unknown key not named"
grep -q "started" run3.txt && fail "a process was started despite the bad --set"

# 4. --host starts only that host's group (alone, the state side finds no peer and fails).
"$launch" "$file" --host robot --set exchange.discovery_timeout_s=1 --out run4 > run4.txt 2>&1
grep -q "started 'state'" run4.txt || fail "--host robot did not start 'state'"
grep -q "started 'commander'" run4.txt && fail "--host robot started 'commander'"
"$launch" "$file" --host nowhere > run4b.txt 2>&1 && fail "unknown host accepted"

# 5. SIGINT stops every process cleanly.
"$launch" "$file" --set exchange.messages=10000000 --out run5 > run5.txt 2>&1 &
launch_pid=$!
for _ in $(seq 100); do grep -q "all processes running" run5.txt && break; sleep 0.1; done
grep -q "all processes running" run5.txt || fail "long run did not start"
sleep 0.5
children=$(pgrep -P "$launch_pid" | tr '\n' ' ')
kill -INT "$launch_pid"
wait "$launch_pid"
code=$?
launch_pid=
[ $code -eq 0 ] || fail "SIGINT stop exited $code"
grep -q "stop requested: stopping every process" run5.txt || fail "SIGINT not reported"
for pid in $children; do kill -0 "$pid" 2>/dev/null && fail "process $pid still running after the launch stopped"; done
grep -q "SIGKILL" run5.txt && fail "a process needed SIGKILL to stop"

[ $failures -eq 0 ] && echo "PASS: groove-launch" || { echo "$failures check(s) failed"; exit 1; }
