"""The paired statistics (benchmarks/paired_stats.py) against values computed by hand, and
benchmarks/findings.py and plot_workload.py on real, small results of the program."""

import csv
import os
import sqlite3
import subprocess
import sys

import pytest

SOURCE = os.environ["INTERVOTE_SOURCE_DIR"]
PROGRAM = os.environ.get("INTERVOTE_PROGRAM", "")
sys.path.insert(0, os.path.join(SOURCE, "benchmarks"))
import paired_stats as ps  # noqa: E402

PYTHON = "/usr/bin/python3"


def test_holm_by_hand():
    # Sorted 0.01, 0.03, 0.04: 3 x 0.01 = 0.03; 2 x 0.03 = 0.06; 1 x 0.04 = 0.04 -> 0.06 (monotone).
    assert ps.holm([0.01, 0.04, 0.03]) == pytest.approx([0.03, 0.06, 0.06])
    assert ps.holm([0.5, 0.9]) == pytest.approx([1.0, 1.0])


def test_mcnemar_by_hand():
    # Three discordant pairs, all one way: two-sided binomial p = 2 / 2^3.
    p, only_x, only_y = ps.mcnemar([True, True, True, False, True], [False] * 4 + [True])
    assert (only_x, only_y) == (3, 0)
    assert p == pytest.approx(0.25)
    assert ps.mcnemar([True, False], [True, False])[0] == 1.0


def test_wilcoxon_and_kendall_exact_small_cases():
    # Five positive differences: the exact two-sided signed-rank p is 2 / 2^5.
    assert ps.wilcoxon([2, 3, 4, 5, 6], [1, 1, 1, 1, 1]) == pytest.approx(0.0625)
    assert ps.wilcoxon([1, 2], [1, 2]) == 1.0
    # Three values falling with the rate: tau -1, exact two-sided p 2/6.
    tau, p = ps.kendall([5, 10, 15], [3, 2, 1])
    assert tau == pytest.approx(-1)
    assert p == pytest.approx(1 / 3)


def test_censored_steps_by_hand():
    # Arrivals at 10, 20, 30 of five runs (two reach the limit 200): survival 0.8, 0.6, 0.4.
    assert ps.km_median([10, 20, 30, 200, 200], [True, True, True, False, False]) == 30
    assert ps.km_median([10, 200, 200], [True, False, False]) is None
    assert ps.restricted_mean([10, 200]) == 105


def test_paired_refuses_different_worlds():
    a = {(5, 0): {"world_seed": "1", "v": 1}, (5, 1): {"world_seed": "2", "v": 2}}
    b = {(5, 0): {"world_seed": "1", "v": 3}, (10, 0): {"world_seed": "3", "v": 4}}
    assert ps.paired(a, b, lambda r: r["v"]) == ([1], [3])
    b[(5, 0)]["world_seed"] = "9"
    with pytest.raises(ps.WorldMismatch):
        ps.paired(a, b, lambda r: r["v"])


needs_program = pytest.mark.skipif(not PROGRAM, reason="a build without the intervote program")


def run(*args):
    return subprocess.run(list(args), capture_output=True, text=True, timeout=300)


@needs_program
def test_findings_on_a_small_sweep(tmp_path):
    config = tmp_path / "sweep.json"
    config.write_text('{"worlds": [{"name": "plain"}, {"name": "torus", "sim": {"edge": "wrap", '
                      '"placement": "centre"}}], "runs": 4, "rates": [5, 25]}')
    db = tmp_path / "r.sqlite"
    r = run(PROGRAM, "experiment", str(config), "--db", str(db), "--jobs", "2")
    assert r.returncode == 0, r.stderr
    script = os.path.join(SOURCE, "benchmarks", "findings.py")
    full = run(PYTHON, script, str(db), "--world", "torus", "--success")
    assert full.returncode == 0, full.stderr
    assert full.stdout.count("### ") == 4
    for heading in ("### 1.", "### 2.", "### 3.", "### 4."):
        line = next(l for l in full.stdout.splitlines() if l.startswith(heading))
        assert any(v in line for v in ("**confirmed**", "**partly**", "**refuted**")), line
    assert "McNemar" in full.stdout and "KM median" in full.stdout
    sens = run(PYTHON, script, str(db), "--sensitivity")
    assert sens.returncode == 0, sens.stderr
    rows = [l for l in sens.stdout.splitlines() if l.startswith("| plain") or l.startswith("| torus")]
    assert len(rows) == 2
    # An unpaired file (one run's world seed changed) is refused, naming the run.
    con = sqlite3.connect(db)
    con.execute("UPDATE runs SET world_seed = '1' WHERE method = 'product' AND run = 2 AND rate = 5")
    con.commit()
    con.close()
    bad = run(PYTHON, script, str(db), "--world", "plain")
    assert bad.returncode == 2
    assert "rate 5, run 2: different world seeds" in bad.stderr


@needs_program
def test_plot_workload(tmp_path):
    csv_path = tmp_path / "w.csv"
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["situation", "method", "agenda", "cpu_us"])
        for s in range(20):
            w.writerow([s, "median-before", 3, 10 + s])
            w.writerow([s, "no-indiff-1", 2, 5 + s])  # 5 µs less on every situation
    r = run(PYTHON, os.path.join(SOURCE, "benchmarks", "plot_workload.py"), str(csv_path),
            str(tmp_path / "out"))
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "out" / "fixed_workload.png").stat().st_size > 0
    line = next(l for l in r.stdout.splitlines() if l.startswith("| `no-indiff-1`"))
    cells = [c.strip() for c in line.split("|")]
    assert cells[4] == "14.50" and cells[6] == "-5.00"  # median of 5..24, the paired difference


@needs_program
def test_artefacts_both_ways(tmp_path):
    db = tmp_path / "a.sqlite"
    r = run(PROGRAM, "experiment", os.path.join(SOURCE, "benchmarks", "configs", "artefacts.json"),
            "--db", str(db), "--runs", "2", "--rates", "5,25", "--trace", "--jobs", "2")
    assert r.returncode == 0, r.stderr
    out = run(PYTHON, os.path.join(SOURCE, "benchmarks", "artefacts.py"), str(db))
    assert out.returncode == 0, out.stderr
    first, paired_rows = out.stdout.split("Paired")
    rows = {l.split("|")[1].strip(): [c.strip() for c in l.split("|")[2:-1]]
            for l in first.splitlines() if l.startswith("| `")}
    # With the option no median heads south for want of a heading: a whole-circle median takes
    # the current heading (180 only when the current heading is 180).
    assert float(rows["`median-after/circle-current`"][1]) <= float(rows["`median-after`"][1])
    assert len(rows) == 6
    assert sum(1 for l in paired_rows.splitlines() if l.startswith("| `")) == 3
    bad = run(PYTHON, os.path.join(SOURCE, "benchmarks", "artefacts.py"), str(tmp_path / "none"))
    assert bad.returncode == 2
