#!/usr/bin/env bash
# list, echo and hz against a running publisher of two groove topics and one foreign topic (a type
# name groove does not know): the foreign topic is listed and measured but neither decoded nor
# recorded.
source "$(dirname "$0")/lib.sh"
here=$(dirname "$0")
rm -f all.mcap

start load.log "$LOAD_GENERATOR" --rate 100 --topics hal/state,estimator/state --foreign-topic vendor/blob
wait_for load.log "publishing 3 topic" 30

"$GROOVE_TOPIC" list --wait 5 > list.txt
cat list.txt
grep -Eq '^hal/state +groove::msg::HalState +1 publisher, 0 subscribers$' list.txt || fail "list: hal/state"
grep -Eq '^estimator/state +groove::msg::EstimatorState +1 publisher' list.txt || fail "list: estimator/state"
grep -Eq '^vendor/blob +vendor::msg::Blob \(foreign: not decodable\) +1 publisher' list.txt || fail "list: the foreign topic"
"$GROOVE_TOPIC" list -v --wait 5 > list_verbose.txt
cat list_verbose.txt
grep -q "topic-load-generator" list_verbose.txt || fail "list -v: the participant name"
grep -Eq '^    topic-load-generator +reliable, volatile ' list_verbose.txt || fail "list -v: the publisher's QoS"

"$GROOVE_TOPIC" echo hal/state --once > echo.yaml
cat echo.yaml
grep -q '^header:$' echo.yaml && grep -q '^  source: topic-load-generator$' echo.yaml &&
  grep -q '^joint_position:$' echo.yaml && grep -q '^- 0.1$' echo.yaml && grep -q '^imu_orientation:$' echo.yaml &&
  grep -q '^  w: 0.0$' echo.yaml && grep -q '^---$' echo.yaml || fail "echo: not the expected YAML"
"$GROOVE_TOPIC" echo hal/state --once --json > echo.json
node "$here/check_echo_json.mjs" echo.json
"$GROOVE_TOPIC" echo hal/state --once --field header.source > field.txt
[ "$(head -1 field.txt)" = "topic-load-generator" ] || { cat field.txt; fail "echo --field header.source"; }
"$GROOVE_TOPIC" echo estimator/state --once --field "covariance[80]" > element.txt
[ "$(head -1 element.txt)" = "0.09" ] || { cat element.txt; fail "echo --field covariance[80]"; }

if "$GROOVE_TOPIC" echo hal/state --field header.nothing > bad_field.log 2>&1; then fail "a bad --field was accepted"; fi
grep -q "no field 'nothing' in groove::msg::HalState.header (fields: stamp_ns, tick, source, sequence_number)" bad_field.log ||
  { cat bad_field.log; fail "unclear --field error"; }
if "$GROOVE_TOPIC" echo vendor/blob --duration 10 > foreign_echo.log 2>&1; then fail "echo decoded a foreign type"; fi
grep -q "has type 'vendor::msg::Blob', which is not one of groove's" foreign_echo.log || { cat foreign_echo.log; fail "unclear foreign-type error"; }

# Long enough for a full window even when a loaded machine slows the generator down.
"$GROOVE_TOPIC" hz hal/state --duration 10 --window 50 > hz.txt
cat hz.txt
grep -Eq '^average rate: [0-9]+\.[0-9]{3}$' hz.txt || fail "hz: no rate line"
grep -Eq '^	min: [0-9.]+s max: [0-9.]+s std dev: [0-9.]+s window: 50$' hz.txt || fail "hz: no full window of 50"
# A foreign type is learnt from discovery first: on a loaded machine that can take seconds.
"$GROOVE_TOPIC" hz vendor/blob --duration 8 > hz_foreign.txt
grep -q '^average rate: ' hz_foreign.txt || { cat hz_foreign.txt; fail "hz does not measure a foreign topic"; }

"$GROOVE_TOPIC" record --all --duration 3 -o all.mcap > record.log 2>&1 || { cat record.log; fail "record --all"; }
cat record.log
grep -q "skipping topic 'vendor/blob': its type 'vendor::msg::Blob' is not one of groove's" record.log ||
  fail "record --all did not warn about the foreign topic"
"$GROOVE_TOPIC" info all.mcap > all_info.txt
grep -q "Topic: vendor/blob" all_info.txt && fail "the foreign topic was recorded"
if "$GROOVE_TOPIC" record --all --duration 1 -o all.mcap > overwrite.log 2>&1; then fail "a recording was overwritten"; fi
grep -q "all.mcap: exists; the recorder does not overwrite recordings" overwrite.log || { cat overwrite.log; fail "unclear overwrite error"; }

if "$GROOVE_TOPIC" frobnicate > usage.log 2>&1; then fail "an unknown command was accepted"; fi
grep -q "unknown command 'frobnicate'" usage.log || fail "unclear error for an unknown command"
"$GROOVE_TOPIC" --help | grep -q "^  record \[-o FILE\]" || fail "--help does not describe record"
echo "PASS: list, echo (YAML, JSON, --field) and hz on groove and foreign topics"
