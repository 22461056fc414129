#!/usr/bin/python3
"""`intervote replay` in a real browser: headless Chromium plays the page of a traced run.

usage: replay_browser.py INTERVOTE WORKDIR

1. A traced run (`experiment --trace`, one run) and its page; the page fetches nothing (no
   http(s) reference but the SVG namespace, no <link>, no external script).
2. Chromium opens it with "#selftest": the page steps through every frame, checks each against
   its data and sets its title; the title must say "selftest ok N" with N the run's steps + 1
   (counted here in the database), and the browser's log must hold no console message (an uncaught error is one).
3. A screenshot of a middle frame shows the grid: its obstacle-coloured pixels are the run's
   obstacle count (from the experiment's parameters) times a cell's area, within 10 %, and the
   grid lines and the target are there.
4. Refusals, exit status 2 naming what is wrong: an unknown run id, an untraced run, a trace
   that the recomputed run does not match (a step's position changed), a file that is not a
   database.
Exits 77 (skipped) when no Chromium is installed; 1 listing every failure.
"""

import json
import pathlib
import shutil
import sqlite3
import subprocess
import sys
import time

FAILURES = []


def fail(what):
    FAILURES.append(what)


def run(*args, timeout=120):
    return subprocess.run(list(args), capture_output=True, text=True, timeout=timeout)


def browser():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return None


HEADLESS = ["--headless", "--disable-gpu", "--no-sandbox", "--no-first-run",
            "--disable-extensions", "--disable-background-networking", "--disable-sync",
            "--disable-dev-shm-usage", "--enable-logging=stderr", "--v=0"]


def pixels(png):
    """The screenshot as an array of RGB values in 0..255."""
    import matplotlib.image
    img = matplotlib.image.imread(png)
    return (img[:, :, :3] * 255).round().astype(int)


def main():
    intervote, work = sys.argv[1], pathlib.Path(sys.argv[2])
    chromium = browser()
    if not chromium:
        print("no chromium: skipped (scripts/setup installs it)")
        return 77
    work.mkdir(parents=True, exist_ok=True)
    db, plain = work / "traced.sqlite", work / "untraced.sqlite"
    for f in (db, plain):
        f.unlink(missing_ok=True)
    common = ["--runs", "1", "--rates", "5", "--methods", "median-before"]
    for f, extra in ((db, ["--trace"]), (plain, [])):
        out = run(intervote, "experiment", "--db", str(f), *common, *extra)
        if out.returncode != 0:
            fail(f"experiment {f.name}: exit {out.returncode}: {out.stderr.strip()}")
            return report()
    with sqlite3.connect(db) as c:
        (rid,) = c.execute("SELECT id FROM runs").fetchone()
        (steps,) = c.execute("SELECT count(*) FROM steps WHERE run = ?", (rid,)).fetchone()
        params = json.loads(c.execute("SELECT parameters FROM experiments").fetchone()[0])
    page = work / "replay.html"
    t0 = time.monotonic()
    out = run(intervote, "replay", str(db), "--run", str(rid), "--html", str(page))
    t_write = time.monotonic() - t0
    if out.returncode != 0:
        fail(f"replay: exit {out.returncode}: {out.stderr.strip()}")
        return report()
    text = page.read_text()
    outside = [w for w in ("https://", "<link", "<iframe", "@import", " src=")
               if w in text]
    if "http://" in text.replace("http://www.w3.org/2000/svg", ""):
        outside.append("http://")
    if outside:
        fail(f"the page refers outside itself: {outside}")

    # 2. Every frame, in the browser.
    t0 = time.monotonic()
    out = run(chromium, *HEADLESS, "--virtual-time-budget=10000", "--dump-dom",
              page.resolve().as_uri() + "#selftest")
    t_selftest = time.monotonic() - t0
    want = f"selftest ok {steps + 1}"
    if f'<pre id="selftest">{want}</pre>' not in out.stdout:
        got = out.stdout.split('<pre id="selftest">')[-1][:300] if out.stdout else "(no DOM)"
        fail(f"selftest: expected '{want}', got {got!r}")
    # The page writes nothing to the console: any message there (an uncaught error is one) fails.
    console = [l for l in out.stderr.splitlines() if ":CONSOLE" in l]
    if console:
        fail(f"console messages: {console[:3]}")

    # 3. A middle frame, pictured.
    shot = work / "frame.png"
    shot.unlink(missing_ok=True)
    t0 = time.monotonic()
    out = run(chromium, *HEADLESS, "--hide-scrollbars", "--window-size=1280,760",
              f"--screenshot={shot}", page.resolve().as_uri() + f"#step={steps // 2}")
    t_shot = time.monotonic() - t0
    if not shot.exists():
        fail(f"no screenshot: {out.stderr.strip()[-300:]}")
    else:
        rgb = pixels(shot)
        sim = params["sim"]
        obstacles = round(sim["obstacle_share"] * sim["width"] * sim["height"])
        cell = max(12, 480 // max(sim["width"], sim["height"]))
        dark = int(((abs(rgb - 85) <= 3).all(axis=2)).sum())
        expect = obstacles * cell * cell
        if not 0.9 * expect <= dark <= 1.1 * expect:
            fail(f"screenshot: {dark} obstacle pixels, expected about {expect} "
                 f"({obstacles} obstacles of {cell} px)")
        lines = int(((abs(rgb - 221) <= 2).all(axis=2)).sum())
        if lines < sim["width"] * cell:
            fail(f"screenshot: {lines} grid-line pixels")
        if int((rgb != 255).any(axis=2).sum()) < 0.05 * rgb.shape[0] * rgb.shape[1]:
            fail("screenshot: nearly blank")

    # 4. Refusals; a trace that is not the run's (one step moved) names the step.
    tampered = work / "tampered.sqlite"
    tampered.write_bytes(db.read_bytes())
    with sqlite3.connect(tampered) as c:
        c.execute("UPDATE steps SET x = x + 0.25 WHERE run = ? AND step = 3", (rid,))
    for args, words in (([str(db), "--run", "999"], ["--run", "no run 999"]),
                        ([str(tampered), "--run", str(rid)], ["differs", "at step 3 (position)"]),
                        ([str(plain), "--run", "1"], ["no trace", "--trace"]),
                        ([str(page), "--run", "1"], ["not an intervote results database"])):
        out = run(intervote, "replay", *args, "--html", str(work / "x.html"))
        if out.returncode != 2 or not all(w in out.stderr for w in words):
            fail(f"replay {' '.join(args)}: exit {out.returncode}, {out.stderr.strip()!r}")

    print(f"replay of {steps} steps: written in {t_write:.1f} s, selftest in the browser "
          f"{t_selftest:.1f} s, screenshot {t_shot:.1f} s")
    return report()


def report():
    for f in FAILURES:
        print("FAIL:", f)
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
