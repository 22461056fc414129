"""intervote.draw and decide(regions=True) against the program's --svg and --regions."""

import json
import os
import pathlib
import subprocess
import xml.etree.ElementTree as ET

import pytest

import intervote

SOURCE = pathlib.Path(os.environ["INTERVOTE_SOURCE_DIR"])
PROGRAM = os.environ.get("INTERVOTE_PROGRAM", "")
EXAMPLE = SOURCE / "docs" / "examples" / "decide-basic.json"

needs_program = pytest.mark.skipif(not PROGRAM, reason="a build without the intervote program")


@needs_program
def test_draw_is_the_programs_svg(tmp_path):
    out = tmp_path / "d.svg"
    r = subprocess.run([PROGRAM, "decide", str(EXAMPLE), "--svg", str(out)], capture_output=True,
                       text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    text = intervote.draw(EXAMPLE)
    assert text == out.read_text()
    assert ET.fromstring(text).tag.endswith("svg")


@needs_program
def test_regions_are_the_programs():
    r = subprocess.run([PROGRAM, "decide", str(EXAMPLE), "--regions"], capture_output=True,
                       text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    ours = intervote.decide(EXAMPLE, regions=True)
    assert ours == json.loads(r.stdout)
    assert all("region" in entry for entry in ours["agenda"])
    assert all("region" not in entry for entry in intervote.decide(EXAMPLE)["agenda"])


def test_draw_errors_name_the_field():
    with pytest.raises(intervote.InputError) as e:
        intervote.draw(EXAMPLE, plane=["speed", "speed"])
    assert e.value.field == "plane"
    with pytest.raises(intervote.InputError) as e:
        intervote.draw(EXAMPLE, plane=["speed"])
    assert e.value.field == "plane"
    with pytest.raises(intervote.InputError) as e:
        intervote.draw(EXAMPLE, size=-1)
    assert e.value.field == "size"
    titled = intervote.draw(EXAMPLE, title="a decision", size=200)
    assert "a decision" in titled
