#!/usr/bin/env python3
"""Asserts a scenario run's outcome from the files groove-launch left in its output folder.

usage: check_summary.py RUN_DIR [--min KEY=VALUE ...] [--max KEY=VALUE ...] [--equal KEY=VALUE ...]
                        [--log FILE=TEXT ...] [--files NAME ...]

KEY is a top-level figure of RUN_DIR/summary.json (groove-report; the definitions are in
components/evaluation/include/groove/evaluation/run_evaluator.hpp). --log FILE=TEXT: RUN_DIR/FILE
(a process's log) contains TEXT. Every figure is printed with its
bound; the exit status is 1 if any bound is violated or a file is missing, 2 on bad usage.
"""
import argparse
import json
import os
import sys


def bound(text):
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"'{text}' is not KEY=VALUE")
    return key, value


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run_dir")
    parser.add_argument("--min", type=bound, action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--max", type=bound, action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--equal", type=bound, action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--log", type=bound, action="append", default=[], metavar="FILE=TEXT")
    parser.add_argument("--files", nargs="*", default=[], metavar="NAME")
    args = parser.parse_args()

    path = os.path.join(args.run_dir, "summary.json")
    try:
        with open(path) as f:
            summary = json.load(f)
    except (OSError, ValueError) as error:
        print(f"FAIL: {path}: {error}")
        return 1

    failures = 0

    def check(key, ok, text):
        nonlocal failures
        print(f"{'ok  ' if ok else 'FAIL'} {key} = {summary.get(key)} ({text})")
        failures += 0 if ok else 1

    for kind, bounds in (("min", args.min), ("max", args.max), ("equal", args.equal)):
        for key, value in bounds:
            if key not in summary:
                check(key, False, f"not in {path}")
                continue
            actual = summary[key]
            if kind == "equal":
                expected = json.loads(value) if value in ("true", "false") or value[:1].isdigit() else value
                check(key, actual == expected, f"must be {value}")
            elif kind == "min":
                check(key, actual >= float(value), f">= {value}")
            else:
                check(key, actual <= float(value), f"<= {value}")
    for name, text in args.log:
        try:
            with open(os.path.join(args.run_dir, name)) as f:
                found = text in f.read()
        except OSError:
            found = False
        print(f"{'ok  ' if found else 'FAIL'} {name} contains '{text}'")
        failures += 0 if found else 1
    for name in args.files:
        present = os.path.isfile(os.path.join(args.run_dir, name))
        print(f"{'ok  ' if present else 'FAIL'} file {name}")
        failures += 0 if present else 1
    print(f"{'PASS' if failures == 0 else 'FAIL'}: {failures} of the checks failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
