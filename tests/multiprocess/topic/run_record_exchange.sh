#!/usr/bin/env bash
# Records a lockstep groove-exchange run (both roles as processes) with `groove-topic record`,
# then: every recorded sample is byte-equal to what the exchange published, in order; no drop;
# @mcap/core (an independent reader) finds the same channels, schemas and messages as
# `groove-topic info`; and Foxglove's OMG IDL parser and CDR reader decode every message from
# the schema stored in the file.
# usage: run_record_exchange.sh TICKS   (tools from the environment, see CMakeLists.txt)
source "$(dirname "$0")/lib.sh"
ticks=$1

# groove-exchange starts publishing once its writer has any subscriber: with the recorder as a
# third party that is sometimes the recorder alone (the peer then misses tick 0 and the exchange
# times out at tick 0) or the peer alone (the recorder misses the first ticks and reports them as
# "published before the recorder matched"). Either start-up race repeats the run, up to 10 times,
# with a short reply timeout; anything else fails at once. (Measured: about half the runs start
# cleanly. A groove-exchange parameter for the number of subscribers to wait for would remove this.)
attempts=10
for attempt in $(seq 1 $attempts); do
  rm -f exchange.mcap
  start record.log $(realtime 20) "$GROOVE_TOPIC" record -o exchange.mcap hal/state wbc/command
  recorder=$LAST_PID
  wait_for record.log "recording 2 topic" 30
  start command.log "$EXCHANGE" --role command --config "$EXCHANGE_CONFIG" --set exchange.messages="$ticks" \
    --set exchange.reply_timeout_s=2
  command=$LAST_PID
  # The recorder and the command side know each other before the state side starts.
  wait_for record.log "wbc/command: matched a publisher" 30
  start state.log "$EXCHANGE" --role state --config "$EXCHANGE_CONFIG" --set exchange.messages="$ticks" \
    --set exchange.reply_timeout_s=2
  state=$LAST_PID
  state_status=0
  wait "$state" || state_status=$?
  if [ "$state_status" -ne 0 ]; then
    cat state.log
    grep -q "no wbc/command for tick 0 " state.log || fail "groove-exchange --role state failed after the start"
    kill -TERM "$command" "$recorder" 2>/dev/null || true
    wait "$command" "$recorder" 2>/dev/null || true
    echo "attempt $attempt: the exchange did not start (its peer missed tick 0); repeating"
    continue
  fi
  finish "$command" "groove-exchange --role command" command.log
  cat state.log command.log
  grep -q "exchange ok: $ticks hal/state sent" state.log || fail "the exchange did not complete"
  kill -INT "$recorder"
  finish "$recorder" "groove-topic record" record.log
  cat record.log
  [ "$(grep -c 'published before the recorder matched: 0$' record.log)" -eq 2 ] && break
  echo "attempt $attempt: the recorder matched a writer after its first samples; repeating"
  [ "$attempt" -lt "$attempts" ] || fail "no clean start in $attempts attempts"
done
[ -f exchange.mcap ] && grep -q "exchange ok: $ticks hal/state sent" state.log || fail "no clean start in $attempts attempts"
grep -q "recorded $((2 * ticks)) messages on 2 topic(s)" record.log || fail "the recorder did not record every sample"
grep -q "dropped 0$" record.log || fail "the recorder reports drops"

"$RECORD_CHECK" exchange exchange.mcap "$ticks"

"$GROOVE_TOPIC" info exchange.mcap > info.txt
cat info.txt
node "$MCAP_COUNTS" "$NPM_PREFIX" exchange.mcap > counts.txt
cat counts.txt
[ "$(field channels counts.txt)" = "$(info_value Channels info.txt)" ] || fail "channel counts differ"
[ "$(field schemas counts.txt)" = "$(info_value Schemas info.txt)" ] || fail "schema counts differ"
[ "$(field messages counts.txt)" = "$(info_value Messages info.txt)" ] || fail "message counts differ"
[ "$(field messages counts.txt)" = "$((2 * ticks))" ] || fail "@mcap/core reads $(field messages counts.txt) messages"
[ "$(field statistics_messages counts.txt)" = "$((2 * ticks))" ] || fail "statistics record disagrees"
grep -q "^topic=hal/state encoding=cdr schema=groove::msg::HalState schema_encoding=omgidl count=$ticks$" counts.txt ||
  fail "@mcap/core sees another hal/state channel"
grep -q "^topic=wbc/command encoding=cdr schema=groove::msg::WbcCommand schema_encoding=omgidl count=$ticks$" counts.txt ||
  fail "@mcap/core sees another wbc/command channel"
node "$MCAP_COUNTS" "$NPM_PREFIX" exchange.mcap --stream > stream.txt
[ "$(field messages stream.txt)" = "$((2 * ticks))" ] && [ "$(field complete stream.txt)" = "true" ] ||
  fail "@mcap/core's stream reader: $(cat stream.txt)"
# Foxglove's own IDL parser and CDR reader decode every message from the schema in the file.
node "$(dirname "$0")/foxglove_decode.mjs" "$NPM_PREFIX" exchange.mcap --exchange > decoded.txt || { cat decoded.txt; fail "Foxglove's decoder"; }
cat decoded.txt
[ "$(field decoded decoded.txt)" = "$((2 * ticks))" ] || fail "Foxglove's decoder read $(field decoded decoded.txt) messages"
echo "PASS: $ticks lockstep ticks recorded exactly; @mcap/core agrees with groove-topic info; Foxglove's decoder reads every message"
