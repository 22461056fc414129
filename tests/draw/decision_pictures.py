#!/usr/bin/python3
"""`decide --regions` and `decide --svg` on every scenario of docs/examples, checked against the
decision's JSON.

usage: decision_pictures.py INTERVOTE EXAMPLES WORKDIR

For each example (the vote-*.json ballot files are not scenarios):
- --regions: every agenda entry has a "region" of its "kind"; its boxes, cells, parts or
  polygons lie within the entry's hull on the linear components, and reach its bounds; a kept
  polygon's hole is some piece's hole (polygon-hole.json: Wander's alternative covers it);
- --svg (over more than two components with --plane speed,heading): the file parses as XML;
  one piece per agenda entry, in order, from the entry's behaviour; the winner's outline iff
  there is a winner, on its entry; one restriction shape per restriction; every behaviour named
  in the legend; the action marker where the plot's stated mapping puts the decision's action
  (computed here from the mapping's formula), the current marker iff the scenario has a current.
And --plane refused, naming the option: missing over three components, unknown, named twice.
Exits 1 listing every failure.
"""

import json
import math
import pathlib
import subprocess
import sys
import xml.etree.ElementTree as ET

SVG = "{http://www.w3.org/2000/svg}"
FAILURES = []


def fail(what):
    FAILURES.append(what)


def run(intervote, *args):
    return subprocess.run([intervote, *args], capture_output=True, text=True, timeout=120)


def expected_position(plot, domain, point):
    """The picture's coordinates of a point, from the plot's data-* mapping."""
    comps = {c["name"]: c for c in domain}
    cx, cy, r = (float(plot.get(k)) for k in ("data-cx", "data-cy", "data-r"))
    u, v = plot.get("data-u"), plot.get("data-v")
    if plot.get("data-mapping") == "polar":
        a = plot.get("data-angle")
        s = v if a == u else u
        ca, cs = comps[a], comps[s]
        theta = 2 * math.pi * (point[a] - ca["min"]) / (ca["max"] - ca["min"])
        rho = r * (point[s] - cs["min"]) / (cs["max"] - cs["min"])
        return cx + rho * math.sin(theta), cy - rho * math.cos(theta)
    cu, cv = comps[u], comps[v]
    return (cx - r + 2 * r * (point[u] - cu["min"]) / (cu["max"] - cu["min"]),
            cy + r - 2 * r * (point[v] - cv["min"]) / (cv["max"] - cv["min"]))


def check_region(name, entry, domain):
    region = entry.get("region")
    if region is None:
        return fail(f"{name}: agenda entry {entry['id']} has no region")
    if region["kind"] != entry["kind"]:
        fail(f"{name}: entry {entry['id']}: region kind {region['kind']} != {entry['kind']}")
    boxes = []
    for b in region.get("boxes", []):
        boxes.append(b)
    for c in region.get("cells", []):
        boxes.append(c["box"])
        if not isinstance(c["inside"], bool):
            fail(f"{name}: entry {entry['id']}: a cell's inside is not a boolean")
    for p in region.get("parts", []):
        boxes.append(p["box"])
        for h in p["halfspaces"]:
            if set(h) != {"a", "le"} or not h["a"]:
                fail(f"{name}: entry {entry['id']}: a half-space reads {h}")
    over = region.get("over", [])
    for p in region.get("polygons", []):
        if len(p["outer"]) < 3:
            fail(f"{name}: entry {entry['id']}: a polygon of fewer than 3 vertices")
        b = {k: v for k, v in p["rest"].items()}
        for axis in (0, 1):
            vals = [x[axis] for x in p["outer"]]
            b[over[axis]] = [min(vals), max(vals)]
        boxes.append(b)
    if not boxes and not region.get("segments"):
        fail(f"{name}: entry {entry['id']}: an empty region")
    # On linear components the hull is the smallest interval over the region's parts (a
    # polytope's parts may reach past it, cut by their facets: only containment then).
    for comp in domain:
        if comp.get("circular") or not boxes:
            continue
        n = comp["name"]
        lo = min(b[n][0] for b in boxes if n in b)
        hi = max(b[n][1] for b in boxes if n in b)
        h = entry["hull"][n]
        if region["kind"] == "polytope":
            if lo > h[0] + 1e-9 or hi < h[1] - 1e-9:
                fail(f"{name}: entry {entry['id']}: parts [{lo}, {hi}] miss hull {h} on {n}")
        elif abs(lo - h[0]) > 1e-9 or abs(hi - h[1]) > 1e-9:
            fail(f"{name}: entry {entry['id']}: region spans [{lo}, {hi}], hull {h} on {n}")


