#!/usr/bin/env bash
# Runs a scenario launch into ./run and asserts its summary.json with check_summary.py; where the
# report wrote its CSV files, the cone figures are recomputed from them (cone_share_check.py).
# usage: run_scenario.sh GROOVE_LAUNCH LAUNCH_FILE DOMAIN [launch options ...] --check [check_summary.py options ...]
set -uo pipefail
launch=$1 file=$2 domain=$3
shift 3
launch_args=()
while [ $# -gt 0 ] && [ "$1" != "--check" ]; do launch_args+=("$1"); shift; done
[ $# -gt 0 ] && shift
rm -rf run
"$launch" "$file" --domain "$domain" --out run "${launch_args[@]}" > launch.txt 2>&1
code=$?
# The scenario's progress and verdict lines, and the report's summary line, for the test log.
grep -E 'groove-scenario (INFO|WARN|ERROR)|groove-report INFO  run.mcap|groove-launch (ERROR|WARN)' launch.txt | cut -c1-400
if [ $code -ne 0 ]; then
  tail -30 launch.txt
  echo "FAIL: groove-launch exited with $code"
  exit 1
fi
python3 "$(dirname "$0")/check_summary.py" run "$@" || exit 1
[ ! -f run/forces.csv ] || exec python3 "$(dirname "$0")/../report/cone_share_check.py" run
