#!/usr/bin/env bash
# The kill matrix's bridge cell: during the V-groove crawl (lockstep, estimator), SIGKILL the
# bridge. The estimator, planner and wbc must notice that the hal/state publisher is gone, stay
# alive and wait without spinning (CPU share over 5 s wall below MAX_CPU_SHARE of one core); a
# restarted bridge (on UDP only, see below) must find them, and after groove-mode activate and
# stand the robot stands.
# usage: run_kill_bridge.sh BIN TESTS CONFIG DOMAIN MAX_CPU_SHARE
BIN=$1 TESTS=$2 CONFIG=$3 DOMAIN=$4 max_share=$5
source "$(dirname "$0")/lib.sh"

start_crawl
sleep 3   # wall: a few steps of crawl
kill_hard bridge
for name in estimator planner wbc; do await "the hal/state publisher is gone" $name 30; done
for name in estimator planner wbc; do
  before=$(cpu_s "${pid_of[$name]}")
  sleep 5
  share=$(python3 -c "print(($(cpu_s "${pid_of[$name]}") - $before) / 5.0)")
  kill -0 "${pid_of[$name]}" 2>/dev/null || fail "$name died while the bridge was gone"
  echo "figure: ${name}_cpu_share_waiting $share"
  python3 -c "import sys; sys.exit(0 if $share < $max_share else 1)" || fail "$name used $share of a core waiting"
done

# The new bridge on UDP only: on shared memory Fast DDS 2.9 would give it the dead one's ports
# and reset them under the survivors (faults_dds.xml, docs/deployment.md "After a crash").
GROOVE_DDS_PROFILE=groove_faults_udp start_bridge 4
await "lockstep: controller and 4 hal/state reader" bridge 60
activate "after the bridge restart"
stand
await "-> stand \(" planner 60
sleep 2   # wall: some ticks of standing
stop_one bridge
for name in estimator planner wbc recorder; do stop_one $name; done
grep -iw "nan" ./*.log | grep -v "fault injection on" && fail "a log mentions NaN"
"$TESTS/fault_check" run.mcap --watchdog-ticks "$(watchdog_ticks)" --expect none | tee check.txt
grep -q "^PASS" check.txt || fail "fault_check"
echo "PASS: bridge killed: the others waited, a restarted bridge resumed, standing again"
