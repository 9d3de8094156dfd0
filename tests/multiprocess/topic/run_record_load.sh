#!/usr/bin/env bash
# The recorder under load: topic_load_generator publishes every groove topic at RATE Hz for
# SECONDS; `groove-topic record --all` must store every sample (none dropped, none missing, in
# order), and reports samples/s, MB/s and its CPU use. CTest runs it for 5 s; `make bench` for 60 s.
# usage: run_record_load.sh SECONDS RATE
source "$(dirname "$0")/lib.sh"
seconds=$1 rate=$2
rm -f load.mcap
ticks=$(awk "BEGIN { printf \"%d\", $seconds * $rate }")

start load.log $(realtime 10) "$LOAD_GENERATOR" --rate "$rate" --ticks "$ticks" --wait-subscribers 1 --wait-for-sigusr1
load=$LAST_PID
wait_for load.log "waiting for SIGUSR1" 30
start record.log $(realtime 20) "$GROOVE_TOPIC" record --all -o load.mcap
recorder=$LAST_PID
# Both sides of every match are in place before the first sample: the generator's writers see
# the recorder (--wait-subscribers), the recorder's readers report the generator.
wait_for_count record.log ": matched a publisher" 11 30
kill -USR1 "$load"
finish "$load" "topic_load_generator" load.log
cat load.log
# A loaded machine makes the generator skip late ticks: what it published is what must be stored.
published=$(sed -n 's/.*load done: published \([0-9]*\) ticks.*/\1/p' load.log)
[ -n "$published" ] || fail "the generator did not report what it published"
kill -INT "$recorder"
finish "$recorder" "groove-topic record" record.log
cat record.log
grep -q "recorded $((published * 11)) messages on 11 topic(s)" record.log || fail "the recorder did not store every sample"
grep -q "dropped 0$" record.log || fail "the recorder reports drops"
"$RECORD_CHECK" load load.mcap "$published" 11
"$GROOVE_TOPIC" info load.mcap
echo "PASS: 11 topics x $published samples ($ticks ticks at $rate Hz) recorded without a drop"
