#!/usr/bin/env bash
# Runs one fuzzer of tests/fuzz for FUZZ_SECONDS (default 8): first every input of the corpus
# folders (a regression input that crashes fails at once), then new mutations, which go into
# WORK_CORPUS. A crashing input is written to ARTIFACT_DIR and its path printed.
# usage: run_fuzzer.sh FUZZER WORK_CORPUS ARTIFACT_DIR CORPUS_DIR...
set -euo pipefail
fuzzer=$1
work=$2
artifacts=$3
shift 3
mkdir -p "$work" "$artifacts"
corpora=()
for dir in "$@"; do
  [ -d "$dir" ] && corpora+=("$dir")  # git keeps no empty folder: a corpus may not exist yet
done
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
exec "$fuzzer" -max_total_time="${FUZZ_SECONDS:-8}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$artifacts/" "$work" "${corpora[@]}"
