#!/usr/bin/python3
"""The two circle artefacts of the paper's literal reading, measured both ways on a traced
experiment of benchmarks/configs/artefacts.json (docs/results.md):

    artefacts.py FILE.sqlite

For each method and its option (`X/circle-current`: median_whole_circle current; `X/per-component`:
normal-current's centre component): the share of moves heading exactly south (180), the share
of turns above 60 degrees between consecutive moves, the mean smoothness, and paired comparisons
with the method (Wilcoxon on steps over all runs, locked % and smoothness; McNemar on success;
Holm over the rows of one measure). A move is a step that was not locked, at a speed above 0.
Exit status 0, or 2 for an unusable database.
"""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paired_stats import fmt_p, holm, mcnemar, paired, wilcoxon  # noqa: E402
from plot_experiment import UsageError, choose_experiment, open_database  # noqa: E402

PAIRS = [("median-before", "median-before/circle-current"),
         ("median-after", "median-after/circle-current"),
         ("one-of-result", "one-of-result/per-component")]


def turn(a, b):
    d = abs(a - b) % 360
    return min(d, 360 - d)


def move_shares(db, experiment, method):
    south = moves = big = turns = 0
    last_run, last = None, None
    # One query for the method's traced steps, run by run (not a query a run).
    for run, speed, heading, lock in db.execute(
            "SELECT s.run, s.speed, s.heading, s.lock FROM steps s JOIN runs r ON s.run = r.id "
            "WHERE r.experiment = ? AND r.method = ? ORDER BY s.run, s.step", (experiment, method)):
        if run != last_run:
            last_run, last = run, None
        if lock is not None or speed is None or speed <= 0 or heading is None:
            continue
        moves += 1
        south += heading == 180.0
        if last is not None:
            turns += 1
            big += turn(heading, last) > 60
        last = heading
    if moves == 0:
        if db.execute("SELECT 1 FROM runs WHERE experiment = ? AND method = ?",
                      (experiment, method)).fetchone() is None:
            raise UsageError(f"no runs of {method}")
        raise UsageError(f"{method}: no traced moves (run the experiment with --trace)")
    return 100.0 * south / moves, 100.0 * big / turns if turns else math.nan, moves


def load(db, experiment):
    out = {}
    for method, rate, run, world, success, steps, na, bl, smooth in db.execute(
            "SELECT method, rate, run, world_seed, success, steps, locked_no_action, "
            "locked_blocked, smoothness FROM runs WHERE experiment = ?", (experiment,)):
        out.setdefault(method, {})[(rate, run)] = {
            "world_seed": world, "success": bool(success), "steps": steps,
            "locked": 100.0 * (na + bl) / steps, "smooth": smooth}
    return out


def main(argv):
    if len(argv) != 1 or argv[0] in ("-h", "--help"):
        print(__doc__)
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    try:
        db = open_database(argv[0])
        experiment = choose_experiment(db, argv[0], None)
        runs = load(db, experiment)
        for a, b in PAIRS:
            for m in (a, b):
                if m not in runs:
                    raise UsageError(f"{argv[0]}: no runs of {m} (benchmarks/configs/artefacts.json)")
        print("| method | moves | heading 180 % | turns > 60° % | smoothness ° | success % "
              "| steps (all runs) | locked % |\n|---|---:|---:|---:|---:|---:|---:|---:|")
        for a, b in PAIRS:
            for m in (a, b):
                south, big, moves = move_shares(db, experiment, m)
                rows = list(runs[m].values())
                smooth = [r["smooth"] for r in rows if r["smooth"] is not None]
                print(f"| `{m}` | {moves} | {south:.1f} | {big:.1f} | "
                      f"{sum(smooth) / len(smooth):.1f} | "
                      f"{100 * sum(r['success'] for r in rows) / len(rows):.1f} | "
                      f"{sum(r['steps'] for r in rows) / len(rows):.1f} | "
                      f"{sum(r['locked'] for r in rows) / len(rows):.2f} |")
        print("\nPaired, option against method (same worlds; Holm over the three pairs of a "
              "measure):\n")
        print("| option − method | steps: mean Δ, Holm p | locked %: mean Δ, Holm p "
              "| smoothness: mean Δ, Holm p | success: method only / option only, Holm p |"
              "\n|---|---|---|---|---|")
        cells = {k: [] for k in ("steps", "locked", "smooth", "success")}
        for a, b in PAIRS:
            for key in ("steps", "locked", "smooth"):
                ok = {k: r for k, r in runs[a].items() if r[key] is not None}
                other = {k: r for k, r in runs[b].items() if r[key] is not None}
                x, y = paired(other, ok, lambda r: r[key])
                cells[key].append((sum(x) / len(x) - sum(y) / len(y), wilcoxon(x, y)))
            x, y = paired(runs[a], runs[b], lambda r: r["success"])
            p, only_a, only_b = mcnemar(x, y)
            cells["success"].append((only_a, only_b, p))
        adjusted = {k: holm([c[-1] for c in v]) for k, v in cells.items()}
        for i, (a, b) in enumerate(PAIRS):
            out = [f"`{b}`"]
            for key in ("steps", "locked", "smooth"):
                d, _ = cells[key][i]
                out.append(f"{d:+.2f}, {fmt_p(adjusted[key][i])}")
            only_a, only_b, _ = cells["success"][i]
            out.append(f"{only_a} / {only_b}, {fmt_p(adjusted['success'][i])}")
            print("| " + " | ".join(out) + " |")
    except UsageError as e:
        print(f"artefacts: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
