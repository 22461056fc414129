"""Errors as Python exceptions that carry the field path, as the program prints them."""

import json
import os
import subprocess

import pytest

import intervote
from conftest import EXAMPLES

BASIC = os.path.join(EXAMPLES, "decide-basic.json")


def basic():
    with open(BASIC) as f:
        return json.load(f)


def test_hierarchy():
    assert issubclass(intervote.InputError, intervote.Error)
    assert issubclass(intervote.InputError, ValueError)
    assert issubclass(intervote.LimitError, intervote.Error)
    assert not issubclass(intervote.LimitError, intervote.InputError)


def test_field_of_a_proposal_outside_the_domain(program):
    s = basic()
    s["behaviors"][2]["propose"]["heading"] = [120, 400]
    with pytest.raises(intervote.InputError) as e:
        intervote.decide(s)
    assert e.value.field == "behaviors[2].propose.heading"
    assert str(e.value) == e.value.field + ": " + e.value.message
    # The program prints the same line and exits with status 2.
    r = subprocess.run([program, "decide", "-"], input=json.dumps(s), capture_output=True,
                       text=True)
    assert r.returncode == 2
    assert r.stderr.strip() == "intervote: " + str(e.value)


def test_fields_of_the_reader():
    s = basic()
    s["vote"]["ties"] = "sideways"
    with pytest.raises(intervote.InputError) as e:
        intervote.decide(s)
    assert e.value.field == "vote.ties"
    s = basic()
    s["behaviors"][0]["propose"]["sped"] = 1
    with pytest.raises(intervote.InputError) as e:
        intervote.decide(s)
    assert e.value.field == "behaviors[0].propose.sped"
    assert "unknown component" in e.value.message


def test_a_value_that_is_not_json():
    s = basic()
    s["behaviors"][0]["propose"]["speed"] = [1, object()]
    with pytest.raises(intervote.InputError) as e:
        intervote.decide(s)
    assert e.value.field == "behaviors[0].propose.speed[1]"
    with pytest.raises(intervote.InputError) as e:
        intervote.decide(42)
    assert e.value.field == "scenario"


def test_json_text_syntax():
    with pytest.raises(intervote.InputError) as e:
        intervote.decide('{"domain": [')
    assert e.value.field == "scenario"


def test_a_list_that_holds_itself():
    s = basic()
    loop = []
    loop.append(loop)
    s["behaviors"][0]["propose"]["speed"] = loop
    with pytest.raises(intervote.LimitError) as e:
        intervote.decide(s)
    assert e.value.field is None


def test_agenda_cap_is_a_limit_error():
    s = basic()
    s["agenda_cap"] = 1
    with pytest.raises(intervote.LimitError) as e:
        intervote.decide(s)
    assert "agenda" in str(e.value)


def test_objects_name_their_fields():
    d = intervote.Domain([{"name": "speed", "min": 0, "max": 3}])
    with pytest.raises(intervote.InputError) as e:
        intervote.Alternative(d, {"speed": [2, 4]})
    assert e.value.field == "propose.speed"
    with pytest.raises(intervote.InputError) as e:
        intervote.Domain([{"name": "speed", "min": 3, "max": 0}])
    assert e.value.field.startswith("domain")
    with pytest.raises(intervote.InputError) as e:
        intervote.Restriction(d, {"forbid": {"boxx": {"speed": [0, 1]}}})
    assert e.value.field == "restriction.forbid.boxx"
    with pytest.raises(intervote.InputError) as e:
        intervote.Options(vote={"rule": "borda-ish"})
    assert e.value.field == "vote.rule"
    with pytest.raises(intervote.InputError) as e:
        intervote.Options(colour="blue")
    assert e.value.field == "colour"
    selector = intervote.ActionSelector(d)
    with pytest.raises(intervote.InputError) as e:
        selector.decide([], {"speed": 5})
    assert e.value.field == "current.speed"
    with pytest.raises(intervote.InputError) as e:
        selector.decide([], [1, 2])
    assert e.value.field == "current"


def test_restrictions_of_another_domain():
    d = intervote.Domain([{"name": "speed", "min": 0, "max": 3}])
    other = intervote.Domain([{"name": "speed", "min": 0, "max": 5}])
    r = intervote.Restriction.box(other, {"speed": [0, 1]})
    b = intervote.Behavior("Slow", None, [r])
    with pytest.raises(intervote.InputError) as e:
        intervote.ActionSelector(d).decide([b])
    assert e.value.field == "behaviors[0].restrictions"
    # An equal domain made apart is the same domain.
    same = intervote.Domain([{"name": "speed", "min": 0, "max": 5}])
    slow = intervote.Behavior("Slow", intervote.Alternative(same, {"speed": [0, 3]}), [r])
    assert intervote.ActionSelector(same).decide([slow]).action == (2.0,)  # the median of [1, 3]
