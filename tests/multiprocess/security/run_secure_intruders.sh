#!/usr/bin/env bash
# DDS Security against intruders, with the real bridge: the V-groove scenario (LAUNCH_FILE, every
# process on this computer with its own identity, every participant on the groove_localhost_secure
# profile) runs twice in lockstep, the second time with three intruders writing wbc/command every
# 2 ms from before the first process starts until the run is over (intruder_commander.cpp: tick
# 2^62, zero torque):
#   no_identity    a participant without security
#   foreign_ca     the wbc's identity and permissions, signed by another CA (same names)
#   no_permission  the estimator's genuine identity, whose permissions lack wbc/command
# Checks: no_permission cannot create its writer; the other two write all along but no reader
# ever matches them; the bridge saw no rejected command and no lockstep timeout; the recorder
# (which subscribes every topic) got exactly one wbc/command per hal/state; and every figure of
# the second run's scenario.json equals the first run's, except the wall-clock ones (solve
# times, latencies, wall time): nothing else changed in the run.
# usage: run_secure_intruders.sh GROOVE_LAUNCH LAUNCH_FILE INTRUDER MAKE_PKI DOMAIN
#   GROOVE_SECURE_DISTANCE_M (default 0.2): the crawl's length.
set -uo pipefail
launch=$1 launch_file=$2 intruder=$3 make_pki=$4
export GROOVE_DOMAIN_ID=$5
distance=${GROOVE_SECURE_DISTANCE_M:-0.2}
unset ROS_DISCOVERY_SERVER FASTRTPS_DEFAULT_PROFILES_FILE GROOVE_DDS_PROFILES_FILE GROOVE_DDS_PROFILE GROOVE_DDS_INTERFACE
# Every participant, the intruders too (so that only security keeps them out), discovers on one
# unicast port: with groove_localhost, Fast DDS 2.9 sometimes never authenticated a pair of
# processes under security (deploy/dds/localhost.xml, groove_localhost_secure, says why).
export GROOVE_DDS_PROFILE=groove_localhost_secure
rm -rf pki foreign clean intruded ./*.log
pids=()
cleanup() { for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null; done; true; }
trap cleanup EXIT
trap 'exit 130' INT TERM
fail() {
  echo "FAIL: $*"
  for log in ./*.log; do [ -f "$log" ] && { echo "--- tail of $log"; tail -15 "$log"; }; done
  exit 1
}

"$make_pki" pki "$GROOVE_DOMAIN_ID" > make_pki.log 2>&1 || fail "make-pki.sh pki"
"$make_pki" foreign "$GROOVE_DOMAIN_ID" >> make_pki.log 2>&1 || fail "make-pki.sh foreign"   # same names, another CA

run() {  # run NAME: the secure scenario into folder NAME
  GROOVE_DDS_SECURITY_DIR=$PWD/pki GROOVE_DDS_IDENTITY=launch \
    "$launch" "$launch_file" --out "$1" --set "scenario.distance_m=$distance" > "$1.log" 2>&1 ||
    fail "the secure scenario '$1' failed (groove-launch exit $?)"
}

run clean

"$intruder" > no_identity.log 2>&1 &
pids+=($!)
GROOVE_DDS_SECURITY_DIR=foreign GROOVE_DDS_IDENTITY=wbc "$intruder" > foreign_ca.log 2>&1 &
pids+=($!)
GROOVE_DDS_SECURITY_DIR=pki GROOVE_DDS_IDENTITY=estimator "$intruder" > no_permission.log 2>&1 &&
  fail "no_permission: the intruder ran"
grep -q "cannot create a writer for 'wbc/command'" no_permission.log || fail "no_permission: not refused its wbc/command writer"
for log in no_identity.log foreign_ca.log; do
  for _ in $(seq 100); do grep -q "writing wbc/command" "$log" && break; sleep 0.1; done
  grep -q "writing wbc/command" "$log" || fail "$log: the intruder did not start"
done

run intruded

for pid in "${pids[@]}"; do
  kill -0 "$pid" 2>/dev/null || fail "an intruder ended by itself"
  kill -TERM "$pid"
  wait "$pid" || fail "an intruder exited with $? when stopped"
done
pids=()
for name in no_identity foreign_ca; do
  line=$(grep -o "intruder: [0-9]* wbc/command written, at most [0-9]* reader(s) matched" "$name.log") ||
    fail "$name: no summary line"
  echo "$name: $line"
  written=$(echo "$line" | awk '{print $2}')
  matched=$(echo "$line" | awk '{print $7}')
  [ "$written" -gt 1000 ] || fail "$name: only $written commands written"
  [ "$matched" -eq 0 ] || fail "$name: $matched reader(s) matched the intruder's writer"
done

# The recorder's totals per topic (recorded + dropped under load): one wbc/command per hal/state.
recorded() {  # recorded RUN TOPIC
  sed -n "s|.* $2  *[a-zA-Z:]*  *\([0-9]*\) messages, dropped \([0-9]*\) .*|\1 \2|p" "$1/recorder.log" | awk '{print $1 + $2}'
}
for run in clean intruded; do
  grep -q "0 rejected commands (0 by the conversion), 0 overruns, 0 lockstep timeouts" "$run/bridge.log" ||
    fail "$run: the bridge rejected commands or timed out ($(grep 'stopping after' "$run/bridge.log"))"
  states=$(recorded "$run" hal/state)
  commands=$(recorded "$run" wbc/command)
  echo "$run: recorded $states hal/state, $commands wbc/command"
  [ -n "$states" ] && [ "$states" -gt 0 ] && [ "$commands" = "$states" ] ||
    fail "$run: the recording does not hold one wbc/command per hal/state"
done

/usr/bin/python3 - <<'PY' || fail "the intruded run differs from the clean one"
import json, sys
a, b = (json.load(open(f"{run}/scenario.json")) for run in ("clean", "intruded"))
wall = {"qp_solve_time_us", "latency_hal_state_to_wbc_command_us", "deadline_misses"}
sa = {k: v for k, v in a["summary"].items() if k not in wall}
sb = {k: v for k, v in b["summary"].items() if k not in wall}
diff = {k: (sa[k], sb.get(k)) for k in sa if sa[k] != sb.get(k)}
for key in ("end", "passed", "violations"):
    if a[key] != b[key]:
        diff[key] = (a[key], b[key])
if diff:
    print("differences (clean, intruded):", diff)
    sys.exit(1)
print(f"identical: {len(sa)} figures over {sa['ticks']} ticks (distance {sa['distance_m']} m, "
      f"end {a['end']}, fell {sa['fell']}, verdict {'passed' if a['passed'] else 'failed: ' + '; '.join(a['violations'])})")
PY
echo "PASS: the intruders got no command to the bridge and changed nothing in the secure scenario"
