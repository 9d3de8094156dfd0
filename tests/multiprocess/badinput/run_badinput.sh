#!/usr/bin/env bash
# Bad input on every input topic of every component during the V-groove crawl on the estimator
# (lockstep; bridge, estimator, planner, wbc and a recorder started by hand with ../faults/lib.sh).
# Every bad sample must be rejected and counted, no process may stop, nothing may reach the joints.
#   Values (GROOVE_FAULTS on each process, on the samples it takes), the whole run: NaN, Inf, an
#     out-of-range value and a tick 1000 back in 0.05 % each of every per-tick input (hal/state into
#     the estimator, planner and wbc; planner/reference into the estimator and wbc;
#     estimator/state into the planner and wbc; wbc/command into the bridge); NaN, Inf and
#     out-of-range values in 5 % each of hal/status into the planner, and in every
#     operator/command, every sim/disturbance and every system/mode request but the activation
#     (three damping requests, stop/stand/stop, three 2000 N pushes are sent while it stands up
#     and starts to crawl).
#     A stale tick is injected only where the tick orders the samples: the latest-value inputs
#     (operator/command, system/mode, hal/status, sim/disturbance) do not look at it.
#     Checked: each process's rejections equal what its injection corrupted; no bad request acted;
#     the planner crawled its scenario distance (DISTANCE_M) and stood, never halted; the bridge
#     stayed active with no watchdog trip; the recording holds no invalid sample (fault_check).
#   Malformed CDR (badinput_writer malformed) during the stand-up, before the recorder starts
#     (it would keep them): payloads that do not deserialize on all eight input topics, 50 Hz
#     each for 3 s. Checked: every process counts them on each of its inputs and is still running.
# Every process exits 0 on SIGINT.
# usage: run_badinput.sh BIN TESTS CONFIG DOMAIN CORPUS   (CORPUS: tests/fuzz/msgs/corpus)
BIN=$1 TESTS=$2 CONFIG=$3 DOMAIN=$4 CORPUS=$5
# Timeouts of the lockstep chain (a rejected per-tick sample stalls it for one of them). The
# estimator waits less for the planner's schedule of tick k-1 than the planner waits for the
# estimator's state of tick k: with equal timeouts a planner tick skipped once made the estimator
# wait out its timeout on every following tick, the planner time out just before the late state
# came and skip that tick too, and so on (measured with 30 ms everywhere: 1100 of 8000 ticks
# skipped, 0.1x real time, the watchdog tripped at 50 ticks without a command). Measured on the
# shared 2-core machine: 30-33 s (three runs) at a load average of 7-8; at 20 to 35 (other jobs) the
# chain missed 50 ticks in a row and the bridge's watchdog tripped, with these timeouts and with
# 30 ms / 60 ms / 10 ms.
INPUT_TIMEOUT_S=0.05 LOCKSTEP_TIMEOUT_S=0.1
ESTIMATOR_TIMEOUT_S=0.02
source "$(dirname "$0")/../faults/lib.sh"
# UDP only: this test starts up to six participants at once beside the running chain, and over
# shared memory one of them now and then matched nobody (Fast DDS 2.9 warning "Error receiving
# data: No such file or directory" in its log; faults_dds.xml).
export GROOVE_DDS_PROFILE=groove_faults_udp
# The crawl's scenario distance (planner): of the CoM reference from the crawl start, which
# shifts some 0.1 m sideways in the first step; 0.15 m is two steps, then the robot stands.
DISTANCE_M=0.15

P=0.0005
per_tick() { echo "nan=$P,inf=$P,range=$P,stale=$P,seed=$1"; }
# Every sample corrupted, the kind drawn: seed 8 gives range, NaN, Inf for samples 0, 1, 2.
every="nan=0.34,inf=0.5,range=1,seed=8"
# system/mode: seed 498 leaves request 0 (the activation) valid and corrupts 1, 2, 3 (range, NaN,
# Inf) and the following ones; the checks below verify it.
mode_faults="nan=0.3,inf=0.5,range=0.95,seed=498"

estimator_faults="in:hal/state:$(per_tick 11);in:planner/reference:$(per_tick 12)"
planner_faults="in:hal/state:$(per_tick 21);in:estimator/state:$(per_tick 22);in:operator/command:$every;in:hal/status:nan=0.05,inf=0.05,range=0.05,seed=23"
wbc_faults="in:hal/state:$(per_tick 31);in:estimator/state:$(per_tick 32);in:planner/reference:$(per_tick 33)"
bridge_faults="in:wbc/command:$(per_tick 41);in:system/mode:$mode_faults;in:sim/disturbance:$every"

# The recorder keeps what the components publish (fault_check judges it), not the requests: so
# the receiver is the only reader of a request, and groove-mode's acknowledgment is its.
start_output_recorder() {
  start recorder "$BIN/groove-topic" record -o run.mcap hal/state hal/status sim/ground_truth wbc/command wbc/grf \
    estimator/state planner/reference
}

