#!/usr/bin/env bash
# `make soak` (not in CI): the real-time V-groove walk (deploy/launch/soak-realtime.yaml: bridge
# at 1 kHz on the wall clock, estimator, planner, wbc, the scenario judge) for SOAK_MINUTES
# (default 30) minutes of simulated time, the robot crawling forward and back along the groove, and
# what a long run shows:
#   - deadline misses at 1 kHz (wbc/command more than 1 ms after its hal/state) and the
#     hal/state -> wbc/command latency p50/p99/p99.9/max, both measured by groove-scenario from
#     the DDS source timestamps (when the bridge wrote hal/state, when the wbc wrote its answer;
#     scenario.json);
#   - the bridge's overruns (ticks whose work did not fit in the period) and watchdog trips;
#   - every process's RSS (/proc/PID/status VmRSS) every SOAK_RSS_PERIOD_S (10) s, in rss.csv,
#     and per process at the start (the first sample once the judge reports progress), the end
#     and the largest.
# The figures go to BUILD_DIR/soak/soak.json and are printed; the logs are beside them (the
# previous soak's folder is replaced).
#
# Turning round: the planner starts crawling forward (its scenario step, 0.15 m per 8 s cycle);
# when the judge's progress line (every 5 s of sim time) shows the CoM SOAK_FAR_M (1.8) m from
# where it started, soak.sh commands the same crawl backwards (groove-mode crawl --speed -step/cycle),
# and forward again at SOAK_NEAR_M (0.4) m. The groove (terrain_vgroove50.yaml) reaches from
# 0.6 m behind the start to 3.2 m ahead, the feet 0.37 m ahead and behind the CoM: the reaction
# delay (up to a progress period and the rest of the cycle already planned) took the robot 0.16 m
# past SOAK_NEAR_M in a lockstep trial. Backwards the planner steps in the mirrored leg order
# (components/planning/README.md, "Crawl").
#
# SOAK_WATCHDOG_S (default: the robot's, hal/hyq/safety.yaml, 0.05 s) replaces the bridge's
# watchdog timeout for the soak (a copy of the safety file in the soak's folder): on a shared
# machine a stall of the whole chain longer than the robot's 50 ms trips it, the robot is lowered
# and the soak is over; with a longer one the soak measures the stalls (latency max, misses)
# instead of ending at the first.
#
# usage: deploy/soak.sh [BUILD_DIR]   env: SOAK_MINUTES SOAK_DOMAIN (43) SOAK_FAR_M SOAK_NEAR_M SOAK_RSS_PERIOD_S SOAK_WATCHDOG_S
# Exit 0 when the run lasted its time (the judge's time limit) with no watchdog trip; 1 otherwise.
set -uo pipefail
build_dir=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
case "$build_dir" in /*) ;; *) build_dir="$root/$build_dir" ;; esac
bin="$build_dir/bin"
out="$build_dir/soak"
minutes=${SOAK_MINUTES:-30}
domain=${SOAK_DOMAIN:-43}
far_m=${SOAK_FAR_M:-1.8}
near_m=${SOAK_NEAR_M:-0.4}
rss_period_s=${SOAK_RSS_PERIOD_S:-10}
export GROOVE_DOMAIN_ID=$domain  # for groove-mode; groove-launch gets --domain

awk -v m="$minutes" 'BEGIN { exit !(m > 0) }' || { echo "soak: SOAK_MINUTES '$minutes' is not a number of minutes > 0"; exit 1; }
for exe in groove-launch groove-mode groove-estimator groove-planner groove-wbc groove-scenario groove-bridge; do
  [ -x "$bin/$exe" ] || { echo "soak: $bin/$exe missing: build first (make build)"; exit 1; }
done
rm -rf "$out"
mkdir -p "$out"
safety_args=()
if [ -n "${SOAK_WATCHDOG_S:-}" ]; then
  awk -v w="$SOAK_WATCHDOG_S" 'BEGIN { exit !(w > 0) }' || { echo "soak: SOAK_WATCHDOG_S '$SOAK_WATCHDOG_S' is not a time > 0"; exit 1; }
  sed -E "s/^( *watchdog_timeout_s:).*/\1 $SOAK_WATCHDOG_S/" "$root/hal/hyq/safety.yaml" > "$out/safety.yaml"
  safety_args=(--set "robot.safety=$out/safety.yaml")
fi

