#!/usr/bin/python3
"""Tests the paper's four findings (§4.4) on an intervote experiment database, paired per
(rate, run): every method meets the same world there (docs/simulator.md).

    findings.py FILE.sqlite [--experiment ID | --world NAME]   one experiment, in full
    findings.py FILE.sqlite --sensitivity                       every world of a sweep, a line each

Each finding is a family of claims "A < B" on a per-run measure; each claim is tested on the
per-(rate, run) differences (Wilcoxon signed-rank, two-sided), the trend of finding 4 by Kendall's
tau against the rate, and Holm's correction runs over the claims of one finding. A claim holds
when its adjusted p is below 0.05 in the claimed direction. A finding is confirmed when every
claim holds, refuted when none does, partly otherwise; the 30-40 steps of finding 3 is a
measurement (Kaplan-Meier medians), reported beside its test.

  1. continuous methods lock less than discrete ones, no-indiff-1 most: locked % of a run's steps;
  2. discrete methods decide fastest, median-before between, continuous slowest: the run's median
     decision thread CPU time;
  3. most methods take 30-40 steps, median-after more: steps over all runs (a run that fails
     counts the step limit, i.e. the restricted mean), Kaplan-Meier medians;
  4. locked steps fall as the change rate rises: Kendall's tau of locked % against the rate.
Also: success compared pairwise by McNemar's exact test (--success). Needs SciPy.
Exit status 0, or 2 for an unusable database or missing methods.
"""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paired_stats import (WorldMismatch, fmt_p, holm, kendall, km_median, mcnemar,  # noqa: E402
                          paired, restricted_mean, wilcoxon)
from plot_experiment import UsageError, choose_experiment, open_database, world_of  # noqa: E402

DISCRETE = ["no-indiff-1", "no-indiff-2", "product"]
CONTINUOUS = ["median-before", "median-after", "one-of-result"]
PAPER = DISCRETE + CONTINUOUS
ALPHA = 0.05


def load(db, experiment):
    """method -> {(rate, run): row}."""
    out = {}
    for (method, rate, run, world, success, steps, no_action, blocked,
         cpu) in db.execute(
            "SELECT method, rate, run, world_seed, success, steps, locked_no_action, "
            "locked_blocked, decision_cpu_us_median FROM runs WHERE experiment = ?",
            (experiment,)):
        out.setdefault(method, {})[(rate, run)] = {
            "world_seed": world, "success": bool(success), "steps": steps,
            "locked": 100.0 * (no_action + blocked) / steps if steps else 0.0, "cpu": cpu,
            "rate": rate}
    return out


def mean(v):
    return sum(v) / len(v) if v else math.nan


class Claim:
    """"a < b" on a measure (or, for a trend, "measure falls with the rate")."""

    def __init__(self, text, estimate, p, holds_if_negative=True):
        self.text = text
        self.estimate = estimate  # mean of a - b, or tau
        self.p = p
        self.adjusted = p
        self.negative = holds_if_negative

    def holds(self):
        return self.adjusted < ALPHA and (self.estimate < 0) == self.negative

    def opposite(self):
        return self.adjusted < ALPHA and (self.estimate < 0) != self.negative


def less(runs, a, b, measure, label):
    x, y = paired(runs[a], runs[b], lambda r: r[measure])
    return Claim(f"`{a}` < `{b}`", mean(x) - mean(y), wilcoxon(x, y)), len(x), label


def finding_claims(runs):
    """[(title, measure label, [(Claim, pairs)], note)] for the findings whose methods are all
    present."""
    out = []
    f1 = [(c, d) for c in CONTINUOUS for d in DISCRETE] + [
        (m, "no-indiff-1") for m in ["no-indiff-2", "product"]]
    f1 = [less(runs, a, b, "locked", "locked %") for a, b in f1]
    out.append(("1. continuous lock less than discrete; no-indiff-1 locks most", "locked %",
                [(c, n) for c, n, _ in f1], None))
    f2 = [(d, "median-before") for d in DISCRETE] + [
        ("median-before", c) for c in ["median-after", "one-of-result"]]
    f2 = [less(runs, a, b, "cpu", "CPU µs") for a, b in f2]
    out.append(("2. discrete fastest, median-before between, continuous slowest",
                "CPU µs, run median", [(c, n) for c, n, _ in f2], None))
    f3 = [less(runs, m, "median-after", "steps", "steps") for m in PAPER if m != "median-after"]
    medians = {m: km_median([r["steps"] for r in runs[m].values()],
                            [r["success"] for r in runs[m].values()]) for m in PAPER}
    within = [m for m in PAPER if m != "median-after" and medians[m] is not None
              and 30 <= medians[m] <= 40]
    note = ("Kaplan-Meier median steps: " + ", ".join(
        f"`{m}` {medians[m] if medians[m] is not None else '> limit'}" for m in PAPER) +
        f"; {len(within)} of 5 others within 30-40")
    out.append(("3. most take 30-40 steps, median-after more",
                "steps, failures at the limit", [(c, n) for c, n, _ in f3], (note, within)))
    f4 = []
    for m in PAPER:
        rows = list(runs[m].values())
        tau, p = kendall([r["rate"] for r in rows], [r["locked"] for r in rows])
        f4.append((Claim(f"`{m}` falls with the rate", tau, p), len(rows)))
    out.append(("4. locked steps fall as the change rate rises", "Kendall's tau of locked %",
                f4, None))
    for _, _, claims, _ in out:
        for c, adj in zip(claims, holm([c.p for c, _ in claims])):
            c[0].adjusted = adj
    return out


