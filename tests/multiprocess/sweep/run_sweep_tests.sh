#!/usr/bin/env bash
# groove-sweep end to end on three 0.2 m cells of the V-groove walk (small.sweep.yaml, DDS domains
# 150-153): a bad sweep fails before anything starts; the sweep runs two at a time and writes its
# envelope (outcomes checked by check_envelope.py); --resume skips the finished cells; SIGINT
# stops every running launch cleanly and keeps the envelope of what finished.
# usage: run_sweep_tests.sh GROOVE_SWEEP SOURCE_DIR
set -uo pipefail
sweep=$1 here=$2
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
sweep_pid=
cleanup() { [ -n "$sweep_pid" ] && kill -KILL "$sweep_pid" 2>/dev/null; true; }
trap cleanup EXIT
rm -rf bad small interrupted

# 1. A --set key no process has: an error naming the file, the cell and the key; nothing started.
"$sweep" "$here/bad_key.sweep.yaml" --out bad > bad.txt 2>&1 && fail "a sweep with an unknown key ran"
grep -q "bad_key.sweep.yaml: cell-001 (sim.wall_mu_typo=0.6): .*no process of this launch has a parameter 'sim.wall_mu_typo'" bad.txt \
  || { cat bad.txt; fail "the unknown key is not named with its file and cell"; }
ls bad/cells/*/launch.log > /dev/null 2>&1 && fail "a cell was launched despite the bad key"

# 2. The sweep: 50° walks, 55° walks the 0.2 m (its halt comes later, after 5 steps), μ_true 0.6
#    halts with a sliding foot (stopped safely, or slipped when the slip exceeds 5 mm).
"$sweep" "$here/small.sweep.yaml" --jobs 2 --out small > small.txt 2>&1
code=$?
cat small.txt
[ $code -eq 0 ] || fail "the sweep exited $code"
[ "$(grep -c '\] cell-00[0-2] (' small.txt)" -eq 3 ] || fail "not one progress line per cell"
/usr/bin/python3 "$here/check_envelope.py" small --cells 3 --outcome cell-000=walked --outcome cell-001=walked \
  --outcome "cell-002=stopped|slipped" --reason "cell-002=a stance foot keeps sliding" \
  --maps heatmap_sim.wall_angle_deg.png || fail "envelope of the sweep"

# 3. --resume: every cell finished, nothing runs again, the same envelope.
cp small/envelope.json envelope-first.json
"$sweep" "$here/small.sweep.yaml" --jobs 2 --out small --resume > resume.txt 2>&1 || fail "--resume exited non-zero"
grep -q -- "--resume: 3 cells finished already, 0 to run" resume.txt || { cat resume.txt; fail "--resume ran cells again"; }
cmp -s envelope-first.json small/envelope.json || fail "--resume changed envelope.json"

# 4. SIGINT while two cells run: every launch stops cleanly, nothing is left running, and the
#    envelope lists the cells as not run.
"$sweep" "$here/small.sweep.yaml" --jobs 2 --out interrupted > interrupted.txt 2>&1 &
sweep_pid=$!
for _ in $(seq 100); do grep -q "every cell checked" interrupted.txt && break; sleep 0.1; done
sleep 6
launches=$(pgrep -P "$sweep_pid" | tr '\n' ' ')
processes=$(for pid in $launches; do pgrep -P "$pid"; done | tr '\n' ' ')
[ -n "$processes" ] || fail "no cell was running when interrupted"
kill -INT "$sweep_pid"
wait "$sweep_pid"
code=$?
sweep_pid=
cat interrupted.txt
[ $code -ne 0 ] || fail "an interrupted sweep exited 0"
grep -q "stop requested: stopping the 2 running launches" interrupted.txt || fail "the stop is not reported"
for pid in $launches $processes; do kill -0 "$pid" 2>/dev/null && fail "process $pid still running after the sweep stopped"; done
grep -q "SIGKILL" interrupted/cells/*/launch.log && fail "a process of a cell needed SIGKILL to stop"
ls interrupted/cells/*/cell.json > /dev/null 2>&1 && fail "an interrupted cell has a result file"
/usr/bin/python3 "$here/check_envelope.py" interrupted --cells 0 --not-run 3 --maps heatmap_sim.wall_angle_deg.png \
  || fail "envelope of the interrupted sweep"

[ $failures -eq 0 ] && echo "PASS: groove-sweep" || { echo "$failures check(s) failed"; exit 1; }
