#!/usr/bin/python3
"""Compares the point selectors of an intervote experiment: a table and a plot per selector.

    plot_selectors.py FILE.sqlite OUTDIR [--experiment ID]

Meant for benchmarks/configs/selectors.json (one interval method, one method per selector;
benchmarks/compare_selectors runs it). Each method's selector is read from the experiment's
parameters (the methods' records); methods that differ in anything but their name and selector
are reported on standard error. Over all change rates, every run weighted alike, with 95%
confidence intervals (Student's t for means, Wilson's score interval for the success rate):
  success      runs that reached the target, %
  steps        mean steps to the target, successful runs only
  locked       locked steps, % of a run's steps
  smoothness   mean absolute heading change between moves, degrees (runs with two moves or more)
  clearance    least distance to an obstacle cell over a run (runs that saw an obstacle)
  decision     each run's median decision time, µs (and the mean over runs of each run's mean)
Writes OUTDIR/selectors.md (also printed) and OUTDIR/selectors.png, .svg.
Needs only the standard library and matplotlib (Debian: python3-matplotlib).
Exit status: 0 done, 2 bad arguments or an unusable database.
"""

import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_experiment import (  # noqa: E402  (after the path above)
    UsageError, choose_experiment, mean_ci, open_database, save_figure, wilson)

# docs/design.md §3.7's order; other selectors follow by name.
SELECTOR_ORDER = ["median", "uniform", "normal-current", "closest-current", "proposer",
                  "consensus", "chebyshev"]


def method_records(db, experiment):
    """name -> the method's record (to_json of sim::Method) from the experiment's parameters."""
    text = db.execute("SELECT parameters FROM experiments WHERE id = ?",
                      (experiment,)).fetchone()[0]
    try:
        methods = json.loads(text).get("methods", [])
    except (json.JSONDecodeError, AttributeError):
        methods = []
    return {m["name"]: m for m in methods if isinstance(m, dict) and "name" in m}


def load(db, experiment):
    """selector -> {"method": name, "runs": [run tuples]}, and the warnings to print."""
    records = method_records(db, experiment)
    rows = db.execute(
        "SELECT method, success, steps, locked_no_action + locked_blocked, decision_us_mean, "
        "decision_us_median, smoothness, clearance_min FROM runs WHERE experiment = ? "
        "ORDER BY method, rate, run", (experiment,)).fetchall()
    groups = {}
    for method, *run in rows:
        groups.setdefault(method, []).append(run)
    out, warnings, fixed = {}, [], {}
    for method, runs in groups.items():
        record = records.get(method)
        selector = record.get("select", {}).get("method", method) if record else method
        if selector in out:
            warnings.append(f"methods {out[selector]['method']} and {method} both select "
                            f"'{selector}'; keeping {out[selector]['method']}")
            continue
        out[selector] = {"method": method, "runs": runs}
        if record:
            rest = json.loads(json.dumps(record))
            rest.pop("name", None)
            rest.get("select", {}).pop("method", None)
            fixed[method] = json.dumps(rest, sort_keys=True)
    if len(set(fixed.values())) > 1:
        warnings.append("the methods differ beyond their selector: " + ", ".join(sorted(fixed)))
    return out, warnings


def order(selectors):
    known = [s for s in SELECTOR_ORDER if s in selectors]
    return known + sorted(s for s in selectors if s not in SELECTOR_ORDER)


def interval(values):
    m, h = mean_ci(values)
    return m, m - h, m + h


# Each statistic: key, table heading, plot label, digits, and a function from a list of runs
# (success, steps, locked, us_mean, us_median, smoothness, clearance) to (value, low, high).
STATS = [
    ("success", "success %", "success rate (%)", 1,
     lambda runs: wilson(sum(1 for r in runs if r[0]), len(runs))),
    ("steps", "steps", "steps to the target (successful runs)", 1,
     lambda runs: interval([r[1] for r in runs if r[0]])),
    ("locked", "locked %", "locked steps (% of steps)", 2,
     lambda runs: interval([100.0 * r[2] / r[1] for r in runs if r[1] > 0])),
    ("smoothness", "smoothness °/move", "heading change per move (°)", 2,
     lambda runs: interval([r[5] for r in runs if r[5] is not None])),
    ("clearance", "min clearance", "least clearance to an obstacle (cells)", 3,
     lambda runs: interval([r[6] for r in runs if r[6] is not None])),
    ("decision", "decision µs (median)", "decision time, per-run median (µs)", 1,
     lambda runs: interval([r[4] for r in runs])),
]