rm -f -- *.log run.mcap  # a previous run's, in this test's work folder (the recorder does not overwrite)
t0=$SECONDS
INPUT_TIMEOUT_S=$ESTIMATOR_TIMEOUT_S GROOVE_FAULTS=$estimator_faults start_estimator
GROOVE_FAULTS=$planner_faults start_planner --auto-start crawl --set scenario.distance_m=$DISTANCE_M
GROOVE_FAULTS=$wbc_faults start_wbc
GROOVE_FAULTS=$bridge_faults start_bridge 3
await "lockstep: controller and 3 hal/state reader" bridge 60
activate "bad input test"

"$TESTS/badinput_writer" malformed --corpus "$CORPUS" --rate-hz 50 >> writer.log 2>&1 || fail "badinput_writer malformed: $(tail -1 writer.log)"
for name in bridge estimator planner wbc; do
  kill -0 "${pid_of[$name]}" 2>/dev/null || fail "$name stopped on malformed samples"
done
start_output_recorder

# Requests that would damp the robot, keep it from crawling or stop the crawl, or push it over if
# one got through, sent during the stand-up and the crawl, side by side (each groove-mode is a new
# participant: all in turn took 9 s). The operator commands go one after the other: the
# planner's reader keeps the latest only.
senders=()
for i in 1 2 3; do "$BIN/groove-mode" damping --reason "bad input $i" --wait-s 20 >> mode.log 2>&1 & senders+=($!); done
(for action in stop stand stop; do "$BIN/groove-mode" "$action" --wait-s 20 >> mode.log 2>&1 || exit 1; done) & senders+=($!)
"$TESTS/badinput_writer" push --count 3 >> writer.log 2>&1 & senders+=($!)
# await_crawl: until the planner crawls; at once if it halted or went back to idle (the bridge damped).
await_crawl() {
  for _ in $(seq 900); do
    grep -q -- "-> crawl" planner.1.log && return 0
    grep -qE "halted|-> idle" planner.1.log && fail "no crawl: $(grep -E 'halted|-> idle' planner.1.log | head -1)"
    sleep 0.1
  done
  fail "no '-> crawl' in planner.1.log within 90 s"
}
await_crawl
echo "crawling after $((SECONDS - t0)) s"
for sender in "${senders[@]}"; do wait "$sender" || fail "a bad request was not acknowledged (mode.log, writer.log)"; done
grep -q "crawl -> " planner.1.log && fail "the crawl ended before every bad request was sent: $(grep 'crawl -> ' planner.1.log)"
echo "bad requests sent after $((SECONDS - t0)) s"

await "stopping -> stand" planner 120
stop_one bridge
stop_one planner
stop_one wbc
stop_one estimator
stop_one recorder
echo "wall time $((SECONDS - t0)) s"
grep -v "DDS participant" writer.log

# --- checks -------------------------------------------------------------------------------------
# samples / corrupted NAME TOPIC: what NAME's fault injection took and corrupted on TOPIC (exit line).
injection() { grep -oE "fault injection on $2: [0-9]+ samples, [0-9]+ dropped, [0-9]+ corrupted" "$1.1.log"; }
samples() { injection "$1" "$2" | grep -oE "^fault injection on $2: [0-9]+" | grep -oE "[0-9]+$"; }
corrupted() { injection "$1" "$2" | grep -oE "[0-9]+ corrupted" | grep -oE "[0-9]+"; }
# counted NAME REGEX: the number in NAME's stop line matched by REGEX ("rejected [0-9]+ hal/state").
counted() { grep "stopping" "$1.1.log" | grep -oE "$2" | grep -oE "[0-9]+" | head -1; }
expect_equal() {  # WHAT REJECTED CORRUPTED [MINIMUM]
  [ -n "$2" ] && [ -n "$3" ] || fail "$1: no count in the logs"
  [ "$3" -ge "${4:-1}" ] || fail "$1: $3 corrupted, fewer than ${4:-1}"
  [ "$2" -eq "$3" ] || fail "$1: $2 rejected, $3 corrupted"
  echo "figure: $1 rejected $2 of $3 corrupted"
}

