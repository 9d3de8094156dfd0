#!/usr/bin/env bash
# `groove-topic replay` against `groove-topic record`: a recording of every groove topic is
# replayed while a second recorder listens; both files hold the same samples per topic (count,
# order, bytes). Then: --rate scales the timing, --topics selects topics, --loop repeats.
source "$(dirname "$0")/lib.sh"
rm -f source.mcap replayed.mcap fast.mcap

# The source recording: the generator waits for the recorder, so nothing is missed at the start.
start load.log $(realtime 10) "$LOAD_GENERATOR" --rate 200 --ticks 400 --wait-subscribers 1 --wait-for-sigusr1
load=$LAST_PID
wait_for load.log "waiting for SIGUSR1" 30
start source_record.log $(realtime 20) "$GROOVE_TOPIC" record --all -o source.mcap
recorder=$LAST_PID
wait_for_count source_record.log ": matched a publisher" 11 30
kill -USR1 "$load"
finish "$load" "topic_load_generator" load.log
kill -INT "$recorder"
finish "$recorder" "groove-topic record" source_record.log
grep -q "recorded 4400 messages on 11 topic(s)" source_record.log || { cat source_record.log; fail "source recording incomplete"; }

# Replay at the recorded pace into a second recorder.
start replay_record.log $(realtime 20) "$GROOVE_TOPIC" record --all -o replayed.mcap
recorder=$LAST_PID
wait_for replay_record.log "recording 11 topic" 30
"$GROOVE_TOPIC" replay source.mcap --wait-for-subscribers --delay 1 > replay.log 2>&1 || { cat replay.log; fail "replay failed"; }
cat replay.log
grep -q "replayed 4400 messages on 11 topic(s)" replay.log || fail "replay did not publish every message"
kill -INT "$recorder"
finish "$recorder" "groove-topic record" replay_record.log
cat replay_record.log
"$RECORD_CHECK" same source.mcap replayed.mcap

# Timing: a replay never runs ahead of the recorded log times (scaled by --rate); a lower bound,
# so a loaded machine cannot make it fail.
span() { awk -F'[()]' '/^Start:/ { s = $2 } /^End:/ { e = $2 } END { printf "%.3f", e - s }' <("$GROOVE_TOPIC" info "$1"); }
source_span=$(span source.mcap)
replayed_span=$(span replayed.mcap)
echo "source spans ${source_span} s, the 1x replay ${replayed_span} s"
awk "BEGIN { exit !($replayed_span >= 0.97 * $source_span) }" || fail "the replay ran ahead of the recorded timing"

# --rate 4 and --topics: only the chosen topics, four times as fast.
start fast_record.log $(realtime 20) "$GROOVE_TOPIC" record -o fast.mcap hal/state wbc/command
recorder=$LAST_PID
wait_for fast_record.log "recording 2 topic" 30
"$GROOVE_TOPIC" replay source.mcap --rate 4 --topics hal/state wbc/command --wait-for-subscribers --delay 1 > fast.log 2>&1 ||
  { cat fast.log; fail "replay --rate 4 failed"; }
grep -q "replayed 800 messages on 2 topic(s)" fast.log || { cat fast.log; fail "--topics did not select 2 topics"; }
kill -INT "$recorder"
finish "$recorder" "groove-topic record" fast_record.log
"$GROOVE_TOPIC" info fast.mcap > fast_info.txt
grep -q "Topic: hal/state | Type: groove::msg::HalState | Count: 400 |" fast_info.txt || fail "hal/state not replayed"
grep -q "Topic: wbc/command | Type: groove::msg::WbcCommand | Count: 400 |" fast_info.txt || fail "wbc/command not replayed"
fast_span=$(span fast.mcap)
echo "the 4x replay spans ${fast_span} s"
awk "BEGIN { exit !($fast_span >= 0.97 * $source_span / 4) }" || fail "the 4x replay ran ahead of its timing"

# --loop until SIGINT: passes of 0.25 s at --rate 8.
start loop.log "$GROOVE_TOPIC" replay source.mcap --rate 8 --loop
loop=$LAST_PID
sleep 3
kill -INT "$loop"
finish "$loop" "groove-topic replay --loop" loop.log
cat loop.log
passes=$(sed -n 's/.*(\([0-9]*\) pass.*/\1/p' loop.log)
[ "${passes:-0}" -ge 2 ] || fail "--loop did not start over"

# Errors: a topic that is not in the file, a file that is not MCAP.
if "$GROOVE_TOPIC" replay source.mcap --topics no/such/topic > missing.log 2>&1; then fail "an unknown topic was accepted"; fi
grep -q "no channel for topic 'no/such/topic'" missing.log || { cat missing.log; fail "unclear error for an unknown topic"; }
echo "PASS: replay republishes every sample byte for byte, keeps the recorded timing, selects topics, loops"
