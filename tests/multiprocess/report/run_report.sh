#!/usr/bin/env bash
# groove-report on a real recording: groove-bridge (sim, lockstep, 50° V-groove) + groove-wbc
# (ground-truth state source) + stand-check (the Step 5 stand: reference, activation, verdict),
# recorded by groove-topic; then groove-report must judge the stand as stand-check did (no fall,
# every desired GRF inside the pyramids, no slip), write every plot and a self-contained page, and
# write the same summary.json again from the same file. Errors: a missing file, a recording
# without the needed topics, a Python without matplotlib.
# usage: run_report.sh BIN_DIR TESTS_DIR CONFIG_DIR STAND_SECONDS   (GROOVE_DOMAIN_ID set by CTest)
source "$(dirname "$0")/../topic/lib.sh"
bin=$1 tests=$2 config=$3 seconds=$4
terrain=terrain_vgroove50.yaml
rm -rf stand.mcap partial.mcap run1 run2 ./*.log

# The recorders first: the bridge waits for its controller, not for them.
start record.log $(realtime 20) "$bin/groove-topic" record -o stand.mcap \
  sim/ground_truth planner/reference wbc/grf wbc/command hal/state
recorder=$LAST_PID
start partial_record.log "$bin/groove-topic" record -o partial.mcap hal/state wbc/command
partial=$LAST_PID
wait_for record.log "recording 5 topic" 30
wait_for partial_record.log "recording 2 topic" 30

start bridge.log "$bin/groove-bridge" --driver sim --clock lockstep --config "$config/bridge.yaml" --set "sim.terrain=$terrain"
start wbc.log "$bin/groove-wbc" --config "$config/wbc.yaml" --state-source ground-truth
# Bridge and controller topics matched before the stand begins.
wait_for_count record.log ": matched a publisher" 4 30
"$tests/stand-check" --terrain "$config/$terrain" --duration-s "$seconds" --mu 0.5 > check.log 2>&1 ||
  { cat check.log; tail -5 bridge.log wbc.log; fail "stand-check failed"; }
tail -1 check.log
kill -INT "$recorder" "$partial"
finish "$recorder" "groove-topic record" record.log
finish "$partial" "groove-topic record (partial)" partial_record.log
cleanup  # bridge and controller: their work is done
pids=()

# The report, twice from the same file.
"$bin/groove-report" stand.mcap --out run1 > report1.log 2>&1 || { cat report1.log; fail "groove-report failed"; }
cat report1.log
"$bin/groove-report" stand.mcap --out run2 > report2.log 2>&1 ||
  { cat report2.log; fail "the second groove-report failed"; }
cmp run1/summary.json run2/summary.json || fail "two reports of one recording differ"

/usr/bin/python3 - "$seconds" run1/summary.json <<'EOF' || fail "summary.json does not hold the stand's figures"
import json, sys
seconds, path = float(sys.argv[1]), sys.argv[2]
s = json.load(open(path))
checks = [
    ("finite", s["finite"] is True),
    ("fell", s["fell"] is False),
    ("ticks", s["ticks"] >= 0.9 * seconds * 1000),
    ("grf_ticks", s["grf_ticks"] >= 0.8 * seconds * 1000),
    ("grf_inside_percent", s["grf_inside_percent"] == 100.0),
    ("min_friction_margin_N", s["min_friction_margin_N"] >= 0.0),
    ("qp_failures", s["qp_failures"] == 0),
    ("stance_phases", s["stance_phases"] == 4),
    ("max_stance_slip_m", s["max_stance_slip_m"] < 1e-3),
    ("max_com_error_m", s["max_com_error_m"] < 0.01),
    ("max_orientation_error_deg", s["max_orientation_error_deg"] < 1.0),
    ("feedback_ticks", s["feedback_ticks"] >= 0.8 * seconds * 1000),
    ("feedback_ratio", 0.0 <= s["feedback_ratio"] < 1.0),
    ("qp_solve_time_us", s["qp_solve_time_us"]["samples"] == s["grf_ticks"] and s["qp_solve_time_us"]["median"] > 0),
    ("latency", s["latency_hal_state_to_wbc_command_us"]["samples"] >= 0.8 * seconds * 1000
                and s["latency_hal_state_to_wbc_command_us"]["median"] > 0),
    ("has_estimator", s["has_estimator"] is False),
    # A stand on 50° walls of mu_true 0.7 under a controller of mu 0.5: every loaded contact judged.
    ("actual_grf_contacts", s["actual_grf_contacts"] >= 4 * 0.8 * (seconds - 1.0) * 1000),
    ("mu_controller_min", s["mu_controller_min"] == 0.5),
    ("mu_true_min", abs(s["mu_true_min"] - 0.7) < 1e-9),
    ("report.input", s["report"]["input"] == "stand.mcap"),
    ("report.messages", all(s["report"]["messages"][t] > 0 for t in
                            ("sim/ground_truth", "planner/reference", "wbc/grf", "wbc/command", "hal/state"))),
    ("report.invalid_samples", sum(s["report"]["invalid_samples"].values()) == 0),
]
failed = [name for name, ok in checks if not ok]
print("summary.json: " + ", ".join(f"{k} {s[k]}" for k in ("ticks", "fell", "grf_inside_percent", "min_friction_margin_N",
      "max_stance_slip_m", "max_com_error_m", "feedback_ratio")))
if failed:
    print("FAIL: " + ", ".join(failed))
    sys.exit(1)
EOF

for file in summary.json com.csv forces.csv qp.csv fig3_lf_contact_force.png fig4_force_distribution.png \
            com_tracking.png qp_solve_time.png report.html; do
  [ -s "run1/$file" ] || fail "run1/$file is missing or empty"
done
[ ! -e run1/estimator.png ] || fail "an estimator plot without estimator/state"
for png in run1/*.png; do
  [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "$png is not a PNG"
done
[ "$(grep -o 'data:image/png;base64,' run1/report.html | wc -l)" -eq 4 ] || fail "report.html does not embed the 4 plots"
if grep -Eq 'https?://' run1/report.html; then fail "report.html refers to an external URL"; fi

# Errors: exit code 1 and a message naming the problem.
if "$bin/groove-report" no-such.mcap > missing.log 2>&1; then fail "a missing file was accepted"; fi
grep -q "no-such.mcap: no such file" missing.log || { cat missing.log; fail "unclear error for a missing file"; }
if "$bin/groove-report" partial.mcap --out partial > partial.log 2>&1; then fail "a recording without ground truth was accepted"; fi
grep -q "lacks topic(s) the report needs: sim/ground_truth, planner/reference, wbc/grf " partial.log ||
  { cat partial.log; fail "the missing topics are not named"; }
# A Python without matplotlib (-S: no site packages) gets a clear message from the plots script.
if /usr/bin/python3 -S "$bin/groove-report-plots.py" run2 > nompl.log 2>&1; then fail "plots without matplotlib"; fi
grep -q "python3-matplotlib" nompl.log || { cat nompl.log; fail "unclear error without matplotlib"; }
"$bin/groove-report" --help | grep -q -- "--settle-s" || fail "--help does not list the options"
# The cone figures recomputed from the CSV files, in Python, agree with the evaluator's.
/usr/bin/python3 "$(dirname "$0")/cone_share_check.py" run1 || fail "the cone figures do not agree with the CSV"
echo "PASS: groove-report judged the ${seconds} s stand like stand-check, wrote its plots and page, twice identically"
