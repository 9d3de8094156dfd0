#!/usr/bin/python3
"""groove-report-plots: the plots and report.html of a groove run report.

Reads the CSV files and summary.json that groove-report wrote into DIR (apps/groove-report/
time_series.hpp documents the columns) and writes into DIR:

  fig3_lf_contact_force.png   Focchi et al. Fig. 3: desired (wbc/grf) vs actual (sim/ground_truth)
                              contact force of the left front foot, x/y/z over time
  fig4_force_distribution.png Fig. 4: per foot, the normal force against the norm of the
                              tangential force (along the planner's terrain normal), with the
                              friction-cone lines of the controller's mu and the true mu
  com_tracking.png            CoM reference vs actual, x/y/z over time
  qp_solve_time.png           histogram of the QP solve times of the judged ticks
  estimator.png               estimated vs true base position and velocity (estimator.csv only)
  report.html                 the summary and every plot, self-contained (images inline)

Runs with Debian's python3 and python3-matplotlib (deploy/install-deps.sh installs it).
"""

import argparse
import base64
import csv
import html
import json
import os
import sys

LEGS = ("LF", "RF", "LH", "RH")
QP_NOT_SOLVED = 4  # the IDL's QP_STATUS_NOT_SOLVED
ESTIMATOR_NOT_CONVERGED = 0  # the IDL's EstimatorStatus value
DESIRED = "tab:red"   # the paper's colours: red desired, blue actual
ACTUAL = "tab:blue"


