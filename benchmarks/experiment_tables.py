#!/usr/bin/python3
"""Prints the tables of docs/results.md (Markdown) from an intervote experiment database.

    experiment_tables.py FILE.sqlite [--experiment ID | --world NAME]

1. per method and change rate: runs, success %, mean steps to the target (successful runs),
   locked steps % of a run's steps (all, no action, blocked: means over runs), decision time
   (mean over runs of each run's median thread CPU time, and of its median wall time, µs);
2. per method over all rates (every run weighted alike), with the mean agenda size;
3. when a method X and its polygon-X or exact-X are present: the box and the coupled
   restrictions side by side over all rates, with paired tests (every method meets the same
   worlds): Wilcoxon signed-rank on steps over all runs and on locked %, Holm over the table.
Exit status 0, or 2 for an unusable database.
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


VERSIONS = ["polygon-", "exact-"]  # the coupled restriction's forms, after the box


def version_of(m):
    return next((v for v in VERSIONS if m.startswith(v)), "")


def order(methods):
    def key(m):
        v = version_of(m)
        base = m[len(v):]
        rank = PAPER_ORDER.index(base) if base in PAPER_ORDER else len(PAPER_ORDER)
        return (VERSIONS.index(v) + 1 if v else 0, rank, m)
    return sorted(methods, key=key)


def mean(values):
    return sum(values) / len(values) if values else float("nan")


def fmt(v, digits=1):
    return "–" if math.isnan(v) else f"{v:.{digits}f}"


class Stats:
    def __init__(self, runs):
        # runs: (success, steps, no_action, blocked, cpu_median, wall_median, agenda_mean, ...)
        self.n = len(runs)
        self.success = 100.0 * sum(1 for r in runs if r[0]) / self.n
        self.steps = mean([r[1] for r in runs if r[0]])
        self.steps_all = mean([r[1] for r in runs])
        self.locked = mean([100.0 * (r[2] + r[3]) / r[1] for r in runs])
        self.no_action = mean([100.0 * r[2] / r[1] for r in runs])
        self.blocked = mean([100.0 * r[3] / r[1] for r in runs])
        self.cpu_median = mean([r[4] for r in runs])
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
            "decision_cpu_us_median, decision_us_median, agenda_mean, run, world_seed FROM runs "
            "WHERE experiment = ? AND steps > 0", (experiment,)):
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
          "| decision CPU µs | decision wall µs |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for m in methods:
        for r in sorted(groups[m]):
            s = Stats(groups[m][r])
            print(f"| `{m}` | {rate_text(r)} | {s.n} | {fmt(s.success)} | {fmt(s.steps)} | "
                  f"{fmt(s.locked)} | {fmt(s.no_action)} | {fmt(s.blocked)} | "
                  f"{fmt(s.cpu_median)} | {fmt(s.us_median)} |")

    print("\nOver all rates:\n")
    print("| method | runs | success % | steps | locked % | no action % | blocked % "
          "| decision CPU µs | decision wall µs | agenda |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    overall = {}
    for m in methods:
        s = overall[m] = Stats([run for runs in groups[m].values() for run in runs])
        print(f"| `{m}` | {s.n} | {fmt(s.success)} | {fmt(s.steps)} | {fmt(s.locked)} | "
              f"{fmt(s.no_action)} | {fmt(s.blocked)} | {fmt(s.cpu_median)} | "
              f"{fmt(s.us_median)} | {fmt(s.agenda)} |")

    bases = [m for m in methods if not version_of(m) and any(v + m in groups for v in VERSIONS)]
    if bases:
        from paired_stats import fmt_p, holm, paired, wilcoxon
        print("\nThe box against the coupled restrictions, over all rates (box → polygon → exact; "
              "a form not run is left out):\n")
        print("| method | runs | success % | steps | locked % | no action % | blocked % "
              "| decision CPU µs |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|")
        tests = []
        for m in bases:
            forms = [m] + [v + m for v in VERSIONS if v + m in groups]
            st = [overall[f] for f in forms]
            def chain(attr, digits=1):
                return " → ".join(fmt(getattr(x, attr), digits) for x in st)
            print(f"| `{m}` ({', '.join(version_of(f).rstrip('-') or 'box' for f in forms)}) | "
                  f"{' / '.join(str(x.n) for x in st)} | {chain('success')} | {chain('steps')} | "
                  f"{chain('locked')} | {chain('no_action')} | {chain('blocked')} | "
                  f"{chain('cpu_median', 0)} |")
            keyed = {f: {(r, run[7]): {"world_seed": run[8], "steps": run[1],
                                       "locked": 100.0 * (run[2] + run[3]) / run[1]}
                         for r, runs in groups[f].items() for run in runs} for f in forms}
            for f in forms[1:]:
                for measure in ("steps", "locked"):
                    x, y = paired(keyed[f], keyed[m], lambda row: row[measure])
                    tests.append((f, m, measure, sum(x) / len(x) - sum(y) / len(y), len(x),
                                  wilcoxon(x, y)))
        print("\nPaired (the same worlds): form − box, Wilcoxon signed-rank, Holm over the "
              "table. Steps over all runs (a failure counts the step limit).\n")
        print("| form | box | measure | pairs | mean difference | Holm p |")
        print("|---|---|---|---:|---:|---:|")
        for (f, m, measure, d, n, _), adj in zip(tests, holm([t[-1] for t in tests])):
            print(f"| `{f}` | `{m}` | {measure} | {n} | {d:+.2f} | {fmt_p(adj)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