# The crawl of the planner's parameter file: step per cycle and the cycle (4 legs x (shift + swing)).
planner_yaml="$root/deploy/config/planner.yaml"
param() { grep -E "^ +$1:" "$planner_yaml" | head -1 | sed -E 's/^[^:]+: *([-0-9.eE+]+).*/\1/'; }
step_m=$(param step_length_m)
cycle_s=$(awk -v a="$(param shift_duration_s)" -v b="$(param swing_duration_s)" 'BEGIN { print 4 * (a + b) }')
back_speed=$(awk -v s="$step_m" -v c="$cycle_s" 'BEGIN { printf "%.6f", -s / c }')
limit_s=$(awk -v m="$minutes" 'BEGIN { printf "%.1f", m * 60 }')

echo "soak: $minutes min of the real-time V-groove walk, forward and back between $near_m and $far_m m"
echo "      (step $step_m m per $cycle_s s cycle; backwards --speed $back_speed m/s); DDS domain $domain; logs in $out/"
[ -n "${SOAK_WATCHDOG_S:-}" ] && echo "      watchdog timeout $SOAK_WATCHDOG_S s for this soak (the robot's: hal/hyq/safety.yaml)"
"$bin/groove-launch" "$root/deploy/launch/soak-realtime.yaml" --domain "$domain" --out "$out" \
  --set scenario.time_limit_s="$limit_s" "${safety_args[@]}" > "$out/launch.log" 2>&1 &
launch_pid=$!
trap 'kill -INT $launch_pid 2>/dev/null' INT TERM

names=(launch estimator planner wbc scenario bridge)
declare -A pid_of=([launch]=$launch_pid)
rss_kb() { awk '/^VmRSS:/ { print $2 }' "/proc/$1/status" 2>/dev/null; }
echo "time_s,$(IFS=,; echo "${names[*]/%/_rss_kB}")" > "$out/rss.csv"

direction=forward
turns=0
running_since=""
start_s=$SECONDS
next_rss_s=0
accepted() { grep -c "operator command 'crawl'.*: accepted" "$out/planner.log" 2>/dev/null; }
turn() {  # turn DIRECTION ARGS...: groove-mode crawl ARGS until the planner logs it accepted
  local to=$1 before
  shift
  before=$(accepted)
  for _ in 1 2 3; do
    if ! "$bin/groove-mode" crawl "$@" --wait-s 10 >> "$out/mode.log" 2>&1; then
      echo "soak: groove-mode crawl $* failed: $(tail -1 "$out/mode.log")"
      break
    fi
    for _ in $(seq 20); do
      if [ "$(accepted)" -gt "$before" ]; then
        direction=$to
        turns=$((turns + 1))
        echo "soak: $(date -u +%H:%M:%S) at $distance m: crawl $to"
        return 0
      fi
      sleep 0.1
    done
  done
  echo "soak: the crawl $to was not accepted by the planner: stopping the launch"
  direction=none
  kill -INT $launch_pid 2>/dev/null
}
while kill -0 $launch_pid 2>/dev/null; do
  for name in "${names[@]}"; do
    [ -n "${pid_of[$name]:-}" ] && continue
    pid=$(grep -oE "started '$name' \(pid [0-9]+\)" "$out/launch.log" 2>/dev/null | grep -oE "[0-9]+" | tail -1)
    [ -n "$pid" ] && pid_of[$name]=$pid
  done
  elapsed=$((SECONDS - start_s))
  if [ $elapsed -ge $next_rss_s ]; then
    row=$elapsed
    for name in "${names[@]}"; do row="$row,$( [ -n "${pid_of[$name]:-}" ] && rss_kb "${pid_of[$name]}")"; done
    echo "$row" >> "$out/rss.csv"
    next_rss_s=$((next_rss_s + rss_period_s))
  fi
  progress=$(grep -oE "progress: sim [0-9.]+ s, distance [0-9.]+ m" "$out/scenario.log" 2>/dev/null | tail -1)
  if [ -n "$progress" ]; then
    distance=$(echo "$progress" | grep -oE "[0-9.]+ m$" | grep -oE "[0-9.]+")
    [ -z "$running_since" ] && running_since=$elapsed
    if [ $direction = forward ] && awk -v d="$distance" -v f="$far_m" 'BEGIN { exit !(d >= f) }'; then
      turn backward --speed "$back_speed"
    elif [ $direction = backward ] && awk -v d="$distance" -v n="$near_m" 'BEGIN { exit !(d <= n) }'; then
      turn forward --step-length "$step_m"
    fi
  fi
  sleep 1
