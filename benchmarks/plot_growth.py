#!/usr/bin/python3
"""Draws the agenda's growth from the CSV of `intervote growth`.

    plot_growth.py FILE.csv OUTDIR

Writes into OUTDIR, as PNG and SVG, one panel per shape and placement, the number of
restrictions on the x axis (log 2), one line per number of components (colour) and split policy
(line style), the mean over the repeats:
  growth_entries   agenda entries
  growth_cells     cells held (boxes, polygons or paving cells, summed over the entries)
  growth_time      time of one decision, microseconds
  growth_memory    peak heap of one decision, KiB (when the CSV has it)
A line ends where a repeat hit the agenda cap (marked x at its last point); skipped rows are left
out. Needs only the standard library and matplotlib (Debian: python3-matplotlib).
Exit status: 0 done, 2 bad arguments or an unusable CSV.
"""

import argparse
import csv
import os
import sys

COLUMNS = ["shape", "placement", "components", "policy", "restrictions", "repeat", "status",
           "entries", "cells", "undecided", "micros", "peak_bytes", "note"]
SHAPES = ["interval", "box", "polygon", "nonlinear"]
PLACEMENTS = ["random", "adversarial"]
POLICIES = ["pieces", "boxes", "whole", "best-piece"]
STYLES = {"pieces": "-", "boxes": "--", "whole": ":", "best-piece": "-."}
FIGURES = [("growth_entries", "agenda entries", "entries", 1),
           ("growth_cells", "cells held", "cells", 1),
           ("growth_time", "µs per decision", "micros", 1),
           ("growth_memory", "peak heap per decision, KiB", "peak_bytes", 1 / 1024)]


class UsageError(Exception):
    pass


def load(path):
    if not os.path.exists(path):
        raise UsageError(f"{path}: no such file")
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        if reader.fieldnames != COLUMNS:
            raise UsageError(f"{path}: not a CSV of intervote growth (its header is "
                             f"{','.join(reader.fieldnames or [])!r})")
        rows = [r for r in reader if r["status"] in ("ok", "cap")]
    if not rows:
        raise UsageError(f"{path}: no measured case (every row skipped, or none)")
    return rows


def series(rows):
    """{(shape, placement): {(n, policy): {k: [rows]}}}"""
    out = {}
    for r in rows:
        panel = out.setdefault((r["shape"], r["placement"]), {})
        line = panel.setdefault((int(r["components"]), r["policy"]), {})
        line.setdefault(int(r["restrictions"]), []).append(r)
    return out


def points(line, column, scale):
    """x, y up to the first count where a repeat hit the cap; whether the cap ended it."""
    xs, ys = [], []
    for k in sorted(line):
        rs = line[k]
        if any(r["status"] == "cap" for r in rs):
            return xs, ys, True
        values = [float(r[column]) for r in rs if r[column] != ""]
        if not values:
            return xs, ys, False
        xs.append(k)
        ys.append(scale * sum(values) / len(values))
    return xs, ys, False


def plot(groups, outdir):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.lines import Line2D
    except ImportError:
        raise UsageError("needs matplotlib (Debian: apt-get install python3-matplotlib)") from None
    matplotlib.rcParams["svg.hashsalt"] = "intervote"  # reproducible SVG ids
    panels = sorted(groups, key=lambda p: (SHAPES.index(p[0]) if p[0] in SHAPES else 9, p[0],
                                           PLACEMENTS.index(p[1]) if p[1] in PLACEMENTS else 9))
    components = sorted({n for p in panels for n, _ in groups[p]})
    policies = [p for p in POLICIES if any(q == p for g in groups.values() for _, q in g)]
    colour = {n: f"C{i % 10}" for i, n in enumerate(components)}
    cols = 2
    nrows = (len(panels) + cols - 1) // cols
    os.makedirs(outdir, exist_ok=True)
    written = []
    for name, label, column, scale in FIGURES:
        fig, axes = plt.subplots(nrows, cols, figsize=(11, 3.2 * nrows + 0.8), squeeze=False)
        drawn = False
        for i, panel in enumerate(panels):
            ax = axes[i // cols][i % cols]
            for (n, policy), line in sorted(groups[panel].items()):
                xs, ys, capped = points(line, column, scale)
                if not xs:
                    continue
                drawn = True
                ax.plot(xs, ys, color=colour[n], linestyle=STYLES.get(policy, "-"),
                        marker="o", markersize=2.5, linewidth=1.2)
                if capped:
                    ax.plot(xs[-1:], ys[-1:], color=colour[n], marker="x", markersize=7)
            ax.set_xscale("log", base=2)
            if column in ("entries", "cells"):
                ax.set_yscale("symlog", linthresh=1)  # logarithmic above 1; 0 (locked) shows
                ax.set_ylim(bottom=0)
            else:
                ax.set_yscale("log")
            ax.set_title(f"{panel[0]}, {panel[1]}", fontsize="medium")
            ax.grid(True, alpha=0.3, which="both")
            ax.set_xlabel("restrictions")
            ax.set_ylabel(label)
        for j in range(len(panels), nrows * cols):
            axes[j // cols][j % cols].set_visible(False)
        if not drawn:
            plt.close(fig)
            continue
        handles = [Line2D([], [], color=colour[n], label=f"n = {n}") for n in components]
        handles += [Line2D([], [], color="black", linestyle=STYLES.get(p, "-"), label=p)
                    for p in policies]
        handles.append(Line2D([], [], color="black", marker="x", linestyle="",
                              label="next count hits the cap"))
        fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 6),
                   fontsize="small", frameon=False)
        fig.tight_layout(rect=(0, 0.6 / (3.2 * nrows + 0.8), 1, 1))
        for ext in ("png", "svg"):
            path = os.path.join(outdir, f"{name}.{ext}")
            fig.savefig(path, dpi=120, metadata={"Date": None} if ext == "svg" else None)
            written.append(path)
        plt.close(fig)
    return written


def main(argv):
    parser = argparse.ArgumentParser(
        prog="plot_growth.py",
        description="Draws the agenda's growth (entries, cells, time, peak heap over the number "
                    "of restrictions, per shape, placement, number of components and split "
                    "policy) from the CSV of intervote growth, as PNG and SVG.")
    parser.add_argument("csv", metavar="FILE.csv", help="the CSV of intervote growth --csv")
    parser.add_argument("outdir", metavar="OUTDIR", help="directory for the figures (created)")
    args = parser.parse_args(argv)
    try:
        written = plot(series(load(args.csv)), args.outdir)
    except UsageError as e:
        print(f"plot_growth: {e}", file=sys.stderr)
        return 2
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
