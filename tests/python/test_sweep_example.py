"""docs/examples/python_sweep.py writes its figure, and the actions it swept are sane."""

import csv
import os
import subprocess
import sys

from conftest import EXAMPLES

SCRIPT = os.path.join(EXAMPLES, "python_sweep.py")


def test_sweep_writes_the_figure(tmp_path):
    out = tmp_path / "sweep.png"
    r = subprocess.run([sys.executable, SCRIPT, str(out), "--step", "10"], check=True,
                       capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"))
    with open(out, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert out.stat().st_size > 10000
    rows = list(csv.DictReader(r.stdout.splitlines()))
    methods = ["median-after", "one-of-result", "no-indiff-1"]
    assert [(x["method"], int(x["bearing"])) for x in rows] == [
        (m, b) for m in methods for b in range(0, 360, 10)]
    for x in rows:
        assert x["speed"] != "", "no method locks here: AvoidObstacle's own proposal survives"
        speed, heading, bearing = float(x["speed"]), float(x["heading"]), int(x["bearing"])
        assert 0 <= speed <= 3 and 0 <= heading < 360
        # The action respects the restriction: no move at speed > 0.5 within 20 degrees of the
        # obstacle's bearing.
        off = min(abs(heading - bearing) % 360, 360 - abs(heading - bearing) % 360)
        assert speed <= 0.5 or off >= 20, x
    # With the obstacle behind the agent nothing is forbidden near the goal: median-after
    # takes the median of Inertia's or TowardGoal's box (tied; the tie-break is random),
    # speed 1 at heading 45 either way.
    behind = next(x for x in rows if x["method"] == "median-after" and x["bearing"] == "220")
    assert (float(behind["speed"]), float(behind["heading"])) == (1.0, 45.0)
    assert behind["winner"] in ("Inertia", "TowardGoal")
