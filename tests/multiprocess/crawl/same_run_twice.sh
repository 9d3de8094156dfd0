#!/usr/bin/env bash
# Lockstep determinism: the same crawl launched twice gives the same scenario figures, every one
# but the wall-clock ones (solve times, latencies, deadline misses, wall time).
# usage: same_run_twice.sh GROOVE_LAUNCH LAUNCH_FILE DOMAIN [--set ...]
set -uo pipefail
launch=$1 file=$2 domain=$3
shift 3
for run in 1 2; do
  rm -rf "run$run"  # a recorder never overwrites a recording
  "$launch" "$file" --domain "$domain" --out "run$run" "$@" > "run$run.txt" 2>&1 || { tail -20 "run$run.txt"; echo "FAIL: run $run"; exit 1; }
done
python3 - <<'PY'
import json, sys
a, b = (json.load(open(f"run{i}/scenario.json")) for i in (1, 2))
wall = {"qp_solve_time_us", "latency_hal_state_to_wbc_command_us", "deadline_misses"}
sa = {k: v for k, v in a["summary"].items() if k not in wall}
sb = {k: v for k, v in b["summary"].items() if k not in wall}
diff = {k: (sa[k], sb.get(k)) for k in sa if sa[k] != sb.get(k)}
if diff or a["end"] != b["end"]:
    print("FAIL: the two runs differ:", diff, a["end"], b["end"])
    sys.exit(1)
print(f"PASS: {len(sa)} figures identical over {sa['ticks']} ticks (distance {sa['distance_m']} m, end {a['end']})")
PY
