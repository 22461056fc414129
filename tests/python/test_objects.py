"""The library's objects: decisions built from Domain, Alternative, Restriction, Behavior and
Options agree with intervote.decide on the same scenario, and with the paper's numbers."""

import concurrent.futures
import json
import os
import time

import pytest

import intervote
from conftest import OPTION_KEYS, same, scenario_examples


def from_scenario(s):
    """A scenario dict as the objects: (selector, behaviours, current)."""
    domain = intervote.Domain(s["domain"])
    behaviors = []
    for b in s["behaviors"]:
        p = b.get("propose")
        proposals = None
        if isinstance(p, list):
            proposals = [intervote.Alternative(domain, x) for x in p]
        elif p is not None:
            proposals = intervote.Alternative(domain, p)
        restrictions, soft = [], []
        for r in b.get("restrict", []):
            soft.append(r.get("soft", 0.0))
            restrictions.append(intervote.Restriction(
                domain, {k: v for k, v in r.items() if k != "soft"}))
        behaviors.append(intervote.Behavior(b["name"], proposals, restrictions, soft))
    options = intervote.Options({k: v for k, v in s.items() if k in OPTION_KEYS})
    return intervote.ActionSelector(domain, options), behaviors, s.get("current")


@pytest.mark.parametrize("path", scenario_examples(), ids=os.path.basename)
def test_objects_equal_decide_on_every_example(path):
    with open(path) as f:
        s = json.load(f)
    selector, behaviors, current = from_scenario(s)
    d = selector.decide(behaviors, current)
    same(d.to_dict(), intervote.decide(s))


def one_dimension(x_a, x_b, x_c):
    domain = intervote.Domain([intervote.Component("x", 0, 10)])
    behaviors = [intervote.Behavior(name, intervote.Alternative(domain, {"x": x}))
                 for name, x in (("M1", x_a), ("M2", x_b), ("M3", x_c))]
    return domain, behaviors


def test_the_papers_example():
    # §3.1.2 of the paper: M1 votes A > B > C, M2 B > A > C, M3 C > B > A. With A, B, C the
    # points 1, 2, 4 of one component, the distances give exactly those ballots; Inverse
    # Borda: A = 1+2+3 = 6, B = 2+1+2 = 5, C = 3+3+1 = 7, B wins.
    domain, behaviors = one_dimension(1, 2, 4)
    d = intervote.ActionSelector(domain, intervote.Options(vote={"tiebreak": "first"})).decide(
        behaviors)
    assert d.ballots == [[[0], [1], [2]], [[1], [0], [2]], [[2], [1], [0]]]
    assert d.scores == [6.0, 5.0, 7.0]
    assert d.winner == 1
    assert d.action == (2.0,)
    assert not d.locked
    # Hausdorff over the width 10: M1 measures A, B, C at 0, 1/10, 3/10.
    assert d.measures[0] == pytest.approx([0.0, 0.1, 0.3], rel=1e-12)
    assert [a["hull"] for a in d.agenda] == [((1.0, 1.0),), ((2.0, 2.0),), ((4.0, 4.0),)]
    assert [a["from"] for a in d.agenda] == ["M1", "M2", "M3"]


def test_the_papers_example_equals_decide():
    domain, behaviors = one_dimension(1, 2, 4)
    d = intervote.ActionSelector(domain).decide(behaviors)
    scenario = {"domain": [{"name": "x", "min": 0, "max": 10}],
                "behaviors": [{"name": "M1", "propose": {"x": 1}},
                              {"name": "M2", "propose": {"x": 2}},
                              {"name": "M3", "propose": {"x": 4}}]}
    same(d.to_dict(), intervote.decide(scenario))


def speed_heading():
    return intervote.Domain([{"name": "speed", "min": 0, "max": 3},
                             {"name": "heading", "min": 0, "max": 360, "circular": True}])


def test_static_constructors_equal_the_scenario_forms():
    domain = speed_heading()
    R = intervote.Restriction
    pairs = [
        (R.box(domain, {"heading": [40, 80]}), {"forbid": {"box": {"heading": [40, 80]}}}),
        (R.box(domain, {"speed": [0, 2.5]}, keep=True), {"keep": {"box": {"speed": [0, 2.5]}}}),
        (R.polygon(domain, ["speed", "heading"], [[0.5, 20], [3, 20], [3, 70], [0.5, 70]]),
         {"forbid": {"polygon": {"over": ["speed", "heading"],
                                 "points": [[0.5, 20], [3, 20], [3, 70], [0.5, 70]]}}}),
        (R.where(domain, "speed * (heading - 45) < 10", keep=True),
         {"keep": {"where": "speed * (heading - 45) < 10"}}),
        (R.linear(domain, [{"a": {"speed": 1, "heading": 0.01}, "le": 2}]),
         {"forbid": {"linear": [{"a": {"speed": 1, "heading": 0.01}, "le": 2}]}}),
    ]
    kinds = intervote.kinds()["restrictions"]
    region_kind = {"box": "box", "polygon": "polygon", "where": "nonlinear", "linear": "linear"}
    for made, spec in pairs:
        kind = next(iter(next(iter(spec.values()))))
        assert kind in kinds
        assert made.kind == region_kind[kind]
        behaviors = [
            intervote.Behavior("GoFast", intervote.Alternative(domain, {"speed": [1, 3]})),
            intervote.Behavior("Goal", intervote.Alternative(domain, {"speed": 1,
                                                                      "heading": [20, 60]})),
            intervote.Behavior("Avoid", intervote.Alternative(domain, {"heading": [100, 200]}),
                               [made]),
        ]
        options = intervote.Options(vote={"tiebreak": "first"})
        d = intervote.ActionSelector(domain, options).decide(behaviors, [1, 45])
        scenario = {
            "domain": [{"name": "speed", "min": 0, "max": 3},
                       {"name": "heading", "min": 0, "max": 360, "circular": True}],
            "current": {"speed": 1, "heading": 45},
            "behaviors": [{"name": "GoFast", "propose": {"speed": [1, 3]}},
                          {"name": "Goal", "propose": {"speed": 1, "heading": [20, 60]}},
                          {"name": "Avoid", "propose": {"heading": [100, 200]},
                           "restrict": [spec]}],
            "vote": {"tiebreak": "first"},
        }
        same(d.to_dict(), intervote.decide(scenario))