def fmt(v, digits):
    return "–" if not math.isfinite(v) else f"{v:.{digits}f}"


def table(groups, selectors):
    head = ["selector", "method", "runs"] + [s[1] for s in STATS] + ["decision µs (mean)"]
    lines = ["| " + " | ".join(head) + " |",
             "|---|---|" + "---:|" * (len(head) - 2)]
    for sel in selectors:
        runs = groups[sel]["runs"]
        cells = [f"`{sel}`", f"`{groups[sel]['method']}`", str(len(runs))]
        for key, _, _, digits, stat in STATS:
            v, lo, hi = stat(runs)
            if key == "success":  # Wilson's interval is not symmetric about the rate
                cells.append(f"{fmt(v, digits)} ({fmt(lo, digits)}–{fmt(hi, digits)})")
                continue
            half = (hi - lo) / 2
            ci = f" ± {fmt(half, digits)}" if math.isfinite(half) else ""
            cells.append(fmt(v, digits) + ci)
        cells.append(fmt(interval([r[3] for r in runs])[0], 1))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def plot(groups, selectors, outdir, title):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise UsageError("needs matplotlib (Debian: apt-get install python3-matplotlib)") from None
    matplotlib.rcParams["svg.hashsalt"] = "intervote"  # reproducible SVG ids
    fig, axes = plt.subplots(2, 3, figsize=(12, 6.4))
    x = list(range(len(selectors)))
    for ax, (_, _, label, _, stat) in zip(axes.flat, STATS):
        values = [stat(groups[s]["runs"]) for s in selectors]
        y = [v[0] for v in values]
        low = [v[0] - v[1] if math.isfinite(v[1]) else 0 for v in values]
        high = [v[2] - v[0] if math.isfinite(v[2]) else 0 for v in values]
        ax.bar(x, y, yerr=[low, high], capsize=3, color="tab:blue", alpha=0.75)
        ax.set_xticks(x)
        ax.set_xticklabels(selectors, rotation=35, ha="right", fontsize="small")
        ax.set_title(label, fontsize="medium")
        ax.grid(True, axis="y", alpha=0.3)
    fig.suptitle(title, fontsize="medium")
    fig.tight_layout()
    return save_figure(fig, outdir, "selectors")


def main(argv):
    parser = argparse.ArgumentParser(
        prog="plot_selectors.py",
        description="Compares the point selectors of an intervote experiment database (success, "
                    "steps, locked steps, smoothness, clearance, decision time per selector, with "
                    "95% confidence intervals): a Markdown table and a plot as PNG and SVG.")
    parser.add_argument("database", metavar="FILE.sqlite", help="results of intervote experiment")
    parser.add_argument("outdir", metavar="OUTDIR", help="directory for selectors.md/.png/.svg")
    parser.add_argument("--experiment", type=int, metavar="ID",
                        help="experiment id when the file holds several (default: the last)")
    args = parser.parse_args(argv)
    try:
        db = open_database(args.database)
        experiment = choose_experiment(db, args.database, args.experiment)
        groups, warnings = load(db, experiment)
        if not groups:
            raise UsageError(f"{args.database}: experiment {experiment} has no runs")
        for w in warnings:
            print(f"plot_selectors: {w}", file=sys.stderr)
        selectors = order(groups)
        rates = sorted({r[0] for r in db.execute(
            "SELECT DISTINCT rate FROM runs WHERE experiment = ?", (experiment,))})
        n = sum(len(g["runs"]) for g in groups.values())
        rate_text = ", ".join(f"{r:g}" for r in rates)
        text = (f"Experiment {experiment} of `{args.database}`: {n} runs, change rates "
                f"{rate_text} %, all rates together. ± is the half-width of the 95% confidence "
                f"interval (for the success rate, the interval itself).\n\n"
                + table(groups, selectors))
        os.makedirs(args.outdir, exist_ok=True)
        with open(os.path.join(args.outdir, "selectors.md"), "w", encoding="utf-8") as out:
            out.write(text)
        plot(groups, selectors, args.outdir,
             f"point selectors: experiment {experiment}, {n} runs, rates {rate_text} % "
             f"(bars: 95% confidence interval)")
    except UsageError as e:
        print(f"plot_selectors: {e}", file=sys.stderr)
        return 2
    print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