expect_equal "estimator hal/state" "$(counted estimator 'rejected [0-9]+ hal/state')" "$(corrupted estimator hal/state)"
expect_equal "estimator planner/reference" "$(counted estimator '[0-9]+ reference')" "$(corrupted estimator planner/reference)"
expect_equal "planner hal/state" "$(counted planner 'rejected [0-9]+ hal/state')" "$(corrupted planner hal/state)"
expect_equal "planner estimator/state" "$(counted planner '[0-9]+ base state')" "$(corrupted planner estimator/state)"
expect_equal "planner operator/command" "$(counted planner '[0-9]+ operator/command')" "$(corrupted planner operator/command)" 3
expect_equal "wbc hal/state" "$(counted wbc 'rejected [0-9]+ hal/state')" "$(corrupted wbc hal/state)"
expect_equal "wbc planner/reference" "$(counted wbc '[0-9]+ reference')" "$(corrupted wbc planner/reference)"
expect_equal "wbc estimator/state" "$(counted wbc '[0-9]+ base state')" "$(corrupted wbc estimator/state)"
# The bridge: NaN/Inf/out of range by the conversion; a stale tick by the safety layer (older
# than the command in force) or as the older of two commands taken in one tick.
bridge_rejected=$(( $(counted bridge '[0-9]+ rejected commands') + $(counted bridge '[0-9]+ stale commands ignored') ))
expect_equal "bridge wbc/command" "$bridge_rejected" "$(corrupted bridge wbc/command)"
# Counted by the bridge and the planner without a total in their stop lines: the first rejection
# is logged, and the injection corrupted every sample (all but the activation on system/mode).
grep -qE "sim/disturbance tick [0-9]+ rejected: field " bridge.1.log || fail "the bridge logged no rejected sim/disturbance"
[ "$(corrupted bridge sim/disturbance)" -eq "$(samples bridge sim/disturbance)" ] && [ "$(samples bridge sim/disturbance)" -eq 3 ] \
  || fail "sim/disturbance: $(corrupted bridge sim/disturbance) of $(samples bridge sim/disturbance) corrupted"
echo "figure: bridge sim/disturbance rejected $(samples bridge sim/disturbance) of $(samples bridge sim/disturbance)"
grep -qE "system/mode tick [0-9]+ rejected: field request" bridge.1.log || fail "the bridge logged no rejected system/mode"
mode_samples=$(samples bridge system/mode)
[ "$(corrupted bridge system/mode)" -eq $((mode_samples - 1)) ] && [ "$mode_samples" -ge 4 ] && [ "$mode_samples" -le 17 ] \
  || fail "system/mode: $(corrupted bridge system/mode) of $mode_samples requests corrupted (all but the activation expected)"
echo "figure: bridge system/mode rejected $((mode_samples - 1)) of $mode_samples requests (the activation passed)"
grep -qE "hal/status tick [0-9]+ rejected: field " planner.1.log || fail "the planner logged no rejected hal/status"
[ "$(corrupted planner hal/status)" -gt 0 ] || fail "no hal/status was corrupted"
echo "figure: planner hal/status corrupted $(corrupted planner hal/status) of $(samples planner hal/status)"

# None of the bad requests acted; the robot crawled on.
[ "$(grep -c "requested by" bridge.1.log)" -eq 1 ] || fail "the bridge acted on a request other than the activation"
grep -q "disturbance on" bridge.1.log && fail "the bridge applied a disturbance"
grep -q "operator command" planner.1.log && fail "the planner acted on an operator/command"
grep -qE "halted|-> idle" planner.1.log && fail "the planner halted or went idle: $(grep -E 'halted|-> idle' planner.1.log | head -1)"
end_of_crawl=$(grep -oE "crawl -> stopping \([0-9]+ steps, [0-9.]+ m\)" planner.1.log)
[ "$(grep -c "crawl -> " planner.1.log)" -eq 1 ] && [ -n "$end_of_crawl" ] || fail "the crawl did not end once, at its distance"
distance=$(echo "$end_of_crawl" | grep -oE "[0-9.]+ m" | grep -oE "[0-9.]+")
awk -v d="$distance" -v want=$DISTANCE_M 'BEGIN { exit !(d >= want) }' || fail "the crawl stopped at $distance m, before $DISTANCE_M m"
echo "figure: $end_of_crawl"
grep -qE "mode active, 0 watchdog trips" bridge.1.log || fail "the bridge did not end active without watchdog trips"

# Malformed payloads: counted on every input of every process.
for pair in bridge:wbc/command bridge:system/mode bridge:sim/disturbance estimator:hal/state \
            estimator:planner/reference planner:hal/state planner:estimator/state planner:operator/command \
            planner:hal/status wbc:hal/state wbc:estimator/state wbc:planner/reference; do
  name=${pair%%:*} topic=${pair#*:}
  count=$(grep -oE "$topic: [0-9]+ malformed samples rejected" "$name.1.log" | grep -oE "^[^ ]+ [0-9]+" | grep -oE "[0-9]+$")
  [ -n "$count" ] && [ "$count" -gt 0 ] || fail "$name counted no malformed $topic"
  echo "figure: $name $topic malformed rejected $count"
done

"$TESTS/fault_check" run.mcap --watchdog-ticks "$(watchdog_ticks)" --expect none > check.log 2>&1
status=$?
cat check.log
[ $status -eq 0 ] || fail "fault_check: $(tail -1 check.log)"
grep -h "stopping" bridge.1.log planner.1.log estimator.1.log wbc.1.log | cut -c25-400
echo "PASS: every bad input rejected and counted, every process running, nothing reached the joints"