def check_picture(name, scenario, decision, svg_path):
    try:
        root = ET.parse(svg_path).getroot()
    except ET.ParseError as e:
        return fail(f"{name}: the SVG does not parse: {e}")
    if root.tag != SVG + "svg":
        return fail(f"{name}: the root is {root.tag}")
    plot = root.find(f".//{SVG}g[@class='plot']")
    if plot is None:
        return fail(f"{name}: no plot group")
    paths = plot.iter(SVG + "path")
    by_class = {}
    for p in paths:
        by_class.setdefault(p.get("class"), []).append(p)
    pieces = by_class.get("piece", [])
    agenda = decision["agenda"]
    if [p.get("data-id") for p in pieces] != [str(e["id"]) for e in agenda]:
        fail(f"{name}: pieces {[p.get('data-id') for p in pieces]} for {len(agenda)} entries")
    for p, e in zip(pieces, agenda):
        if p.get("data-from") != e["from"]:
            fail(f"{name}: piece {e['id']} from {p.get('data-from')}, entry from {e['from']}")
        if not p.get("d", "").startswith("M"):
            fail(f"{name}: piece {e['id']} has no outline")
    winners = by_class.get("winner", [])
    winner = decision.get("winner")
    if winner is None and winners:
        fail(f"{name}: a winner outline without a winner")
    if winner is not None and [w.get("data-id") for w in winners] != [str(winner)]:
        fail(f"{name}: winner outlines {[w.get('data-id') for w in winners]}, winner {winner}")
    restrictions = sum(len(b.get("restrict", [])) for b in scenario["behaviors"])
    if len(by_class.get("restriction", [])) != restrictions:
        fail(f"{name}: {len(by_class.get('restriction', []))} restriction shapes for "
             f"{restrictions} restrictions")
    legend = [t.text for t in root.iter(SVG + "text") if t.get("class") == "behavior"]
    if legend != [b["name"] for b in scenario["behaviors"]]:
        fail(f"{name}: legend {legend}")
    circles = {c.get("class"): c for c in plot.iter(SVG + "circle") if c.get("class")}
    for cls, point in (("action", decision["action"]), ("current", scenario.get("current"))):
        if point is None:
            if cls in circles:
                fail(f"{name}: a {cls} marker without a {cls} action")
            continue
        if cls not in circles:
            fail(f"{name}: no {cls} marker")
            continue
        x, y = expected_position(plot, scenario["domain"], point)
        got = float(circles[cls].get("cx")), float(circles[cls].get("cy"))
        if abs(got[0] - x) > 0.01 or abs(got[1] - y) > 0.01:
            fail(f"{name}: {cls} marker at {got}, expected ({x:.2f}, {y:.2f})")


def main():
    intervote, examples, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    work.mkdir(parents=True, exist_ok=True)
    seen = 0
    for path in sorted(examples.glob("*.json")):
        if path.name.startswith("vote-"):
            continue
        seen += 1
        scenario = json.loads(path.read_text())
        svg = work / (path.stem + ".svg")
        plane = [] if len(scenario["domain"]) == 2 else ["--plane", "speed,heading"]
        out = run(intervote, "decide", str(path), "--regions", "--svg", str(svg), *plane)
        if out.returncode != 0:
            fail(f"{path.name}: exit {out.returncode}: {out.stderr.strip()}")
            continue
        decision = json.loads(out.stdout)
        for entry in decision["agenda"]:
            check_region(path.name, entry, scenario["domain"])
        # A polygon's hole that an alternative covers whole is a hole of that piece's region.
        given = [frozenset(map(tuple, h)) for b in scenario["behaviors"]
                 for r in b.get("restrict", []) for h in r.get("keep", {}).get("polygon", {})
                 .get("holes", [])]
        found = [frozenset(map(tuple, h)) for e in decision["agenda"]
                 for p in e["region"].get("polygons", []) for h in p["holes"]]
        if given and not any(h in found for h in given):
            fail(f"{path.name}: no region has the hole {sorted(given[0])} (holes: {found})")
        check_picture(path.name, scenario, decision, svg)
    if seen < 7:
        fail(f"only {seen} scenarios in {examples}")

    three = examples / "linear-speed-turn.json"
    for args, words in ((["--svg", str(work / "x.svg")], ["--plane", "3 components"]),
                        (["--svg", str(work / "x.svg"), "--plane", "speed,foo"],
                         ["--plane", "unknown component 'foo'"]),
                        (["--svg", str(work / "x.svg"), "--plane", "speed,speed"],
                         ["--plane", "twice"]),
                        (["--svg", str(work / "x.svg"), "--plane", "speed"], ["--plane", "A,B"])):
        out = run(intervote, "decide", str(three), *args)
        if out.returncode != 2 or not all(w in out.stderr for w in words):
            fail(f"decide {' '.join(args)}: exit {out.returncode}, {out.stderr.strip()!r}")

    for f in FAILURES:
        print("FAIL:", f)
    print(f"{seen} scenarios drawn, {len(FAILURES)} failures")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
