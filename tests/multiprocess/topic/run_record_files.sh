#!/usr/bin/env bash
# Recording files and their failure modes: --duration and --split-size; a recorder killed with
# SIGKILL leaves a file readable up to its last complete chunk (groove-topic info and @mcap/core's
# stream reader agree on what is there); truncated, corrupted and non-MCAP files give a clear
# warning or error, never a crash.
# The recorders here use the UDP-only localhost profile: a SIGKILLed process cannot remove its
# shared-memory segments, and other tests count those.
source "$(dirname "$0")/lib.sh"
udp=(--dds-profile groove_udp_loopback)
rm -f killed.mcap complete.mcap

start load.log "$LOAD_GENERATOR" --rate 1000
wait_for load.log "publishing 11 topic" 30

# record LOG ARGS...: starts a recorder of every topic and waits until it has found all 11
# publishers (discovery between UDP-only and shared-memory participants can take seconds).
record_all() {
  local log=$1
  shift
  start "$log" "$GROOVE_TOPIC" record --all "${udp[@]}" "$@"
  recorder=$LAST_PID
  wait_for_count "$log" ": matched a publisher" 11 30
}

# --split-size: several files, each complete, splitting the stream between them; SIGTERM stops.
rm -f split_*.mcap
record_all split.log --split-size 512K -o split.mcap
sleep 3
kill -TERM "$recorder"
finish "$recorder" "groove-topic record --split-size" split.log
cat split.log
files=(split_*.mcap)
[ "${#files[@]}" -ge 3 ] || fail "--split-size 512K made ${#files[@]} file(s)"
total=0
for f in "${files[@]}"; do
  "$GROOVE_TOPIC" info "$f" > "$f.info" 2> "$f.warnings" || fail "info $f"
  [ ! -s "$f.warnings" ] || { cat "$f.warnings"; fail "$f has warnings"; }
  total=$((total + $(info_value Messages "$f.info")))
done
recorded=$(sed -n 's/.*recorded \([0-9]*\) messages.*/\1/p' split.log)
[ "$total" -eq "$recorded" ] || fail "the split files hold $total messages, the recorder stored $recorded"
echo "ok: ${#files[@]} split files, $total messages in all"

# SIGKILL in the middle of a recording.
record_all killed.log --chunk-size 64K -o killed.mcap
sleep 3
kill -KILL "$recorder"
wait "$recorder" 2>/dev/null || true
"$GROOVE_TOPIC" info killed.mcap > killed.info 2> killed.warnings || { cat killed.warnings; fail "info on the killed recording"; }
cat killed.info killed.warnings
grep -q "truncated" killed.warnings || fail "no truncation warning"
grep -q "^Index: *rebuilt by scanning the data section$" killed.info || fail "the index was not rebuilt"
messages=$(info_value Messages killed.info)
[ "$messages" -gt 10000 ] || fail "only $messages messages readable after 3 s at 11 kHz"
node "$MCAP_COUNTS" "$NPM_PREFIX" killed.mcap --stream > killed.counts
cat killed.counts
[ "$(field messages killed.counts)" = "$messages" ] || fail "@mcap/core's stream reader finds another prefix"
[ "$(field complete killed.counts)" = "false" ] || fail "@mcap/core thinks the killed file is complete"
echo "ok: the killed recording has $messages readable messages, as @mcap/core's stream reader sees too"

# A complete file (--duration ends it), then damaged copies of it.
record_all complete.log --duration 6 --chunk-size 64K -o complete.mcap
finish "$recorder" "groove-topic record --duration" complete.log
"$GROOVE_TOPIC" info complete.mcap > complete.info
all=$(info_value Messages complete.info)
size=$(stat -c %s complete.mcap)

head -c $((size / 2)) complete.mcap > half.mcap
"$GROOVE_TOPIC" info half.mcap > half.info 2> half.warnings || fail "info on a truncated file"
grep -q "truncated" half.warnings || fail "no warning for a file cut in half"
half=$(info_value Messages half.info)
[ "$half" -gt 0 ] && [ "$half" -lt "$all" ] || fail "a file cut in half reads $half of $all messages"

cp complete.mcap flipped.mcap
printf '\xa5' | dd of=flipped.mcap bs=1 seek=$((size / 3)) conv=notrunc status=none
"$GROOVE_TOPIC" info flipped.mcap > flipped.info 2> flipped.warnings || fail "info on a corrupted file"
cat flipped.warnings
grep -q "fails its CRC" flipped.warnings || fail "no CRC warning for a corrupted byte"
flipped=$(info_value Messages flipped.info)
[ "$flipped" -lt "$all" ] || fail "a corrupted chunk was read"

printf 'not a recording\n' > text.mcap
: > empty.mcap
for bad in text.mcap empty.mcap missing.mcap; do
  status=0
  "$GROOVE_TOPIC" info "$bad" > "$bad.out" 2>&1 || status=$?
  [ "$status" -eq 1 ] || { cat "$bad.out"; fail "info $bad exited with $status"; }
  grep -Eq "ERROR .*$bad: (not an MCAP file|cannot open)" "$bad.out" || { cat "$bad.out"; fail "unclear error for $bad"; }
done
if "$GROOVE_TOPIC" replay text.mcap > replay_bad.log 2>&1; then fail "replay accepted a non-MCAP file"; fi
grep -q "not an MCAP file" replay_bad.log || fail "unclear replay error"
echo "PASS: split files, a killed recorder's file, truncated, corrupted and non-MCAP files"
