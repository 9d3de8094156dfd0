#!/usr/bin/env bash
# `make demo`: the main job of groove as it stands. Until the V-groove walk exists (Step 9), this
# runs (1) the two-process DDS exchange of the per-tick chain — a hal/state publisher in lockstep
# with a wbc/command answerer, 10,000 ticks each way — over shared memory and over UDP loopback,
# and (2) the simulated HyQ standing 10 s inside the 50° V-groove (μ_true 0.7) under the
# whole-body controller (μ 0.5), bridge and controller as separate processes in lockstep, with a
# constant stand reference, and says what each showed. Output goes to BUILD_DIR/demo/.
set -euo pipefail
build_dir=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
out="$root/$build_dir/demo"
mkdir -p "$out"

for profile in groove_shm groove_udp_loopback; do
  mkdir -p "$out/$profile"
  (cd "$out/$profile" && "$root/tests/multiprocess/exchange/run_exchange.sh" \
      "$root/$build_dir/bin/groove-exchange" "$root/deploy/config/exchange.yaml" "$profile" 42) > "$out/$profile/run.log" 2>&1 \
    || { cat "$out/$profile/run.log"; echo "demo: the exchange over $profile FAILED"; exit 1; }
  summary=$(grep -o 'exchange ok: 10000 hal/state sent.*' "$out/$profile/state.log")
  echo "demo: $profile: $summary"
done
echo "demo: two separate processes exchanged 10,000 lockstep ticks each way over each transport,"
echo "      every sample once, in order and bit-exact"

mkdir -p "$out/vgroove_stand"
(cd "$out/vgroove_stand" && "$root/tests/multiprocess/wbc/run_stand.sh" "$root/$build_dir/bin" "$root/$build_dir/tests" \
    "$root/deploy/config" terrain_vgroove50.yaml 42 --duration-s 10 --mu 0.5) > "$out/vgroove_stand/run.log" 2>&1 \
  || { cat "$out/vgroove_stand/run.log"; echo "demo: the V-groove stand FAILED"; exit 1; }
echo "demo: HyQ standing 10 s in the 50° V-groove (groove-bridge + groove-wbc, lockstep):"
echo "      $(grep -o '{.*}' "$out/vgroove_stand/check.log")"
echo "demo: logs in $out/"
