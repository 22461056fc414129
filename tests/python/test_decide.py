"""intervote.decide against the program: the same dict `intervote decide FILE` prints."""

import glob
import json
import os
import pathlib
import subprocess

import pytest

import intervote
from conftest import EXAMPLES, same, scenario_examples


def test_examples_are_found():
    names = [os.path.basename(p) for p in scenario_examples()]
    # box, seam, linear, predicate, locked (and more): every kind of the examples is covered.
    for expected in ("decide-basic.json", "circular-seam.json", "linear-speed-turn.json",
                     "nonlinear-speed-tan-heading.json", "locked.json"):
        assert expected in names


@pytest.mark.parametrize("path", sorted(glob.glob(os.path.join(EXAMPLES, "*.json"))),
                         ids=os.path.basename)
def test_decide_equals_the_program(program, path):
    with open(path) as f:
        text = f.read()
    r = subprocess.run([program, "decide", path], capture_output=True, text=True)
    if r.returncode != 0:  # a ballot file: the same error, naming the same field
        assert r.returncode == 2
        with pytest.raises(intervote.InputError) as e:
            intervote.decide(text)
        assert r.stderr.strip() == "intervote: " + str(e.value)
        return
    expected = json.loads(r.stdout)
    same(intervote.decide(json.loads(text)), expected)  # a dict
    same(intervote.decide(text), expected)  # JSON text
    same(intervote.decide(pathlib.Path(path)), expected)  # a file


def test_decide_basic_by_hand():
    # docs/examples/decide-basic.json worked by hand (Inverse Borda, average ties): the ballots
    # [[0],[1,2]], [[1],[2],[0]], [[2],[1],[0]] give 1+3+3, 2.5+1+2, 2.5+2+1.
    out = intervote.decide(pathlib.Path(EXAMPLES) / "decide-basic.json")
    assert out["scores"] == [7, 5.5, 5.5]
    assert out["winner"] == 1  # tiebreak first
    assert out["action"] == {"speed": 1, "heading": 30}  # the median of Goal's box
    # GoFast's speed [1, 3] kept below 2.5; heading [40, 80] forbidden: the arc [80, 40].
    assert out["agenda"][0]["hull"] == {"speed": [1, 2.5], "heading": [80, 40]}


def test_repeated_decisions_are_identical():
    path = pathlib.Path(EXAMPLES) / "one-of-result.json"
    first = intervote.decide(path)
    for _ in range(20):
        same(intervote.decide(path), first)


def test_seed_changes_a_random_selection():
    with open(os.path.join(EXAMPLES, "one-of-result.json")) as f:
        s = json.load(f)
    actions = set()
    for seed in range(10):
        s["vote"]["seed"] = seed
        actions.add(tuple(intervote.decide(s)["action"].values()))
    assert len(actions) > 1
