#!/usr/bin/python3
"""Recomputes the cone figures of summary.json from groove-report's CSV files, independently of the
evaluator's C++: from the raw actual force and true normal columns of forces.csv and the planner mode
of com.csv. Exit 1 (with both values) when they disagree.

usage: cone_share_check.py REPORT_DIR [--loaded-force-N 20]
"""
import argparse
import csv
import json
import math
import os
import sys

LEGS = ("LF", "RF", "LH", "RH")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("dir")
    parser.add_argument("--loaded-force-N", type=float, default=20.0)
    args = parser.parse_args()
    summary = json.load(open(os.path.join(args.dir, "summary.json")))
    settle_s = summary["report"]["settle_s"]
    with open(os.path.join(args.dir, "com.csv")) as f:
        mode = {row["tick"]: row["planner_mode"] for row in csv.DictReader(f)}
    # The CSV holds 9 significant digits, so a contact within EDGE of a cone's edge (a sliding foot
    # sits exactly on the true cone) may round either way: each share is bounded by the count that
    # leaves those contacts out and the count that takes them in.
    edge = 1e-6
    # summary.json prints the shares with 4 decimals and the ratio with 7 (run_evaluator.cpp):
    # its value may stand that far from the exact one.
    kPercentPrinted = 0.5e-4
    contacts = 0
    inside = {"controller": [0, 0], "true": [0, 0]}  # [strict, loose]
    largest = 0.0
    with open(os.path.join(args.dir, "forces.csv")) as f:
        for row in csv.DictReader(f):
            if float(row["t_s"]) < settle_s or mode.get(row["tick"], "idle") in ("idle", "none"):
                continue
            for leg in LEGS:
                if row[f"{leg}_contact"] != "1":
                    continue
                force = [float(row[f"{leg}_act_{a}_N"]) for a in "xyz"]
                normal = [float(row[f"{leg}_n_{a}"]) for a in "xyz"]
                f_n = sum(fi * ni for fi, ni in zip(force, normal))
                if not f_n > args.loaded_force_N:
                    continue
                ratio = math.sqrt(sum((fi - f_n * ni) ** 2 for fi, ni in zip(force, normal))) / f_n
                contacts += 1
                for cone in inside:
                    mu = float(row[f"{leg}_mu_{cone}"])
                    inside[cone][0] += ratio <= mu - edge
                    inside[cone][1] += ratio <= mu + edge
                largest = max(largest, ratio)
    if contacts == 0:
        sys.exit("cone_share_check: no loaded contact in the CSV files")
    failed = []

    def check(key, ok, text):
        print(f"cone_share_check: {key}: {text}")
        if not ok:
            failed.append(key)

    check("actual_grf_contacts", contacts == summary["actual_grf_contacts"],
          f"CSV {contacts}, summary.json {summary['actual_grf_contacts']}")
    for cone in inside:
        key = f"actual_grf_in_{cone}_cone_percent"
        low, high = (100.0 * n / contacts for n in inside[cone])
        check(key, low - kPercentPrinted <= summary[key] <= high + kPercentPrinted,
              f"CSV {low:.4f} .. {high:.4f} ({inside[cone][1] - inside[cone][0]} contacts within {edge:g} of the edge), "
              f"summary.json {summary[key]:.4f}")
    check("max_actual_friction_ratio", abs(largest - summary["max_actual_friction_ratio"]) <= edge + 0.5e-7,
          f"CSV {largest:.6f}, summary.json {summary['max_actual_friction_ratio']:.6f}")
    if failed:
        sys.exit("cone_share_check: FAIL: " + ", ".join(failed))
    print("cone_share_check: the CSV recomputation agrees with summary.json")

if __name__ == "__main__":
    main()
