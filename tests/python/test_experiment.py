"""intervote.experiment runs what `intervote experiment` runs; the readers load its tables."""

import subprocess
import sys

import pytest

import intervote

METHODS = ["median-after", "no-indiff-1"]


def timing(column):
    # Decision times are measured, so they differ from one computation to the next (the
    # store's same_result leaves them out too).
    return "_us" in column or "cpu" in column or "time" in column


def comparable(rows):
    # Row ids follow the order runs were written in, which several jobs do not fix.
    return sorted(({k: v for k, v in r.items() if not timing(k) and k not in ("id", "run_id")}
                   for r in rows), key=lambda r: (r["method"], r["rate"], r["run"],
                                                  r.get("step", 0)))


@pytest.fixture(scope="module")
def traced(tmp_path_factory):
    db = tmp_path_factory.mktemp("experiment") / "python.sqlite"
    result = intervote.experiment(db, runs=3, methods=METHODS, rates=[10], seed=4, trace=True)
    return db, result


def test_summary(traced):
    db, result = traced
    assert result["computed"] == 6 and result["already_stored"] == 0
    assert [(r["method"], r["rate"], r["runs"]) for r in result["summary"]] == [
        ("median-after", 10.0, 3), ("no-indiff-1", 10.0, 3)]
    assert all(r["world"] is None for r in result["summary"])
    assert result["table"].splitlines()[0].split()[:3] == ["method", "rate", "runs"]
    # The summary's numbers are the runs' (read back independently).
    runs = intervote.read_runs(db, method="median-after", as_frame=False)
    success = 100.0 * sum(r["success"] for r in runs) / len(runs)
    assert result["summary"][0]["success_pct"] == pytest.approx(success)


def test_resumes(traced):
    db, _ = traced
    again = intervote.experiment(db, runs=3, methods=METHODS, rates=[10], seed=4)
    assert again["computed"] == 0 and again["already_stored"] == 6


def test_same_runs_as_the_program(program, traced, tmp_path):
    db, _ = traced
    other = tmp_path / "program.sqlite"
    subprocess.run([program, "experiment", "--db", str(other), "--runs", "3", "--methods",
                    ",".join(METHODS), "--rates", "10", "--seed", "4", "--trace"],
                   check=True, capture_output=True)
    assert comparable(intervote.read_runs(db, as_frame=False)) == comparable(
        intervote.read_runs(other, as_frame=False))
    assert comparable(intervote.read_steps(db, as_frame=False)) == comparable(
        intervote.read_steps(other, as_frame=False))
    mine, theirs = (intervote.read_experiments(x, as_frame=False) for x in (db, other))
    assert [(e["parameters"], e["seed"]) for e in mine] == [
        (e["parameters"], e["seed"]) for e in theirs]


def test_readers(traced):
    db, _ = traced
    runs = intervote.read_runs(db, as_frame=False)
    assert len(runs) == 6
    for column in ("method", "rate", "run", "seed", "success", "steps", "world"):
        assert column in runs[0]
    assert isinstance(runs[0]["seed"], int)  # stored as decimal text
    # The steps of each run, as many as its steps column says.
    for r in runs:
        steps = intervote.read_steps(db, r["id"], as_frame=False)
        assert len(steps) == r["steps"]
        assert [s["step"] for s in steps] == list(range(1, r["steps"] + 1))
        assert {s["method"] for s in steps} == {r["method"]}
    by_key = intervote.read_steps(db, method="no-indiff-1", rate=10, run=1, as_frame=False)
    assert by_key and all(s["run"] == 1 for s in by_key)


def test_frames(traced):
    pandas = pytest.importorskip("pandas")
    db, _ = traced
    runs = intervote.read_runs(db)
    assert isinstance(runs, pandas.DataFrame)
    assert len(runs) == 6 and "world" in runs.columns
    steps = intervote.read_steps(db)
    assert isinstance(steps, pandas.DataFrame)
    assert len(steps) == runs["steps"].sum()


def test_without_pandas(traced, monkeypatch):
    db, _ = traced
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas raises ImportError
    assert isinstance(intervote.read_runs(db), list)
    with pytest.raises(ImportError, match="needs pandas"):
        intervote.read_runs(db, as_frame=True)


def test_config_and_errors(tmp_path):
    db = tmp_path / "sweep.sqlite"
    config = {"worlds": [{"name": "short", "sim": {"step_limit": 40}},
                         {"name": "edge", "sim": {"edge": "obstacle"}}],
              "methods": ["median-before"], "rates": [5], "runs": 1}
    result = intervote.experiment(db, config)
    assert [r["world"] for r in result["summary"]] == ["short", "edge"]
    assert {r["world"] for r in intervote.read_runs(db, as_frame=False)} == {"short", "edge"}
    with pytest.raises(intervote.InputError) as e:
        intervote.experiment(db, {"runs": 0})
    assert e.value.field == "runs"
    with pytest.raises(intervote.InputError) as e:
        intervote.experiment(db, methods=["fastest"])
    assert e.value.field == "methods"
    with pytest.raises(intervote.InputError) as e:
        intervote.read_runs(tmp_path / "missing.sqlite")
    assert e.value.field.endswith("missing.sqlite")


def test_jobs_do_not_change_the_runs(traced, tmp_path):
    db, _ = traced
    other = tmp_path / "jobs.sqlite"
    result = intervote.experiment(other, runs=3, methods=METHODS, rates=[10], seed=4, jobs=2)
    assert result["computed"] == 6
    assert comparable(intervote.read_runs(other, as_frame=False)) == comparable(
        intervote.read_runs(db, as_frame=False))
