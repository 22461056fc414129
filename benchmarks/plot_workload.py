#!/usr/bin/python3
"""Draws the fixed-workload timing (benchmarks/fixed_workload.cpp): every paper method's decision
CPU time on the same recorded situations, against the agenda size of its decision, and prints
the table of docs/results.md.

    plot_workload.py FILE.csv OUTDIR

Writes OUTDIR/fixed_workload.png and .svg: per method, the median CPU time of its decisions of
each agenda size (sizes with fewer than 5 decisions left out), on a log scale. Prints a Markdown
table per method: situations, median agenda, median and mean CPU µs, and the paired Wilcoxon p
against median-before on the same situations (Holm over the five). Exit status 0, or 2 for a
bad file.
"""

import csv
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paired_stats import fmt_p, holm, wilcoxon  # noqa: E402
from plot_experiment import PAPER_ORDER, method_style, save_figure  # noqa: E402


def load(path):
    rows = {}
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            if reader.fieldnames != ["situation", "method", "agenda", "cpu_us"]:
                raise ValueError(f"columns {reader.fieldnames}")
            for r in reader:
                rows.setdefault(r["method"], {})[int(r["situation"])] = (
                    int(r["agenda"]), float(r["cpu_us"]))
    except (OSError, ValueError) as e:
        raise SystemExit(f"plot_workload: {path}: {e}") from None
    if not rows:
        raise SystemExit(f"plot_workload: {path}: no rows")
    return rows


def main(argv):
    if len(argv) != 2 or argv[0] in ("-h", "--help"):
        print(__doc__)
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    rows = load(argv[0])
    methods = [m for m in PAPER_ORDER if m in rows] + sorted(m for m in rows if m not in PAPER_ORDER)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    matplotlib.rcParams["svg.hashsalt"] = "intervote"
    os.makedirs(argv[1], exist_ok=True)
    fig, ax = plt.subplots(figsize=(8.0, 4.2))
    for k, m in enumerate(methods):
        by_size = {}
        for agenda, us in rows[m].values():
            by_size.setdefault(agenda, []).append(us)
        sizes = sorted(s for s, v in by_size.items() if len(v) >= 5)
        ax.plot(sizes, [statistics.median(by_size[s]) for s in sizes], label=m, markersize=5,
                **method_style(k))
    n = len(next(iter(rows.values())))
    ax.set_yscale("log")
    from matplotlib.ticker import FormatStrFormatter
    ax.yaxis.set_major_formatter(FormatStrFormatter("%g"))
    ax.yaxis.set_minor_formatter(FormatStrFormatter("%g"))
    ax.set_xlabel("agenda size of the decision (pieces voted on)")
    ax.set_ylabel("median decision CPU time (µs)")
    ax.set_title(f"Decision cost on a fixed workload\n{n} recorded situations, every method "
                 "deciding each", fontsize="medium")
    ax.grid(True, alpha=0.3, which="both")
    ax.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    for path in save_figure(fig, argv[1], "fixed_workload"):
        print(path, file=sys.stderr)

    base = "median-before" if "median-before" in rows else methods[0]
    others = [m for m in methods if m != base]
    keys = sorted(rows[base])
    ps, diff = [], {}
    for m in others:
        shared = [k for k in keys if k in rows[m]]
        x, y = [rows[m][k][1] for k in shared], [rows[base][k][1] for k in shared]
        ps.append(wilcoxon(x, y))
        diff[m] = statistics.mean(x) - statistics.mean(y)
    adjusted = dict(zip(others, holm(ps)))
    print(f"| method | situations | median agenda | median CPU µs | mean CPU µs "
          f"| mean − `{base}` µs | Holm p |\n|---|---:|---:|---:|---:|---:|---:|")
    for m in methods:
        v = list(rows[m].values())
        p = fmt_p(adjusted[m]) if m in adjusted else "–"
        d = f"{diff[m]:+.2f}" if m in diff else "–"
        print(f"| `{m}` | {len(v)} | {statistics.median(a for a, _ in v):g} | "
              f"{statistics.median(u for _, u in v):.2f} | {statistics.mean(u for _, u in v):.2f} "
              f"| {d} | {p} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
