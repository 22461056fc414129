#!/usr/bin/python3
"""Markdown tables from the Google Benchmark JSON files benchmarks/run writes.

    benchmark_tables.py DIR     (reads DIR/workload.json, DIR/scaling.json, DIR/solvers.json, DIR/linear.json
                                 where present; prints markdown on standard output)

Every ratio is between two figures of the same file, so of the same run. Times are the mean
CPU time of the repetitions, in microseconds.
"""
import json
import math
import os
import sys

PRESETS = ["no-indiff-1", "no-indiff-2", "product", "median-before", "median-after",
           "one-of-result"]
STAGES = ["propose", "restrict", "summarise", "elicit", "aggregate", "select"]


def load(path):
    """run_name -> the 'mean' aggregate (or the single run when not repeated)."""
    with open(path) as f:
        doc = json.load(f)
    out = {}
    for b in doc["benchmarks"]:
        if b.get("error_occurred"):
            sys.exit(f"benchmark_tables: {b['name']}: {b.get('error_message')}")
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "mean":
            continue
        out[b.get("run_name", b["name"])] = b
    return out


def us(b):
    scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b.get("time_unit", "ns")]
    return b["cpu_time"] * scale


def workload(bm):
    base = us(bm["decide/no-indiff-1"])
    print("### Decision time on the recorded paper workload\n")
    print("| method | µs / decision | × no-indiff-1 | allocs / decision | agenda | measures | "
          "matrix µs | decision ÷ matrix |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for m in PRESETS:
        d, mm = bm[f"decide/{m}"], bm[f"measure-matrix/{m}"]
        print(f"| `{m}` | {us(d):.2f} | {us(d) / base:.2f} | {d['allocs']:.1f} | "
              f"{d['agenda']:.2f} | {mm['measures']:.1f} | {us(mm):.2f} | "
              f"{us(d) / us(mm):.1f} |")
    print("\n### Stages of a decision (µs; share of their sum)\n")
    print("| method | " + " | ".join(STAGES) + " | sum | decide |")
    print("|---|" + "---:|" * (len(STAGES) + 2))
    for m in PRESETS:
        t = [us(bm[f"stage/{m}/{s}"]) for s in STAGES]
        total = sum(t)
        cells = [f"{x:.2f} ({100 * x / total:.0f}%)" for x in t]
        print(f"| `{m}` | " + " | ".join(cells) +
              f" | {total:.2f} | {us(bm[f'decide/{m}']):.2f} |")
    print()


def slope(points):
    """Least-squares slope of log(time) over log(n)."""
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx


def scaling(bm):
    rows = {}
    for name, b in bm.items():
        kind, n = name.split("/")[1], int(name.split("/")[2])
        rows.setdefault(n, {})[kind] = b
    kinds = sorted({k for r in rows.values() for k in r})
    print("### Decision time over the number of behaviours (`median-after`)\n")
    print("| behaviours | " + " | ".join(f"{k} µs | {k} agenda" for k in kinds) + " |")
    print("|---:|" + "---:|---:|" * len(kinds))
    for n in sorted(rows):
        cells = []
        for k in kinds:
            b = rows[n].get(k)
            cells += [f"{us(b):.1f}", f"{b['agenda']:.1f}"] if b else ["", ""]
        print(f"| {n} | " + " | ".join(cells) + " |")
    print()
    for k in kinds:
        pts = [(n, us(rows[n][k])) for n in sorted(rows) if k in rows[n]]
        tail = [p for p in pts if p[0] >= 16]
        print(f"- `{k}`: time ∝ n^{slope(pts):.2f} over 2–{pts[-1][0]}"
              + (f", n^{slope(tail):.2f} from 16 on" if len(tail) >= 2 else "") + ".")
    print()


def solvers(bm):
    print("### Restriction kinds\n")
    print("| benchmark | µs | × box | counters |")
    print("|---|---:|---:|---|")
    for n, b in bm.items():
        parts = n.split("/")
        base = ("apply+hull/" + parts[1] + "/box" if n.startswith("apply") else
                "decide/" + parts[1] + "/sector/box" if n.startswith("decide") else None)
        ratio = f"{us(b) / us(bm[base]):.1f}" if base in bm else ""
        extra = ", ".join(f"{k} {b[k]:.4g}" for k in ("allocs", "agenda", "vertices") if k in b)
        print(f"| `{n}` | {us(b):.2f} | {ratio} | {extra} |")
    print()


def linear(bm):
    print("### Linear restrictions and polygons as convex parts\n")
    print("| benchmark | µs | × box | allocs | allocs × box | agenda |")
    print("|---|---:|---:|---:|---:|---:|")
    for n, b in bm.items():
        parts = n.split("/")
        base = bm.get("decide/" + parts[1] + "/sector/box") if n.startswith("decide") else None
        ratio = f"{us(b) / us(base):.1f}" if base else ""
        aratio = f"{b['allocs'] / base['allocs']:.1f}" if base and "allocs" in b else ""
        agenda = f"{b['agenda']:.4g}" if "agenda" in b else ""
        print(f"| `{n}` | {us(b):.2f} | {ratio} | {b.get('allocs', 0):.4g} | {aratio} | {agenda} |")
    print()


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    d = sys.argv[1]
    found = False
    for name, fn in (("workload", workload), ("scaling", scaling), ("solvers", solvers),
                     ("linear", linear)):
        path = os.path.join(d, name + ".json")
        if os.path.exists(path):
            fn(load(path))
            found = True
    if not found:
        sys.exit(f"benchmark_tables: no workload.json, scaling.json, solvers.json or linear.json "
                 f"in {d}")


if __name__ == "__main__":
    main()
