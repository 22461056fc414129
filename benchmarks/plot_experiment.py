#!/usr/bin/python3
"""Draws the paper's figures from an intervote experiment database.

    plot_experiment.py FILE.sqlite OUTDIR [--experiment ID | --world NAME] [--time WHICH]

Writes into OUTDIR, as PNG and SVG, one line per method over the change rate with 95% confidence
intervals:
  decision_time   decision time, microseconds (the paper's Fig. 3): by --time, the mean over runs
                  of each run's median thread CPU time (cpu-median, the default), of its mean
                  CPU time (cpu-mean) or of its mean wall time (wall-mean)
  steps           mean steps to the target, successful runs only (Fig. 4)
  locked          locked steps, % of a run's steps (Fig. 5)
  success         runs that reached the target, %
Means use Student's t interval over the runs; the success rate uses Wilson's score interval.
Each method has its own colour, marker and line style (readable in greyscale); ticks sit at the
measured rates; the legend sits beside the axes.
Needs only the standard library and matplotlib (Debian: python3-matplotlib).
Exit status: 0 done, 2 bad arguments or an unusable database.
"""

import argparse
import json
import math
import os
import sqlite3
import sys

SCHEMA_VERSION = 3  # intervote::experiment::kSchemaVersion
APPLICATION_ID = 0x49565445  # intervote::experiment::kApplicationId
# The paper's presets in its order (Table 2); other methods follow by name.
PAPER_ORDER = ["no-indiff-1", "no-indiff-2", "product", "median-before", "median-after",
               "one-of-result"]
# Two-sided 95% Student t quantiles for 1..30 degrees of freedom; 1.96 beyond.
T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
       2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060,
       2.056, 2.052, 2.048, 2.045, 2.042]


class UsageError(Exception):
    pass


def t95(df):
    if df < 1:
        return float("nan")
    return T95[df - 1] if df <= len(T95) else 1.96


def mean_ci(values):
    """Mean and half-width of its 95% confidence interval (NaN when undefined)."""
    n = len(values)
    if n == 0:
        return float("nan"), float("nan")
    mean = sum(values) / n
    if n == 1:
        return mean, float("nan")
    var = sum((v - mean) ** 2 for v in values) / (n - 1)
    return mean, t95(n - 1) * math.sqrt(var / n)


def wilson(successes, n, z=1.96):
    """Success % and the low/high ends of Wilson's 95% score interval, in %."""
    p = successes / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return 100 * p, 100 * (centre - half), 100 * (centre + half)


def open_database(path):
    if not os.path.exists(path):
        raise UsageError(f"{path}: no such file")
    if os.path.getsize(path) == 0:
        raise UsageError(f"{path}: an empty file, not an intervote results database")
    try:
        db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        app = db.execute("PRAGMA application_id").fetchone()[0]
        version = db.execute("PRAGMA user_version").fetchone()[0]
    except sqlite3.DatabaseError as e:
        raise UsageError(f"{path}: not an SQLite database ({e})") from None
    if app != APPLICATION_ID:
        raise UsageError(f"{path}: not an intervote results database")
    if version != SCHEMA_VERSION:
        raise UsageError(f"{path}: results schema version {version}; "
                         f"this script reads version {SCHEMA_VERSION}")
    return db


def world_of(parameters):
    """The world's name of an experiment of a sweep (docs/sweeps.md); None outside one."""
    try:
        world = json.loads(parameters).get("world")
    except (ValueError, AttributeError):
        return None
    return world if isinstance(world, str) else None


def choose_experiment(db, path, wanted, world=None):
    rows = db.execute("SELECT id, parameters FROM experiments ORDER BY id").fetchall()
    ids = [row[0] for row in rows]
    worlds = {row[0]: world_of(row[1]) for row in rows}
    if not ids:
        raise UsageError(f"{path}: no experiment recorded")
    if world is not None:
        named = [i for i in ids if worlds[i] == world]
        if not named:
            known = ", ".join(w for w in worlds.values() if w is not None) or "none"
            raise UsageError(f"{path}: no world '{world}' (there are: {known})")
        return named[-1]
    if wanted is not None:
        if wanted not in ids:
            raise UsageError(f"{path}: no experiment {wanted} (there are {ids})")
        return wanted
    if len(ids) > 1:
        listed = ", ".join(f"{i} ({worlds[i]})" if worlds[i] else str(i) for i in ids)
        print(f"plot_experiment: {path} holds experiments {listed}; plotting the last, "
              f"{ids[-1]} (choose with --experiment or --world)", file=sys.stderr)
    return ids[-1]


def world_title(db, experiment):
    """The world's name of a sweep's experiment, else ''."""
    row = db.execute("SELECT parameters FROM experiments WHERE id = ?", (experiment,)).fetchone()
    world = world_of(row[0]) if row else None
    return world or ""


TIME_COLUMNS = {"cpu-median": "decision_cpu_us_median", "cpu-mean": "decision_cpu_us_mean",
                "wall-mean": "decision_us_mean"}
TIME_LABELS = {"cpu-median": "decision time (µs): run's median thread CPU time",
               "cpu-mean": "decision time (µs): run's mean thread CPU time",
               "wall-mean": "decision time (µs): run's mean wall time"}


def load_runs(db, experiment, time="cpu-median"):
    rows = db.execute(
        "SELECT method, rate, success, steps, locked_no_action + locked_blocked, "
        f"{TIME_COLUMNS[time]} FROM runs WHERE experiment = ? ORDER BY method, rate, run",
        (experiment,)).fetchall()
    groups = {}  # method -> rate -> list of rows
    for method, rate, success, steps, locked, decision in rows:
        groups.setdefault(method, {}).setdefault(rate, []).append(
            (bool(success), steps, locked, decision))
    return groups