def test_admits():
    domain = speed_heading()
    r = intervote.Restriction.box(domain, {"heading": [40, 80]})
    assert not r.admits([1, 60])
    assert r.admits({"speed": 1, "heading": 100})
    assert r.admits([1, 40])  # the closure of the complement holds the boundary
    w = intervote.Restriction.where(domain, "speed < 1", keep=True)
    assert w.admits([0.5, 0]) and not w.admits([2, 0])


def test_decision_values():
    domain = speed_heading()
    avoid = intervote.Restriction.box(domain, {"heading": [40, 80]})
    behaviors = [intervote.Behavior("GoFast", intervote.Alternative(domain, {"speed": [1, 3]})),
                 intervote.Behavior("Avoid", None, [avoid])]
    d = intervote.ActionSelector(domain, intervote.Options(vote={"tiebreak": "first"})).decide(
        behaviors, {"speed": 1, "heading": 360})
    # The whole circle minus [40, 80]: the arc from 80 through the seam to 40.
    assert d.agenda[0]["hull"] == ((1.0, 3.0), (80.0, 40.0))
    assert d.winner == 0 and len(d.scores) == 1
    assert d.vetoes == [{"behavior": 1, "restriction": 0, "removed": 0}]
    speed, heading = d.action
    assert speed == 2.0
    assert heading == 240.0  # the arc's midpoint: 80 + 320 / 2
    assert isinstance(d.action, tuple)


def test_many_decisions_in_one_process():
    # What a simulation loop does: one selector, new behaviours and a seed each step.
    domain = speed_heading()
    selector = intervote.ActionSelector(domain, intervote.Options(method="one-of-result"))
    scenario = {"method": "one-of-result",
                "domain": [{"name": "speed", "min": 0, "max": 3},
                           {"name": "heading", "min": 0, "max": 360, "circular": True}]}
    n = 2000
    start = time.perf_counter()
    results = []
    for step in range(n):
        lo = (step * 7) % 300
        behaviors = [
            intervote.Behavior("GoFast", intervote.Alternative(domain, {"speed": [1, 3]})),
            intervote.Behavior("Goal", intervote.Alternative(domain, {"heading": [lo, lo + 40]})),
            intervote.Behavior("Avoid", None,
                               [intervote.Restriction.box(domain, {"speed": [2, 3],
                                                                   "heading": [lo, lo + 20]})]),
        ]
        d = selector.decide(behaviors, (1.0, 45.0), seed=step)
        results.append(d)
        speed, heading = d.action
        assert 0 <= speed <= 3 and 0 <= heading < 360
    elapsed = time.perf_counter() - start
    # Far less than a process per decision (about 7 ms each); generous for a loaded machine.
    assert elapsed < n * 2e-3, f"{n} decisions took {elapsed:.2f} s"
    # Spot checks against the scenario path, seed by seed.
    for step in (0, 1, 999, n - 1):
        lo = (step * 7) % 300
        s = dict(scenario, current={"speed": 1.0, "heading": 45.0}, vote={"seed": step},
                 behaviors=[{"name": "GoFast", "propose": {"speed": [1, 3]}},
                            {"name": "Goal", "propose": {"heading": [lo, lo + 40]}},
                            {"name": "Avoid", "restrict": [{"forbid": {"box": {
                                "speed": [2, 3], "heading": [lo, lo + 20]}}}]}])
        same(results[step].to_dict(), intervote.decide(s))


def test_threads_decide_as_one_thread():
    with open(os.path.join(os.path.dirname(scenario_examples()[0]), "one-of-result.json")) as f:
        s = json.load(f)
    selector, behaviors, current = from_scenario(s)

    def run(seed):
        return selector.decide(behaviors, current, seed).action

    alone = [run(seed) for seed in range(200)]
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        together = list(pool.map(run, range(200)))
    assert together == alone


def test_options_read_as_a_scenario():
    o = intervote.Options({"split": "whole"}, method="median-after", vote={"seed": 5})
    assert o.split == "whole" and o.seed == 5 and o.rule == "inverse-borda"
    assert intervote.Options().select == "median"
    assert intervote.Options(baseline="priority").baseline == "priority"


def test_numpy_values():
    np = pytest.importorskip("numpy")
    domain, behaviors = one_dimension(1, 2, 4)
    selector = intervote.ActionSelector(domain)
    same_action = selector.decide(behaviors, [3.0], 3).action
    assert selector.decide(behaviors, np.array([3.0]), np.uint64(3)).action == same_action
    a = intervote.Alternative(domain, {"x": np.array([np.float32(1.5), np.int64(3)])})
    assert a.box == ((1.5, 3.0),)
    with pytest.raises(intervote.InputError) as e:
        selector.decide(behaviors, np.array([[3.0]]))
    assert e.value.field == "current[0]"
