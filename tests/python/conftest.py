"""Shared by the Python module's tests: where the program and the examples are, and an exact
comparison of JSON values (ints stay ints, floats bit for bit)."""

import glob
import json
import os
import struct

import pytest

SOURCE_DIR = os.environ.get(
    "INTERVOTE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = os.path.join(SOURCE_DIR, "docs", "examples")
# Option keys of a scenario (docs/scenario-format.md), what intervote.Options takes.
OPTION_KEYS = ("method", "alternatives", "indifference", "before", "split", "fallback",
               "agenda_cap", "preference", "vote", "select", "baseline")


def scenario_examples():
    """The examples that are decision scenarios (the others are ballot files for `vote`)."""
    out = []
    for path in sorted(glob.glob(os.path.join(EXAMPLES, "*.json"))):
        with open(path) as f:
            if "domain" in json.load(f):
                out.append(path)
    return out


@pytest.fixture
def program():
    p = os.environ.get("INTERVOTE_PROGRAM", "")
    if not p:
        pytest.skip("no intervote program in this build (INTERVOTE_PROGRAM)")
    return p


def same(a, b, path="$"):
    """Asserts a == b exactly: the same types (bool, int, float, str, list, dict with the same
    keys in the same order) and floats equal bit for bit."""
    assert type(a) is type(b), f"{path}: {type(a).__name__} {a!r} vs {type(b).__name__} {b!r}"
    if isinstance(a, float):
        assert struct.pack("<d", a) == struct.pack("<d", b), f"{path}: {a!r} vs {b!r}"
    elif isinstance(a, dict):
        assert list(a) == list(b), f"{path}: keys {list(a)} vs {list(b)}"
        for k in a:
            same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), f"{path}: {len(a)} items vs {len(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f"{path}[{i}]")
    else:
        assert a == b, f"{path}: {a!r} vs {b!r}"
