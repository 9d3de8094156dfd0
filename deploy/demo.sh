#!/usr/bin/env bash
# `make demo`: the V-groove walk. groove-launch runs deploy/launch/vgroove.yaml — recorder,
# estimator, planner, whole-body controller, scenario judge and the simulated HyQ, each its own
# process over Fast DDS on the localhost-only profile, in lockstep — prints the scenario's
# progress, and groove-report writes the summary, the plots and report.html. Everything goes to
# BUILD_DIR/demo/ (the previous demo's folder is replaced). Extra arguments go to groove-launch
# (e.g. --set sim.wall_angle_deg=55).
set -euo pipefail
build_dir=${1:-build}
shift || true
root=$(cd "$(dirname "$0")/.." && pwd)
out="$root/$build_dir/demo"
rm -rf "$out"
mkdir -p "$out"

echo "demo: HyQ crawls 2.5 m inside a V-groove of two 50° walls (μ_true 0.7, controller μ 0.5),"
echo "      wall normals estimated from the footholds, base state from the estimator;"
echo "      six processes in lockstep (logs in $out/)"
status=0
"$root/$build_dir/bin/groove-launch" "$root/deploy/launch/vgroove.yaml" --domain "${GROOVE_DEMO_DOMAIN:-42}" \
    --out "$out" "$@" > "$out/launch.log" 2>&1 &
launch_pid=$!
trap 'kill -INT $launch_pid 2>/dev/null; wait $launch_pid' INT TERM
# Follow the run: the scenario's progress and verdict, and any error of any process.
tail -n +1 -f "$out/launch.log" --pid=$launch_pid 2>/dev/null |
  grep --line-buffered -E '\[scenario\] [0-9T:.Z-]+ groove-scenario (INFO|ERROR) +(progress|run ended|verdict|limit violated|estimator:)|ERROR|required process' |
  sed -u -E 's/^\[scenario\] [0-9T:.Z-]+ groove-scenario (INFO|ERROR) +/demo: /' || true
wait $launch_pid || status=$?
if [ $status -ne 0 ]; then
  tail -n 30 "$out/launch.log"
  echo "demo: the launch FAILED (exit $status); logs in $out/"
  exit $status
fi

python3 - "$out" <<'EOF'
import json, sys
out = sys.argv[1]
verdict = json.load(open(f"{out}/scenario.json"))
s = json.load(open(f"{out}/summary.json"))
verdict_settle = s['report']['settle_s']
print(f"demo: summary ({out}/summary.json)")
print(f"  walked {s['distance_m']:.3f} m in {s['crawl_time_s']:.1f} s of crawl ({s['average_speed_m_s']:.4f} m/s), "
      f"{s['steps']} steps; sim {s['sim_time_s']:.1f} s, wall {verdict['wall_time_s']:.1f} s; fell: {s['fell']}")
print(f"  stance-foot slip: max {s['max_stance_slip_m'] * 1e3:.2f} mm per stance phase after {verdict_settle} s "
      f"({s['stance_phases']} phases); from the first touch-down {s['max_stance_slip_from_touchdown_m'] * 1e3:.2f} mm; "
      f"start-up slide {s['settle_slip_m'] * 1e3:.2f} mm ({s['settle_slip_foot']}); "
      f"longest stance drift path {s['max_stance_drift_path_m'] * 1e3:.2f} mm ({s['max_drift_foot']})")
print(f"  actual stance forces (ground truth, true normals): {s['actual_grf_in_controller_cone_percent']:.2f} % inside the "
      f"controller's cone (mu {s['mu_controller_min']:g}), {s['actual_grf_in_true_cone_percent']:.2f} % inside the true cone "
      f"(mu {s['mu_true_min']:g}); largest |f_t|/f_n {s['max_actual_friction_ratio']:.3f} "
      f"({s['max_actual_friction_ratio_foot']} at {s['max_actual_friction_ratio_at_s']:.1f} s)")
print(f"  desired forces in the same cones: {s['desired_grf_in_controller_cone_percent']:.2f} % / "
      f"{s['desired_grf_in_true_cone_percent']:.2f} %, largest |f_t|/f_n {s['max_desired_friction_ratio']:.3f}; "
      f"inside the controller's own pyramids {s['grf_inside_percent']:.2f} % of {s['grf_ticks']} ticks (by construction)")
rms = ", ".join(f"{leg} {max(v):.1f}" for leg, v in s['force_error_rms_N'].items())
print(f"  force tracking (Fig. 3), largest axis RMS of actual - desired per foot [N]: {rms}")
print(f"  CoM tracking: max {s['max_com_error_m'] * 1e3:.1f} mm, RMS {s['rms_com_error_m'] * 1e3:.2f} mm; "
      f"orientation: max {s['max_orientation_error_deg']:.2f} deg")
if s['has_estimator']:
    print(f"  estimator vs ground truth: velocity RMSE {s['velocity_rmse_m_s']:.4f} m/s, height {s['max_height_error_m'] * 1e3:.1f} mm, "
          f"roll/pitch {s['max_roll_pitch_error_deg']:.3f} deg, drift {s['horizontal_drift_m'] * 1e3:.1f} mm ({s['horizontal_drift_percent']:.2f} %)")
legs = ", ".join(f"{leg} {100 * v:.1f} %" for leg, v in s['feedback_ratio_per_leg'].items())
print(f"  feedback ratio {100 * s['feedback_ratio']:.1f} % (joint PD {100 * s['joint_feedback_ratio']:.1f} %, swing-leg "
      f"impedance {100 * s['swing_feedback_ratio']:.1f} %; per leg {legs}; the paper: < 18 % on the real robot)")
q, l = s['qp_solve_time_us'], s['latency_hal_state_to_wbc_command_us']
print(f"  QP solve median {q['median']:.1f} us, p99 {q['p99']:.1f} us; hal/state -> wbc/command median {l['median']:.0f} us, p99 {l['p99']:.0f} us")
print(f"  verdict: {'every limit holds' if verdict['passed'] else 'FAILED: ' + '; '.join(verdict['violations'])} (run ended: {verdict['end']})")
for warning in verdict.get('warnings', []):
    print(f"  warning (a failing limit from Step 14 on): {warning}")
print(f"demo: plots and report: {out}/report.html")
EOF
