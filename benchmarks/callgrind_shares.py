#!/usr/bin/python3
"""Where a decision's instructions go: callgrind profiles grouped by kind of work, as a markdown
table (docs/benchmarks.md, "The speed targets").

    callgrind_shares.py NAME=FILE ...

Each FILE is a callgrind profile of `ActionSelector::decide` alone, for instance

    valgrind --tool=callgrind --toggle-collect='intervote::ActionSelector::decide(*' \\
        --callgrind-out-file=median-after.cg build/release/benchmarks/intervote_bench_workload \\
        --benchmark_filter='decide/median-after$' --benchmark_min_time=0.05

Every function's own (exclusive) instructions go to the first group whose pattern matches its
name (the part before the argument list), so the shares of a column add up to 100%. The last row
is instructions per decision: all of them over the calls of `intervote::elicit` (once a decision).
"""
import re
import subprocess
import sys

# (group, pattern on the function name), first match wins.
GROUPS = [
    ("measure matrix (`preference_measure`, `component_measure`, `distance`)",
     r"preference_measure|component_measure|intervote::distance$"),
    ("ranking (`rank_by_measure`, `Ballot`)", r"rank_by_measure|Ballot::"),
    ("box algebra (`cuts`, `peel`, `difference`, `intersection`, `forbid_boxes`, `keep_boxes`)",
     r"intervote::cuts$|peel$|intervote::difference$|intervote::intersection$|forbid_boxes$|"
     r"keep_boxes$|intersect_from$|intervote::inside$|unroll$|stored$"),
    ("hulls, connected pieces, canonical order (sorts)",
     r"hull$|label_connected|intersects$|canonical_less$|insertion_sort|__sort|introsort|"
     r"median|midpoint$|nearest$"),
    ("region objects (`BoxRegion`, `shared_ptr`)", r"BoxRegion|shared_ptr|_Sp_"),
    ("copies of boxes, box lists and agenda items (`small_vector`, `memcpy`)",
     r"memmove|memcpy|memset|boost::container::|AgendaItem::AgendaItem"),
    ("the allocator (`malloc`, `free`, `operator new` / `delete`)",
     r"malloc|free$|operator new|operator delete|counted_|_int_|tcache|unlink_chunk"),
    ("the vote (`aggregate`, clones, `scores`, Inverse Borda, tie-break)",
     r"aggregate$|vote_with_clones$|scores$|InverseBorda|pick_winner|tally$|Rng::"),
    ("propose", r"propose"),
    ("select", r"select|PointSelector|Median"),
    ("the stage functions' own code (`restrict_candidates`, `summarise`, `elicit`, `decide`)",
     r"restrict_candidates$|summarise|elicit$|ActionSelector::decide$|add_box_entry$"),
]


def function_name(text):
    """The function's name without its file, library or argument list."""
    text = text.split(" [")[0]
    text = re.sub(r"^\S*?:", "", text, count=1)
    depth = 0
    for i, ch in enumerate(text):
        if ch == "<":
            depth += 1
        elif ch == ">":
            depth -= 1
        elif ch == "(" and depth == 0 and not text.startswith("(anonymous", i):
            return text[:i]
    return text


def profile(path):
    """(function name, exclusive instructions) of every function, and the decisions."""
    out = subprocess.run(["callgrind_annotate", "--threshold=100", path], capture_output=True,
                         text=True, check=True).stdout
    rows = []
    started = False
    for line in out.splitlines():
        if "file:function" in line:
            started = True
            continue
        m = re.match(r"\s*([\d,]+)\s+\(\s*[\d.]+%\)\s+(.*)", line)
        if started and m:
            rows.append((function_name(m.group(2)), int(m.group(1).replace(",", ""))))
    # Calls of intervote::elicit, from the profile's call records (names are compressed to ids).
    with open(path) as f:
        text = f.read()
    ids = re.findall(r"^c?fn=\((\d+)\) intervote::elicit\(", text, re.M)
    calls = 0
    if ids:
        for m in re.finditer(r"^cfn=\(%s\).*\ncalls=(\d+)" % ids[0], text, re.M):
            calls += int(m.group(1))
    if calls == 0:
        sys.exit(f"callgrind_shares: {path}: no call of intervote::elicit (not a decide profile?)")
    return rows, calls


def main(args):
    if not args or any("=" not in a for a in args):
        sys.exit(__doc__)
    columns = []
    for a in args:
        name, path = a.split("=", 1)
        rows, calls = profile(path)
        total = sum(n for _, n in rows)
        shares = {g: 0 for g, _ in GROUPS}
        shares["other"] = 0
        for fn, n in rows:
            group = next((g for g, pat in GROUPS if re.search(pat, fn)), "other")
            shares[group] += n
        columns.append((name, {g: 100.0 * n / total for g, n in shares.items()}, total / calls))
    print("| work | " + " | ".join(f"`{n}`" for n, _, _ in columns) + " |")
    print("|---|" + "---:|" * len(columns))
    for g in [g for g, _ in GROUPS] + ["other"]:
        print(f"| {g} | " + " | ".join(f"{s[g]:.1f}%" for _, s, _ in columns) + " |")
    print("| instructions per decision | " +
          " | ".join(f"{per:,.0f}" for _, _, per in columns) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