done
wait $launch_pid
launch_status=$?
echo "soak: the launch ended (exit $launch_status) after $((SECONDS - start_s)) s wall; $turns turns"

python3 - "$out" "$launch_status" "$minutes" "${running_since:-0}" "$turns" <<'EOF'
import csv, json, os, re, sys
out, launch_status, minutes, running_since, turns = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
result = {"minutes": minutes, "launch_exit": launch_status, "turns": turns}
result["watchdog_timeout_s"] = float(os.environ["SOAK_WATCHDOG_S"]) if os.environ.get("SOAK_WATCHDOG_S") else "hal/hyq/safety.yaml"
try:
    verdict = json.load(open(f"{out}/scenario.json"))
except (OSError, ValueError) as error:
    verdict = None
    result["error"] = f"no scenario.json: {error}"
if verdict:
    s = verdict["summary"]
    result.update({"end": verdict["end"], "wall_time_s": verdict["wall_time_s"], "sim_time_s": s["sim_time_s"],
                   "ticks": s["ticks"], "deadline_misses": s["deadline_misses"],
                   "deadline_miss_percent": 100.0 * s["deadline_misses"] / max(1, s["latency_hal_state_to_wbc_command_us"]["samples"]),
                   "latency_hal_state_to_wbc_command_us": s["latency_hal_state_to_wbc_command_us"],
                   "steps": s["steps"], "fell": s["fell"], "final_planner_mode": s["final_planner_mode"],
                   "max_com_error_m": s["max_com_error_m"], "qp_failures": s["qp_failures"]})
bridge = open(f"{out}/bridge.log").read() if os.path.exists(f"{out}/bridge.log") else ""
m = re.search(r"stopping after (\d+) ticks \(([\d.]+) s simulated, ([\d.]+) s wall, ([\d.]+)x real time\): mode (\w+), "
              r"(\d+) watchdog trips, (\d+) rejected commands \(\d+ by the conversion\), (\d+) overruns", bridge)
if m:
    result["bridge"] = {"ticks": int(m[1]), "sim_s": float(m[2]), "wall_s": float(m[3]), "real_time_factor": float(m[4]),
                        "mode": m[5], "watchdog_trips": int(m[6]), "rejected_commands": int(m[7]), "overruns": int(m[8])}
rows = list(csv.DictReader(open(f"{out}/rss.csv")))
rss = {}
for column in (rows[0].keys() if rows else []):
    if column == "time_s":
        continue
    series = [(int(r["time_s"]), int(r[column])) for r in rows if r[column]]
    running = [v for t, v in series if t >= running_since] or [v for _, v in series]
    if running:
        name = column.replace("_rss_kB", "")
        rss[name] = {"start_kB": running[0], "end_kB": running[-1], "max_kB": max(running), "samples": len(running)}
result["rss"] = rss
result["rss_csv"] = f"{out}/rss.csv"
json.dump(result, open(f"{out}/soak.json", "w"), indent=1)

print(f"soak: figures ({out}/soak.json)")
if verdict:
    l = result["latency_hal_state_to_wbc_command_us"]
    print(f"  run ended: {result['end']} at sim {result['sim_time_s']:.1f} s after {result['wall_time_s']:.1f} s wall; "
          f"{result['steps']} steps, {turns} turns, fell: {result['fell']}, planner {result['final_planner_mode']}")
    print(f"  deadline misses at 1 kHz: {result['deadline_misses']} of {l['samples']} commands ({result['deadline_miss_percent']:.3f} %)")
    print(f"  hal/state -> wbc/command latency: p50 {l['median']:.0f} us, p99 {l['p99']:.0f} us, "
          f"p99.9 {l['p999']:.0f} us, max {l['max']:.0f} us")
if "bridge" in result:
    b = result["bridge"]
    print(f"  bridge: {b['overruns']} overruns in {b['ticks']} ticks, {b['watchdog_trips']} watchdog trips, mode {b['mode']}, "
          f"{b['real_time_factor']}x real time")
for name, r in rss.items():
    print(f"  RSS {name:9s} start {r['start_kB'] / 1024:7.1f} MB  end {r['end_kB'] / 1024:7.1f} MB  max {r['max_kB'] / 1024:7.1f} MB")
ok = verdict is not None and result.get("end") == "time_limit" and result.get("bridge", {}).get("watchdog_trips", 1) == 0
sys.exit(0 if ok and launch_status == 0 else 1)
EOF