def verdict(claims, note):
    held = sum(1 for c, _ in claims if c.holds())
    if note is not None:  # finding 3: the 30-40 part counts as one more claim
        held += 1 if len(note[1]) >= 4 else 0
        total = len(claims) + 1
    else:
        total = len(claims)
    if held == total:
        return "confirmed", held, total
    if held == 0:
        return "refuted", held, total
    return "partly", held, total


def check_paired(runs, path):
    for m in PAPER:
        if m not in runs:
            raise UsageError(f"{path}: no runs of {m} (the findings need the paper's six methods)")


def print_full(runs, title):
    print(f"Paired findings of {title}.\n")
    for name, label, claims, note in finding_claims(runs):
        v, held, total = verdict(claims, note)
        print(f"### {name}: **{v}** ({held} of {total})\n")
        estimate = "tau" if name.startswith("4.") else f"mean difference ({label})"
        print(f"| claim | pairs | {estimate} | p (Wilcoxon)"
              if not name.startswith("4.") else
              f"| claim | runs | {estimate} | p (Kendall)", end="")
        print(" | Holm p | holds |\n|---|---:|---:|---:|---:|---|")
        for c, n in claims:
            mark = "yes" if c.holds() else ("opposite" if c.opposite() else "no")
            print(f"| {c.text} | {n} | {c.estimate:+.3g} | {fmt_p(c.p)} | {fmt_p(c.adjusted)} | "
                  f"{mark} |")
        if note:
            print(f"\n{note[0]}.")
        print()


def print_success(runs):
    print("Success, pairwise (McNemar's exact test; Holm over the 15 pairs):\n")
    print("| A | B | pairs | A only | B only | p | Holm p |\n|---|---|---:|---:|---:|---:|---:|")
    rows = []
    for i, a in enumerate(PAPER):
        for b in PAPER[i + 1:]:
            x, y = paired(runs[a], runs[b], lambda r: r["success"])
            p, only_a, only_b = mcnemar(x, y)
            rows.append((a, b, len(x), only_a, only_b, p))
    for row, adj in zip(rows, holm([r[-1] for r in rows])):
        a, b, n, only_a, only_b, p = row
        print(f"| `{a}` | `{b}` | {n} | {only_a} | {only_b} | {fmt_p(p)} | {fmt_p(adj)} |")
    print()
    print("Steps over all runs (failures censored at the limit):\n")
    print("| method | runs | success % | restricted mean steps | KM median steps |"
          "\n|---|---:|---:|---:|---:|")
    for m in PAPER:
        rows = list(runs[m].values())
        steps = [r["steps"] for r in rows]
        med = km_median(steps, [r["success"] for r in rows])
        print(f"| `{m}` | {len(rows)} | {100 * mean([r['success'] for r in rows]):.1f} | "
              f"{restricted_mean(steps):.1f} | {med if med is not None else '> limit'} |")
    print()


def print_sensitivity(db, path):
    experiments = db.execute("SELECT id, parameters FROM experiments ORDER BY id").fetchall()
    print("| world | 1. locking | 2. time | 3. steps | 4. rate trend |\n|---|---|---|---|---|")
    for experiment, parameters in experiments:
        runs = load(db, experiment)
        check_paired(runs, path)
        cells = []
        for name, _, claims, note in finding_claims(runs):
            v, held, total = verdict(claims, note)
            worst = max(c.adjusted for c, _ in claims if c.holds()) if any(
                c.holds() for c, _ in claims) else None
            extra = f", Holm p ≤ {fmt_p(worst)}" if worst is not None else ""
            if note is not None:
                extra += f"; KM medians in 30-40: {len(note[1])} of 5"
            cells.append(f"{v} ({held}/{total}{extra})")
        print(f"| {world_of(parameters) or experiment} | " + " | ".join(cells) + " |")


def main(argv):
    parser = argparse.ArgumentParser(prog="findings.py", description=__doc__.splitlines()[0])
    parser.add_argument("database", metavar="FILE.sqlite")
    which = parser.add_mutually_exclusive_group()
    which.add_argument("--experiment", type=int, metavar="ID")
    which.add_argument("--world", metavar="NAME")
    which.add_argument("--sensitivity", action="store_true",
                       help="one line per experiment (world) of the file")
    parser.add_argument("--success", action="store_true",
                        help="also the pairwise success table and the censored steps")
    args = parser.parse_args(argv)
    try:
        db = open_database(args.database)
        if args.sensitivity:
            print_sensitivity(db, args.database)
            return 0
        experiment = choose_experiment(db, args.database, args.experiment, args.world)
        runs = load(db, experiment)
        check_paired(runs, args.database)
        row = db.execute("SELECT parameters FROM experiments WHERE id = ?",
                         (experiment,)).fetchone()
        world = world_of(row[0])
        print_full(runs, f"experiment {experiment}" + (f" (world {world})" if world else ""))
        if args.success:
            print_success(runs)
    except (UsageError, WorldMismatch) as e:
        print(f"findings: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
