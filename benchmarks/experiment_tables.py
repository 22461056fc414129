#!/usr/bin/python3
"""Prints the tables of docs/results.md (Markdown) from an intervote experiment database.

    experiment_tables.py FILE.sqlite [--experiment ID | --world NAME]

1. per method and change rate: runs, success %, mean steps to the target (successful runs),
   locked steps % of a run's steps (all, no action, blocked: means over runs), decision time
   (mean over runs of each run's mean and of each run's median, microseconds);
2. per method over all rates (every run weighted alike), with the mean agenda size;
3. when a method X and its exact-X are both present: the box and the exact restriction side by
   side, over all rates.
Standard library only. Exit status 0, or 2 for an unusable database.
"""

import argparse
import math
import os
import sqlite3
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_experiment import world_of  # noqa: E402  (after the path above)

PAPER_ORDER = ["no-indiff-1", "no-indiff-2", "product", "median-before", "median-after",
               "one-of-result"]


def order(methods):
    def key(m):
        base = m[len("exact-"):] if m.startswith("exact-") else m
        rank = PAPER_ORDER.index(base) if base in PAPER_ORDER else len(PAPER_ORDER)
        return (m.startswith("exact-"), rank, m)
    return sorted(methods, key=key)


def mean(values):
    return sum(values) / len(values) if values else float("nan")


def fmt(v, digits=1):
    return "–" if math.isnan(v) else f"{v:.{digits}f}"


class Stats:
    def __init__(self, runs):
        # runs: (success, steps, no_action, blocked, us_mean, us_median, agenda_mean)
        self.n = len(runs)
        self.success = 100.0 * sum(1 for r in runs if r[0]) / self.n
        self.steps = mean([r[1] for r in runs if r[0]])
        self.steps_all = mean([r[1] for r in runs])
        self.locked = mean([100.0 * (r[2] + r[3]) / r[1] for r in runs])
        self.no_action = mean([100.0 * r[2] / r[1] for r in runs])
        self.blocked = mean([100.0 * r[3] / r[1] for r in runs])
        self.us_mean = mean([r[4] for r in runs])
        self.us_median = mean([r[5] for r in runs])
        self.agenda = mean([r[6] for r in runs])


def load(path, wanted, world=None):
    if not os.path.exists(path):
        raise SystemExit(f"tables: {path}: no such file")
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    rows = db.execute("SELECT id, parameters FROM experiments ORDER BY id").fetchall()
    ids = [row[0] for row in rows]
    if not ids:
        raise SystemExit(f"tables: {path}: no experiment recorded")
    if world is not None:
        named = [i for i, parameters in rows if world_of(parameters) == world]
        if not named:
            raise SystemExit(f"tables: {path}: no world '{world}'")
        wanted = named[-1]
    experiment = wanted if wanted is not None else ids[-1]
    if experiment not in ids:
        raise SystemExit(f"tables: {path}: no experiment {experiment} (there are {ids})")
    if wanted is None and len(ids) > 1:
        print(f"tables: {path} holds experiments {ids}; using the last, {experiment}",
              file=sys.stderr)
    groups = {}
    for method, rate, *rest in db.execute(
            "SELECT method, rate, success, steps, locked_no_action, locked_blocked, "
            "decision_us_mean, decision_us_median, agenda_mean FROM runs WHERE experiment = ? "
            "AND steps > 0", (experiment,)):
        groups.setdefault(method, {}).setdefault(rate, []).append(
            (bool(rest[0]), *rest[1:]))
    if not groups:
        raise SystemExit(f"tables: {path}: experiment {experiment} has no runs")
    return experiment, groups


def rate_text(r):
    return f"{r:g}"


def main(argv):
    parser = argparse.ArgumentParser(prog="experiment_tables.py", description=__doc__.splitlines()[0])
    parser.add_argument("database", metavar="FILE.sqlite")
    which = parser.add_mutually_exclusive_group()
    which.add_argument("--experiment", type=int, metavar="ID")
    which.add_argument("--world", metavar="NAME", help="the experiment of this world of a sweep")
    args = parser.parse_args(argv)
    experiment, groups = load(args.database, args.experiment, args.world)
    methods = order(groups)

    print(f"Experiment {experiment} of `{args.database}`.\n")
    print("| method | rate % | runs | success % | steps | locked % | no action % | blocked % "
          "| decision µs (mean) | decision µs (median) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for m in methods:
        for r in sorted(groups[m]):
            s = Stats(groups[m][r])
            print(f"| `{m}` | {rate_text(r)} | {s.n} | {fmt(s.success)} | {fmt(s.steps)} | "
                  f"{fmt(s.locked)} | {fmt(s.no_action)} | {fmt(s.blocked)} | "
                  f"{fmt(s.us_mean)} | {fmt(s.us_median)} |")

    print("\nOver all rates:\n")
    print("| method | runs | success % | steps | locked % | no action % | blocked % "
          "| decision µs (mean) | decision µs (median) | agenda |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    overall = {}
    for m in methods:
        s = overall[m] = Stats([run for runs in groups[m].values() for run in runs])
        print(f"| `{m}` | {s.n} | {fmt(s.success)} | {fmt(s.steps)} | {fmt(s.locked)} | "
              f"{fmt(s.no_action)} | {fmt(s.blocked)} | {fmt(s.us_mean)} | "
              f"{fmt(s.us_median)} | {fmt(s.agenda)} |")

    pairs = [m for m in methods if not m.startswith("exact-") and "exact-" + m in groups]
    if pairs:
        print("\nBox against exact restriction, over all rates:\n")
        print("| method | runs box / exact | success % | steps | locked % | no action % "
              "| blocked % | decision µs (median) |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|")
        for m in pairs:
            b, e = overall[m], overall["exact-" + m]
            def both(x, y, digits=1):
                return f"{fmt(x, digits)} → {fmt(y, digits)}"
            print(f"| `{m}` | {b.n} / {e.n} | {both(b.success, e.success)} | "
                  f"{both(b.steps, e.steps)} | {both(b.locked, e.locked)} | "
                  f"{both(b.no_action, e.no_action)} | {both(b.blocked, e.blocked)} | "
                  f"{both(b.us_median, e.us_median, 0)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