def load(path):
    """Columns of a CSV file by name: numpy float arrays, or string arrays for text columns."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        columns = [[] for _ in header]
        for row in reader:
            for column, value in zip(columns, row):
                column.append(value)
    table = {}
    for name, values in zip(header, columns):
        try:
            table[name] = np.array([float(v) for v in values])
        except ValueError:
            table[name] = np.array(values)
    return table


def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return name


def fig3_lf_force(forces, out_dir):
    t = forces["t_s"]
    solved = forces["qp_status"] != QP_NOT_SOLVED
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(9, 7), constrained_layout=True)
    for ax, axis in zip(axes, "xyz"):
        desired = np.where(solved, forces[f"LF_des_{axis}_N"], np.nan)
        ax.plot(t, desired, color=DESIRED, linewidth=1.2, label="desired (wbc/grf)")
        ax.plot(t, forces[f"LF_act_{axis}_N"], color=ACTUAL, linewidth=0.9, label="actual (sim/ground_truth)")
        ax.set_ylabel(f"$f_{axis}$ [N]")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize=9)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("Fig. 3: contact force of the left front (LF) foot, world frame")
    return save(fig, out_dir, "fig3_lf_contact_force.png")


def run_mu(values):
    """The μ a column of forces.csv gives over the rows where it is known (NaN: none known)."""
    known = values[np.isfinite(values)]
    return float(np.median(known)) if known.size else float("nan")


def fig4_force_distribution(forces, settle_s, out_dir):
    judged = (forces["t_s"] >= settle_s) & (forces["qp_status"] != QP_NOT_SOLVED)
    fig, axes = plt.subplots(2, 2, figsize=(10, 8.5), constrained_layout=True)
    for ax, leg in zip(axes.flat, LEGS):  # LF RF in front, LH RH behind, as seen from above
        stance = judged & (forces[f"{leg}_stance"] == 1)
        actual = stance & (forces[f"{leg}_contact"] == 1)
        des_t, des_n = forces[f"{leg}_des_tangential_N"][stance], forces[f"{leg}_des_normal_N"][stance]
        act_t, act_n = forces[f"{leg}_act_tangential_N"][actual], forces[f"{leg}_act_normal_N"][actual]
        top = max([1.0] + [float(np.nanmax(v)) for v in (des_n, act_n) if v.size and np.isfinite(v).any()]) * 1.15
        # The run's own μ of this foot: the planner's (what the controller respects) and the
        # surface's, from the recording.
        mu_controller = run_mu(forces[f"{leg}_mu_controller"][stance])
        mu_true = run_mu(forces[f"{leg}_mu_true"][actual])
        ax.scatter(des_t, des_n, s=6, color="black", alpha=0.5, linewidths=0, label="desired (wbc/grf)")
        ax.scatter(act_t, act_n, s=6, color=ACTUAL, alpha=0.5, linewidths=0, label="actual (sim/ground_truth)")
        normal = np.array([0.0, top])
        ax.plot(mu_controller * normal, normal, color="tab:red", linewidth=1.5,
                label=f"friction cone, controller $\\mu$ = {mu_controller:g}")
        ax.plot(mu_true * normal, normal, color="tab:green", linewidth=1.5,
                label=f"friction cone, true $\\mu$ = {mu_true:g}")
        ax.set_xlim(0.0, np.nanmax([mu_controller, mu_true, 0.5]) * top * 1.2)
        ax.set_ylim(0.0, top)
        ax.set_title(f"{leg} foot ({actual.sum()} stance ticks)")
        ax.set_xlabel(r"tangential force $\|f_t\|$ [N]")
        ax.set_ylabel(r"normal force $f_n$ [N]")
        ax.grid(True, alpha=0.3)
    axes[0, 0].legend(loc="lower right", fontsize=8, markerscale=3)
    fig.suptitle(f"Fig. 4: contact forces along the true terrain normal vs their tangential norm (t ≥ {settle_s:g} s)")
    return save(fig, out_dir, "fig4_force_distribution.png")


def com_tracking(com, out_dir):
    t = com["t_s"]
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(9, 7), constrained_layout=True)
    for ax, axis in zip(axes, "xyz"):
        ax.plot(t, com[f"ref_{axis}_m"], color=DESIRED, linestyle="--", linewidth=1.2, label="reference (planner/reference)")
        ax.plot(t, com[f"com_{axis}_m"], color=ACTUAL, linewidth=0.9, label="actual (sim/ground_truth)")
        ax.set_ylabel(f"CoM {axis} [m]")
        ax.ticklabel_format(axis="y", useOffset=False)
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize=9)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("CoM tracking, world frame")
    return save(fig, out_dir, "com_tracking.png")


def qp_solve_time(qp, summary, settle_s, out_dir):
    judged = (qp["t_s"] >= settle_s) & (qp["qp_status"] != QP_NOT_SOLVED)
    times = qp["solve_time_us"][judged]
    stats = summary["qp_solve_time_us"]
    fig, ax = plt.subplots(figsize=(9, 5), constrained_layout=True)
    # The range shows the bulk; the few ticks a busy machine delays are counted in the legend.
    limit = max(2.5 * stats["p99"], 1e-3)
    beyond = int((times > limit).sum())
    if times.size:
        ax.hist(np.minimum(times, limit), bins=80, range=(0.0, limit), color=ACTUAL, alpha=0.8,
                label=f"{beyond} ticks above {limit:.1f} µs (max {stats['max']:.1f} µs) in the last bin")
    ax.axvline(stats["median"], color="black", linestyle="--", label=f"median {stats['median']:.1f} µs")
    ax.axvline(stats["p99"], color="tab:red", linestyle="--", label=f"99th percentile {stats['p99']:.1f} µs")
    ax.set_xlabel("QP solve time [µs]")
    ax.set_ylabel("ticks")
    ax.set_title(f"GRF QP solve time, {times.size} solved ticks from t = {settle_s:g} s (wall clock: varies between runs)")
    ax.legend(loc="best")
    ax.grid(True, alpha=0.3)
    return save(fig, out_dir, "qp_solve_time.png")


def estimator(est, out_dir):
    t = est["t_s"]
    converged = est["status"] != ESTIMATOR_NOT_CONVERGED
    fig, axes = plt.subplots(3, 2, sharex=True, figsize=(11, 7.5), constrained_layout=True)
    for row, axis in enumerate("xyz"):
        for col, (quantity, est_key, true_key, unit) in enumerate(
                (("position", f"est_{axis}_m", f"true_{axis}_m", "m"),
                 ("velocity", f"est_v{axis}_m_s", f"true_v{axis}_m_s", "m/s"))):
            ax = axes[row, col]
            ax.plot(t, est[true_key], color=ACTUAL, linewidth=1.0, label="true (sim/ground_truth)")
            ax.plot(t, np.where(converged, est[est_key], np.nan), color="tab:orange", linewidth=0.9, linestyle="--", label="estimated (estimator/state)")
            ax.set_ylabel(f"base {quantity} {axis} [{unit}]")
            ax.ticklabel_format(axis="y", useOffset=False)
            ax.grid(True, alpha=0.3)
    axes[0, 0].legend(loc="best", fontsize=8)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    fig.suptitle("State estimator against ground truth, world frame")
    return save(fig, out_dir, "estimator.png")


def text(value):
    """A summary value as summary.json prints it (numbers keep groove-report's formatting)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, dict):
        return ", ".join(f"{k} {text(v)}" for k, v in value.items())
    return str(value)


def summary_rows(summary_path):
    """(key, text) per figure; the "report" object's keys as report.<key>."""
    with open(summary_path, encoding="utf-8") as f:
        summary = json.load(f, parse_float=str, parse_int=str)
    rows = []
    for key, value in summary.items():
        if key == "report":
            rows.extend((f"report.{k}", text(v)) for k, v in value.items())
        else:
            rows.append((key, text(value)))
    return rows


CAPTIONS = {
    "fig3_lf_contact_force.png": "Fig. 3 — Cartesian components of the contact force of the left front foot: "
                                 "desired by the GRF optimisation (red) and actual, from the simulator (blue).",
    "fig4_force_distribution.png": "Fig. 4 — Distribution of the contact forces at the four feet: the force along the "
                                   "true normal of the surface each foot presses on against the norm of its tangential "
                                   "part, desired (black) and actual (blue). Red: the friction cone of the μ the "
                                   "controller respected in this run (planner/reference); green: the surface's true μ "
                                   "(sim/ground_truth). The controller's square pyramid touches the red cone at its "
                                   "faces and reaches √2 μ at its corners.",
    "com_tracking.png": "CoM reference of the planner (red, dashed) and actual CoM (blue).",
    "qp_solve_time.png": "Wall-clock solve time of the GRF QP per control tick.",
    "estimator.png": "Base position and linear velocity: state estimator (orange, dashed, once converged) against "
                     "ground truth (blue).",
}


def honest_figures(summary):
    """The paper's claims measured against ground truth, first on the page (definitions in run_evaluator.hpp)."""
    s = summary
    if "actual_grf_in_controller_cone_percent" not in s:
        return []
    rows = [
        ("actual stance forces inside the controller's cone (μ {:.2f})".format(s["mu_controller_min"]),
         "{:.2f} % of {} loaded contacts".format(s["actual_grf_in_controller_cone_percent"], s["actual_grf_contacts"])),
        ("actual stance forces inside the true cone (μ {:.2f})".format(s["mu_true_min"]),
         "{:.2f} %".format(s["actual_grf_in_true_cone_percent"])),
        ("largest actual |f_t|/f_n", "{:.3f} ({} at {:.2f} s)".format(
            s["max_actual_friction_ratio"], s["max_actual_friction_ratio_foot"], s["max_actual_friction_ratio_at_s"])),
        ("desired forces inside the controller's / true cone", "{:.2f} % / {:.2f} %, largest |f_t|/f_n {:.3f}".format(
            s["desired_grf_in_controller_cone_percent"], s["desired_grf_in_true_cone_percent"],
            s["max_desired_friction_ratio"])),
        ("stance slip from the first touch-down (net, per phase)", "{:.2f} mm".format(
            1e3 * s["max_stance_slip_from_touchdown_m"])),
        ("start-up slide (until settle_s)", "{:.2f} mm ({})".format(1e3 * s["settle_slip_m"], s["settle_slip_foot"])),
        ("longest contact-point path in stance", "{:.2f} mm ({})".format(
            1e3 * s["max_stance_drift_path_m"], s["max_drift_foot"])),
        ("feedback ratio (joint PD + swing impedance)", "{:.1f} % (joint PD {:.1f} %, swing {:.1f} %; the paper: < 18 %)".format(
            100 * s["feedback_ratio"], 100 * s["joint_feedback_ratio"], 100 * s["swing_feedback_ratio"])),
    ]
    parts = ["<h2>Honest figures (against the simulator's ground truth)</h2>", "<table>"]
    parts += [f"<tr><td>{html.escape(k)}</td><td>{html.escape(v)}</td></tr>" for k, v in rows]
    return parts + ["</table>"]


def write_html(summary, summary_path, images, out_dir):
    report = summary.get("report", {})
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        f"<title>groove run report: {html.escape(str(report.get('input', '')))}</title>",
        "<style>body{font-family:sans-serif;max-width:1100px;margin:1em auto;color:#222}"
        "table{border-collapse:collapse;font-size:14px}td{border:1px solid #ccc;padding:2px 8px}"
        "td:first-child{font-family:monospace}figure{margin:1.5em 0}img{max-width:100%}"
        "figcaption{font-size:14px;color:#444}</style>",
        "</head><body>",
        f"<h1>groove run report: {html.escape(str(report.get('input', '')))}</h1>",
        "<p>Figures are defined in components/evaluation/include/groove/evaluation/run_evaluator.hpp; "
        "the plotted series are the CSV files beside this page.</p>",
        *honest_figures(summary),
        "<h2>Summary</h2>",
        "<table>",
    ]
    for key, value in summary_rows(summary_path):
        parts.append(f"<tr><td>{html.escape(key)}</td><td>{html.escape(str(value))}</td></tr>")
    parts.append("</table>")
    parts.append("<h2>Plots</h2>")
    for name in images:
        with open(os.path.join(out_dir, name), "rb") as f:
            data = base64.b64encode(f.read()).decode("ascii")
        parts.append(f'<figure><img alt="{html.escape(name)}" src="data:image/png;base64,{data}">'
                     f"<figcaption>{html.escape(CAPTIONS[name])}</figcaption></figure>")
    parts.append("</body></html>")
    with open(os.path.join(out_dir, "report.html"), "w", encoding="utf-8") as f:
        f.write("\n".join(parts) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("dir", help="folder with groove-report's CSV files; the plots and report.html go here too")
    parser.add_argument("--summary", help="summary.json (default: DIR/summary.json)")
    args = parser.parse_args()

    global np, plt
    try:
        import matplotlib
        import numpy as np
    except ImportError as error:
        sys.exit(f"groove-report-plots: {error.name} is not available to {sys.executable}: install Debian's "
                 "python3-matplotlib (apt-get install python3-matplotlib; deploy/install-deps.sh installs it)")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    summary_path = args.summary or os.path.join(args.dir, "summary.json")
    with open(summary_path, encoding="utf-8") as f:
        summary = json.load(f)
    settle_s = summary.get("report", {}).get("settle_s", 0.0)
    forces = load(os.path.join(args.dir, "forces.csv"))
    images = [
        fig3_lf_force(forces, args.dir),
        fig4_force_distribution(forces, settle_s, args.dir),
        com_tracking(load(os.path.join(args.dir, "com.csv")), args.dir),
        qp_solve_time(load(os.path.join(args.dir, "qp.csv")), summary, settle_s, args.dir),
    ]
    estimator_csv = os.path.join(args.dir, "estimator.csv")
    if os.path.exists(estimator_csv):
        images.append(estimator(load(estimator_csv), args.dir))
    elif os.path.exists(os.path.join(args.dir, "estimator.png")):
        os.remove(os.path.join(args.dir, "estimator.png"))  # an older run's
    write_html(summary, summary_path, images, args.dir)
    print(f"groove-report-plots: wrote {', '.join(images)} and report.html in {args.dir}")


if __name__ == "__main__":
    main()
