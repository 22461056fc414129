"""intervote: behaviour-based action selection by voting over continuous alternatives.

One decision on a scenario, as the `intervote decide` program prints it::

    import intervote
    result = intervote.decide({"domain": [...], "behaviors": [...]})

The library's objects for a loop of decisions (Domain, Alternative, Restriction, Behavior,
Options, ActionSelector, Decision), the grid-world experiment into SQLite (experiment) and its
reader (read_experiments, read_runs, read_steps), and the picture of a decision as SVG text
(draw). See docs/python.md.
"""

from ._intervote import (
    __version__,
    ActionSelector,
    Alternative,
    Behavior,
    Component,
    Decision,
    Domain,
    Error,
    InputError,
    LimitError,
    Options,
    Restriction,
    decide,
    draw,
    experiment,
    kinds,
)
from .results import read_experiments, read_runs, read_steps

__all__ = [
    "ActionSelector",
    "Alternative",
    "Behavior",
    "Component",
    "Decision",
    "Domain",
    "Error",
    "InputError",
    "LimitError",
    "Options",
    "Restriction",
    "decide",
    "draw",
    "experiment",
    "kinds",
    "read_experiments",
    "read_runs",
    "read_steps",
]