def method_order(methods):
    known = [m for m in PAPER_ORDER if m in methods]
    return known + sorted(m for m in methods if m not in PAPER_ORDER)


# Each figure: file name, y label, and a function from one (method, rate) group of runs to
# (value, low, high).
def decision_stat(runs):
    m, h = mean_ci([r[3] for r in runs])
    return m, m - h, m + h


def steps_stat(runs):
    m, h = mean_ci([r[1] for r in runs if r[0]])
    return m, m - h, m + h


def locked_stat(runs):
    m, h = mean_ci([100.0 * r[2] / r[1] if r[1] > 0 else 0.0 for r in runs])
    return m, m - h, m + h


def success_stat(runs):
    return wilson(sum(1 for r in runs if r[0]), len(runs))


# name, title, y label (None: by --time), statistic.
FIGURES = [
    ("decision_time", "Decision time (the paper's Fig. 3)", None, decision_stat),
    ("steps", "Steps to the target (Fig. 4)", "mean steps to the target (successful runs)",
     steps_stat),
    ("locked", "Locked steps (Fig. 5)", "locked steps (% of a run's steps)", locked_stat),
    ("success", "Success", "runs that reached the target (%)", success_stat),
]
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*", "<", ">", "h", "p"]
STYLES = ["-", "--", ":", "-."]


def method_style(k):
    """Colour, marker and line style of the k-th method: the three change together, so lines
    stay apart in greyscale too."""
    return {"color": f"C{k % 10}", "marker": MARKERS[k % len(MARKERS)],
            "linestyle": STYLES[k % len(STYLES)]}


def save_figure(fig, outdir, name, dpi=150):
    """Writes OUTDIR/NAME.png and .svg (the SVG without a date, so reruns are byte-identical),
    closes the figure and returns the paths."""
    paths = []
    for ext in ("png", "svg"):
        path = os.path.join(outdir, f"{name}.{ext}")
        fig.savefig(path, dpi=dpi, metadata={"Date": None} if ext == "svg" else None)
        paths.append(path)
    import matplotlib.pyplot as plt  # loaded already by the caller, which drew the figure
    plt.close(fig)
    return paths


def plot(groups, outdir, subtitle, time="cpu-median"):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise UsageError("needs matplotlib (Debian: apt-get install python3-matplotlib)") from None
    matplotlib.rcParams["svg.hashsalt"] = "intervote"  # reproducible SVG ids
    os.makedirs(outdir, exist_ok=True)
    written = []
    methods = method_order(groups)
    measured = sorted({r for rates in groups.values() for r in rates})
    for name, title, label, stat in FIGURES:
        fig, ax = plt.subplots(figsize=(8.0, 4.2))
        for k, method in enumerate(methods):
            rates = sorted(groups[method])
            values = [stat(groups[method][r]) for r in rates]
            y = [v[0] for v in values]
            low = [v[1] for v in values]
            high = [v[2] for v in values]
            line, = ax.plot(rates, y, label=method, markersize=5, **method_style(k))
            ax.fill_between(rates, [lo if math.isfinite(lo) else v for lo, v in zip(low, y)],
                            [hi if math.isfinite(hi) else v for hi, v in zip(high, y)],
                            color=line.get_color(), alpha=0.12, linewidth=0)
        ax.set_xticks(measured)
        ax.set_xticklabels([f"{r:g}" for r in measured])
        ax.set_xlabel("change rate (% of obstacles moved per step)")
        ax.set_ylabel(label or TIME_LABELS[time])
        ax.set_title(f"{title}\n{subtitle}", fontsize="medium")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0))
        fig.tight_layout()
        written += save_figure(fig, outdir, name)
    return written


def main(argv):
    parser = argparse.ArgumentParser(
        prog="plot_experiment.py",
        description="Draws the paper's figures (decision time, steps to the target, locked "
                    "steps, success rate per method over the change rate, with 95% confidence "
                    "intervals) from an intervote experiment database, as PNG and SVG.")
    parser.add_argument("database", metavar="FILE.sqlite", help="results of intervote experiment")
    parser.add_argument("outdir", metavar="OUTDIR", help="directory for the figures (created)")
    which = parser.add_mutually_exclusive_group()
    which.add_argument("--experiment", type=int, metavar="ID",
                       help="experiment id when the file holds several (default: the last)")
    which.add_argument("--world", metavar="NAME", help="the experiment of this world of a sweep")
    parser.add_argument("--time", choices=sorted(TIME_COLUMNS), default="cpu-median",
                        help="the decision-time figure's measure (default: cpu-median, each run's "
                             "median thread CPU time)")
    args = parser.parse_args(argv)
    try:
        db = open_database(args.database)
        experiment = choose_experiment(db, args.database, args.experiment, args.world)
        groups = load_runs(db, experiment, args.time)
        if not groups:
            raise UsageError(f"{args.database}: experiment {experiment} has no runs")
        n = sum(len(runs) for rates in groups.values() for runs in rates.values())
        world = world_title(db, experiment)
        written = plot(groups, args.outdir,
                       (f"world {world}, " if world else "") +
                       f"{n} runs (shaded: 95% confidence interval)", args.time)
    except UsageError as e:
        print(f"plot_experiment: {e}", file=sys.stderr)
        return 2
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
