"""Reading an experiment database (intervote.experiment, `intervote experiment --db`).

Every column of the tables is read as it is stored (SELECT *), so the columns a newer schema adds
appear by themselves; seeds, stored as decimal text (SQLite integers are signed 64-bit), are
returned as int. With pandas installed the readers return DataFrames, otherwise lists of dicts
(as_frame chooses).
"""

import contextlib
import json
import os
import sqlite3

from ._intervote import InputError

_APPLICATION_ID = 0x49565445  # "IVTE", PRAGMA application_id of an intervote database


def _input_error(field, message):
    e = InputError(field + ": " + message)
    e.field, e.message = field, message
    return e


def _connect(db):
    """A read-only connection, closed at the end of the with block."""
    path = os.fspath(db)
    if not os.path.isfile(path):
        raise _input_error(path, "no such file")
    con = sqlite3.connect("file:" + path + "?mode=ro", uri=True)
    try:
        app = con.execute("PRAGMA application_id").fetchone()[0]
    except sqlite3.DatabaseError as e:
        con.close()
        raise _input_error(path, "not an SQLite database (" + str(e) + ")") from None
    if app != _APPLICATION_ID:
        con.close()
        raise _input_error(path, "not an intervote results database")
    con.row_factory = sqlite3.Row
    return contextlib.closing(con)


def _is_seed(column):
    return column == "seed" or column.endswith("_seed")


def _rows(cursor):
    out = []
    for row in cursor:
        d = dict(row)
        for k, v in d.items():
            if _is_seed(k) and isinstance(v, str):
                d[k] = int(v)
        out.append(d)
    return out


def _frame(rows, columns, as_frame, reader):
    if as_frame is False:
        return rows
    try:
        import pandas
    except ImportError:
        if as_frame:
            raise ImportError(
                "intervote." + reader + "(..., as_frame=True) needs pandas "
                "(Debian: python3-pandas; pip install pandas); as_frame=False gives a list "
                "of dicts") from None
        return rows
    return pandas.DataFrame(rows, columns=columns)


def _world(parameters):
    return json.loads(parameters).get("world")


def _where(filters):
    clauses, values = [], []
    for column, value in filters:
        if value is not None:
            clauses.append(column + " = ?")
            values.append(value)
    return (" WHERE " + " AND ".join(clauses)) if clauses else "", values


def read_experiments(db, as_frame=None):
    """The experiments table: one row per experiment (a world of a sweep), its parameters
    parsed from JSON and its world's name (None for a single unnamed world)."""
    with _connect(db) as con:
        cur = con.execute("SELECT * FROM experiments ORDER BY id")
        columns = [c[0] for c in cur.description]
        rows = _rows(cur)
    for r in rows:
        r["world"] = _world(r["parameters"])
        r["parameters"] = json.loads(r["parameters"])
    return _frame(rows, columns + ["world"], as_frame, "read_experiments")


def read_runs(db, *, experiment=None, world=None, method=None, rate=None, as_frame=None):
    """The runs table (every column), with the world's name of each run's experiment, ordered
    by experiment, method, rate and run; optionally only one experiment (its id), world,
    method or rate."""
    with _connect(db) as con:
        worlds = {
            r["id"]: _world(r["parameters"])
            for r in con.execute("SELECT id, parameters FROM experiments")
        }
        where, values = _where([("experiment", experiment), ("method", method), ("rate", rate)])
        cur = con.execute(
            "SELECT * FROM runs" + where + " ORDER BY experiment, method, rate, run", values)
        columns = [c[0] for c in cur.description]
        rows = _rows(cur)
    for r in rows:
        r["world"] = worlds.get(r["experiment"])
    if world is not None:
        rows = [r for r in rows if r["world"] == world]
    return _frame(rows, columns + ["world"], as_frame, "read_runs")


def read_steps(db, run_id=None, *, experiment=None, method=None, rate=None, run=None,
               as_frame=None):
    """The steps of traced runs (`experiment(..., trace=True)`): every column of the steps
    table, its `run` (the runs table's id) as run_id, beside the run's experiment, method, rate
    and run; one run by run_id (read_runs' id) or by experiment, method, rate and run."""
    with _connect(db) as con:
        step_columns = [r["name"] for r in con.execute("PRAGMA table_info(steps)")]
        select = ", ".join("s." + c for c in step_columns if c != "run")
        where, values = _where([("r.id", run_id), ("r.experiment", experiment),
                                ("r.method", method), ("r.rate", rate), ("r.run", run)])
        cur = con.execute(
            "SELECT r.id AS run_id, r.experiment, r.method, r.rate, r.run, " + select +
            " FROM steps s JOIN runs r ON s.run = r.id" + where +
            " ORDER BY r.experiment, r.method, r.rate, r.run, s.step", values)
        columns = [c[0] for c in cur.description]
        rows = _rows(cur)
    return _frame(rows, columns, as_frame, "read_steps")
