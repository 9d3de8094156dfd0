#!/usr/bin/python3
"""Checks a groove-sweep output folder: envelope.json parses and lists the expected cells with
the expected outcomes (and reasons), envelope.csv has a row per cell, the heat maps and
envelope.html exist (the maps inline in the page).

usage: check_envelope.py DIR --cells N [--outcome CELL=OUTCOME[|OUTCOME...]] [--reason CELL=TEXT]
                         [--not-run N] [--maps NAME ...]
"""
import argparse
import csv
import json
import os
import sys


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("dir")
    parser.add_argument("--cells", type=int, required=True, help="finished cells expected")
    parser.add_argument("--not-run", type=int, default=0)
    parser.add_argument("--outcome", action="append", default=[])
    parser.add_argument("--reason", action="append", default=[])
    parser.add_argument("--maps", nargs="*", default=[])
    args = parser.parse_args()
    failures = []
    with open(os.path.join(args.dir, "envelope.json"), encoding="utf-8") as f:
        envelope = json.load(f)
    cells = {c["cell"]: c for c in envelope["cells"]}
    if len(cells) != args.cells:
        failures.append(f"envelope.json has {len(cells)} finished cells, expected {args.cells}")
    if len(envelope["not_run"]) != args.not_run:
        failures.append(f"envelope.json has {len(envelope['not_run'])} cells not run, expected {args.not_run}")
    for item in args.outcome:
        cell, expected = item.split("=", 1)
        got = cells.get(cell, {}).get("outcome")
        if got not in expected.split("|"):
            failures.append(f"{cell}: outcome {got}, expected {expected} ({cells.get(cell, {}).get('reason')})")
    for item in args.reason:
        cell, text = item.split("=", 1)
        got = cells.get(cell, {}).get("reason", "")
        if text not in got:
            failures.append(f"{cell}: reason '{got}' does not contain '{text}'")
    for c in envelope["cells"]:
        for key in ("distance_m", "worst_slip_m", "wall_time_s", "figures", "domain", "set"):
            if key not in c:
                failures.append(f"{c['cell']}: no '{key}'")
    with open(os.path.join(args.dir, "envelope.csv"), newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    if sorted(r["cell"] for r in rows) != sorted(cells):
        failures.append(f"envelope.csv cells {[r['cell'] for r in rows]} != envelope.json's {sorted(cells)}")
    for r in rows:
        if r["outcome"] != cells.get(r["cell"], {}).get("outcome"):
            failures.append(f"envelope.csv {r['cell']}: outcome {r['outcome']} differs from envelope.json")
    for name in args.maps:
        path = os.path.join(args.dir, name)
        with open(path, "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                failures.append(f"{name} is not a PNG")
    with open(os.path.join(args.dir, "envelope.html"), encoding="utf-8") as f:
        page = f.read()
    if page.count("data:image/png;base64,") != len(args.maps):
        failures.append(f"envelope.html has {page.count('data:image/png;base64,')} inline images, expected {len(args.maps)}")
    if "http://" in page or "https://" in page:
        failures.append("envelope.html refers to the network")
    for cell in cells:
        if cell not in page:
            failures.append(f"envelope.html has no row for {cell}")
    with open(os.path.join(args.dir, "envelope.md"), encoding="utf-8") as f:
        table = f.read()
    for cell in cells:
        if f"| {cell} |" not in table:
            failures.append(f"envelope.md has no row for {cell}")
    for failure in failures:
        print("FAIL:", failure)
    if failures:
        sys.exit(1)
    print(f"envelope ok: {args.dir}: " + ", ".join(f"{c} {cells[c]['outcome']}" for c in sorted(cells)))


if __name__ == "__main__":
    main()
