#!/usr/bin/env python3
"""Sweeps the bearing of an obstacle around the agent and plots the action each method chooses.

The agent of the paper's experiment: GoFast wishes a speed in [2, 3], TowardGoal the goal's
heading [35, 55] at speed 1, Inertia keeps speed 1 and heading 45, and AvoidObstacle forbids
moving at speed >= 0.5 within 20 degrees of the obstacle's bearing. One selector per method,
a decision per bearing, all in one process (docs/python.md):

    PYTHONPATH=build/release/python /usr/bin/python3 docs/examples/python_sweep.py sweep.png

writes the figure and prints one CSV line per decision: method, bearing, speed, heading (empty
when locked), the winner's behaviour and the agenda's size.
"""

import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import intervote  # noqa: E402

DOMAIN = [{"name": "speed", "min": 0, "max": 3},
          {"name": "heading", "min": 0, "max": 360, "circular": True}]
CURRENT = {"speed": 1, "heading": 45}
HALF_WIDTH = 20  # degrees forbidden on each side of the obstacle's bearing


def behaviors(domain, bearing):
    A, B, R = intervote.Alternative, intervote.Behavior, intervote.Restriction
    forbidden = R.box(domain, {"speed": [0.5, 3],
                               "heading": [(bearing - HALF_WIDTH) % 360,
                                           (bearing + HALF_WIDTH) % 360]})
    return [
        B("GoFast", A(domain, {"speed": [2, 3]})),
        B("TowardGoal", A(domain, {"speed": 1, "heading": [35, 55]})),
        B("Inertia", A(domain, {"speed": [0.9, 1.1], "heading": [40, 50]})),
        # Away from the obstacle, slowly: the half circle opposite to it.
        B("AvoidObstacle", A(domain, {"speed": [0, 1], "heading": [(bearing + 90) % 360,
                                                                   (bearing + 270) % 360]}),
          [forbidden]),
    ]


def sweep(methods, step):
    domain = intervote.Domain(DOMAIN)
    rows = []
    for method in methods:
        selector = intervote.ActionSelector(domain, intervote.Options(method=method))
        for k, bearing in enumerate(range(0, 360, step)):
            d = selector.decide(behaviors(domain, bearing), CURRENT, seed=k)
            winner = d.agenda[d.winner]["from"] if d.winner is not None else ""
            speed, heading = d.action if d.action is not None else (None, None)
            rows.append((method, bearing, speed, heading, winner, len(d.agenda)))
    return rows


def plot(rows, methods, out):
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 5.2))
    markers = ["o", ".", "x", "+", "^", "s"]  # open circles first: later methods show inside
    for k, method in enumerate(methods):
        mine = [r for r in rows if r[0] == method and r[2] is not None]
        style = dict(linestyle="none", marker=markers[k % len(markers)], markersize=5,
                     fillstyle="none", label=method)
        top.plot([r[1] for r in mine], [r[3] for r in mine], **style)
        bottom.plot([r[1] for r in mine], [r[2] for r in mine], **style)
    top.axhspan(35, 55, color="0.9", zorder=0, label="goal's headings")
    top.set_ylabel("chosen heading (deg)")
    top.set_ylim(0, 360)
    bottom.set_ylabel("chosen speed")
    bottom.set_ylim(-0.1, 3.1)
    bottom.set_xlabel("obstacle bearing (deg)")
    top.legend(fontsize="small", loc="upper right")
    top.set_title("The action as an obstacle circles the agent")
    fig.tight_layout()
    fig.savefig(out)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out", help="the figure to write (.png, .svg, .pdf)")
    p.add_argument("--step", type=int, default=2, help="bearing step in degrees (default 2)")
    p.add_argument("--methods", default="median-after,one-of-result,no-indiff-1",
                   help="comma-separated presets (default median-after,one-of-result,"
                        "no-indiff-1)")
    a = p.parse_args()
    if not 1 <= a.step <= 180:
        p.error("--step must be in [1, 180]")
    methods = a.methods.split(",")
    rows = sweep(methods, a.step)
    plot(rows, methods, a.out)
    print("method,bearing,speed,heading,winner,agenda")
    for method, bearing, speed, heading, winner, agenda in rows:
        cells = ["" if v is None else repr(v) for v in (speed, heading)]
        print(f"{method},{bearing},{cells[0]},{cells[1]},{winner},{agenda}")


if __name__ == "__main__":
    sys.exit(main())
