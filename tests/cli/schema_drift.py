#!/usr/bin/python3
"""The JSON Schemas of docs/ against the program, so the two cannot drift apart.

usage: schema_drift.py INTERVOTE DOCS CASES [--without cgal,linear,nlopt]

1. Both schemas are valid draft 2020-12 schemas.
2. Every example of DOCS/examples validates (vote-*.json against the ballot schema, the others
   against the scenario schema) and the program accepts it.
3. The names and parameters `intervote decide --help` lists (voting rules, point selectors,
   baselines, restriction kinds, from the program's registry) are the schema's, and so are the
   keys each object takes (the program lists them when it refuses an unknown key).
4. Each case of CASES (tests/cli/schema_cases.json): the schema and the program agree on it, or,
   for what a schema cannot say, the schema accepts it and the program refuses it, naming the
   field. And every value of the schema's enums of options is a scenario the program accepts.
   Scenarios go through one `decide --jsonl` process, ballot files through `vote`.

Needs Debian's python3-jsonschema (scripts/setup installs it). Exits 1 listing every failure.
"""

import copy
import json
import pathlib
import re
import subprocess
import sys

try:
    import jsonschema
except ImportError:
    sys.exit("schema_drift.py: needs python3-jsonschema (scripts/setup installs it)")

FAILURES = []


def fail(what):
    FAILURES.append(what)


def validators(docs):
    """Validators of the scenario and ballot schemas (the ballot one refers to the other)."""
    schemas = {}
    for name in ("scenario", "ballot"):
        path = docs / f"{name}.schema.json"
        schema = json.loads(path.read_text())
        jsonschema.Draft202012Validator.check_schema(schema)
        schemas[name] = (path.resolve().as_uri(), schema)
    store = {uri: schema for uri, schema in schemas.values()}
    out = {}
    for name, (uri, schema) in schemas.items():
        resolver = jsonschema.RefResolver(base_uri=uri, referrer=schema, store=store)
        out[name] = jsonschema.Draft202012Validator(schema, resolver=resolver)
    return out, {name: schema for name, (_, schema) in schemas.items()}


def valid(validator, doc):
    return next(validator.iter_errors(doc), None) is None


def help_catalogues(intervote):
    """{section title: {name: [parameter keys]}} of `intervote decide --help`."""
    text = subprocess.run([intervote, "decide", "--help"], capture_output=True, text=True,
                          check=True).stdout
    sections, current = {}, None
    keys = re.compile(r" \[((?:[a-z_]+(?: = [^,]*)?)(?:, [a-z_]+(?: = [^,]*)?)*)\]$")
    for line in text.splitlines():
        heading = re.match(r"^(Voting rules|Point selectors|Baselines|Restriction kinds)", line)
        if heading:
            current = sections.setdefault(heading.group(1), {})
        elif current is not None and re.match(r"^  [a-z-]+: ", line):
            name = line.split(":")[0].strip()
            found = keys.search(line)
            current[name] = ([k.split(" = ")[0] for k in found.group(1).split(", ")]
                             if found else [])
        elif not line.strip():
            current = None
    return sections


# Names each solver adds to the registry: absent from a build without it.
SOLVER_NAMES = {"cgal": {"polygon"}, "linear": {"linear"}, "nlopt": {"where", "consensus"}}


def check_catalogues(intervote, schema, without):
    missing = set().union(*(SOLVER_NAMES[s] for s in without)) if without else set()
    d = schema["$defs"]
    sections = help_catalogues(intervote)
    # Section -> (the schema's names, the schema's keys, the keys that are not parameters).
    expected = {
        "Voting rules": (d["vote"]["properties"]["rule"]["enum"], d["vote"]["properties"],
                         {"rule", "tiebreak", "seed", "clones"}),
        "Point selectors": (d["select"]["properties"]["method"]["enum"],
                            d["select"]["properties"], {"method"}),
        "Baselines": (d["baseline-object"]["properties"]["name"]["enum"],
                      d["baseline-object"]["properties"], {"name"}),
        "Restriction kinds": (list(d["restriction-set"]["properties"]), None, set()),
    }
    for title, (names, properties, fixed) in expected.items():
        program = sections.get(title)
        if not program:
            fail(f"--help: no section '{title}'")
            continue
        for name in sorted(set(program) - set(names)):
            fail(f"{title}: '{name}' is the program's (--help) but not in the schema"
                 + (" (see the placeholder $defs/linear)" if title == "Restriction kinds" else ""))
        for name in sorted(set(names) - set(program) - missing):
            fail(f"{title}: '{name}' is in the schema but not the program's (--help)")
        if properties is not None:
            parameters = {k for keys in program.values() for k in keys}
            if parameters | fixed != set(properties):
                fail(f"{title}: the program's parameters {sorted(parameters)} and "
                     f"{sorted(fixed)} are not the schema's keys {sorted(properties)}")
        else:  # a kind's spec keys are its object's properties
            for name, keys in program.items():
                spec = d.get(name, {})
                if keys and set(keys) != set(spec.get("properties", {})):
                    fail(f"kind '{name}': --help lists {keys}, the schema "
                         f"{sorted(spec.get('properties', {}))}")


def documents(cases, base):
    """(case, text of one line) for each case."""
    out = []
    for case in cases:
        if "text" in case:
            out.append((case, case["text"]))
            continue
        doc = case["doc"] if "doc" in case else copy.deepcopy(base)
        for key, value in case.get("with", {}).items():
            if value is None:
                doc.pop(key, None)
            else:
                doc[key] = value
        out.append((case, json.dumps(doc)))
    return out


def enum_cases(schema, base, missing):
    """An accept case for every value of every enum of the scenario's options: each name the
    schema offers, the program takes (with a current action, which some of them need)."""
    d = schema["$defs"]
    where = [(None, schema["properties"])] + [
        (key, d[key]["properties"]) for key in ("preference", "vote", "select")]
    out = []
    for parent, properties in where:
        for key, spec in properties.items():
            for value in spec.get("enum", []):
                if value in missing:
                    continue
                doc = copy.deepcopy(base)
                doc["current"] = {"speed": 1, "heading": 0}
                if parent is None:
                    doc[key] = value
                else:
                    doc[parent] = {key: value}
                out.append(({"accept": f"{parent or ''}.{key}: {value}"}, json.dumps(doc)))
    for value in d["baseline"]["anyOf"][0]["enum"]:
        out.append(({"accept": f"baseline: {value}"}, json.dumps({**base, "baseline": value})))
    return out


PROBE = "zz-probe"


def key_probes(base, without):
    """(schema path, document with the key PROBE in one object of it): the program's refusal
    lists the keys that object takes, to compare with the schema's properties."""
    def with_restriction(r):
        return {**base, "behaviors": [{"name": "A", "restrict": [r]}]}
    triangle = {"over": ["speed", "heading"], "points": [[0, 0], [3, 0], [0, 90]]}
    probes = [
        ((), {**base, PROBE: 1}),
        (("$defs", "component"), {**base, "domain": [{**base["domain"][0], PROBE: 1}]}),
        (("$defs", "behavior"), {**base, "behaviors": [{"name": "A", PROBE: 1}]}),
        (("$defs", "restriction"), with_restriction({"keep": {"box": {}}, PROBE: 1})),
        (("$defs", "preference"), {**base, "preference": {PROBE: 1}}),
        (("$defs", "vote"), {**base, "vote": {PROBE: 1}}),
        (("$defs", "select"), {**base, "select": {PROBE: 1}}),
        (("$defs", "baseline-object"), {**base, "baseline": {"name": "fusion", PROBE: 1}}),
    ]
    if "cgal" not in without:
        probes.append((("$defs", "polygon"),
                       with_restriction({"keep": {"polygon": {**triangle, PROBE: 1}}})))
    if "linear" not in without:
        probes.append((("$defs", "linear", "items"),
                       with_restriction({"keep": {"linear": [{"a": {"speed": 1}, "le": 1,
                                                              PROBE: 1}]}})))
    return probes


def check_keys(what, schema, path, message):
    """The keys the program's message lists against the schema object at `path`."""
    found = re.search(r"unknown key \(expected one of: (.*)\)$", message or "")
    node = schema
    for p in path:
        node = node[p]
    if not found:
        fail(f"{what}: the program did not refuse the key {PROBE}: {message}")
    elif set(found.group(1).split(", ")) != set(node["properties"]):
        fail(f"{what}: the program takes the keys {found.group(1)}, the schema "
             f"{', '.join(node['properties'])}")


def expectation(case):
    for kind in ("accept", "reject", "beyond"):
        if kind in case:
            return kind, case[kind]
    raise ValueError(f"a case without accept, reject or beyond: {case}")


def judge(name, case, text, validator, refused_field):
    """Checks one case: refused_field is None when the program accepted it."""
    kind, note = expectation(case)
    by_schema = valid(validator, json.loads(text))
    want_schema = kind != "reject"
    want_field = None if kind == "accept" else case.get("field")
    if by_schema != want_schema:
        fail(f"{name} '{note}': the schema {'accepts' if by_schema else 'refuses'} it: {text}")
    if (refused_field is None) != (kind == "accept"):
        fail(f"{name} '{note}': the program {'accepts' if refused_field is None else 'refuses'} "
             f"it ({refused_field}): {text}")
    elif want_field is not None and refused_field != want_field:
        fail(f"{name} '{note}': the program names '{refused_field}', not '{want_field}'")


def main():
    args = sys.argv[1:]
    without = set()
    if "--without" in args:
        at = args.index("--without")
        without = {s for s in args[at + 1].split(",") if s}
        del args[at:at + 2]
    intervote, docs, cases_path = args[0], pathlib.Path(args[1]), pathlib.Path(args[2])
    v, schemas = validators(docs)
    cases = json.loads(cases_path.read_text())

    def runnable(case):
        return case.get("needs") not in without

    # Scenarios: the examples, then the cases, one line each through one `decide --jsonl`.
    lines = []
    for path in sorted((docs / "examples").glob("*.json")):
        if path.name.startswith("vote-"):
            continue
        doc = json.loads(path.read_text())
        if not valid(v["scenario"], doc):
            fail(f"examples/{path.name}: {next(v['scenario'].iter_errors(doc)).message}")
        needs = "nlopt" if '"where"' in path.read_text() else None
        if needs not in without:
            lines.append((f"examples/{path.name}", {"accept": path.name}, json.dumps(doc)))
    for case, text in documents(cases["scenario"], cases["scenario_base"]):
        if runnable(case):
            lines.append(("scenario", case, text))
    missing = set().union(*(SOLVER_NAMES[s] for s in without)) if without else set()
    for case, text in enum_cases(schemas["scenario"], cases["scenario_base"], missing):
        lines.append(("enum", case, text))
    probes = key_probes(cases["scenario_base"], without)
    texts = [text for _, _, text in lines] + [json.dumps(doc) for _, doc in probes]
    stream = subprocess.run([intervote, "decide", "--jsonl", "-"],
                            input="\n".join(texts) + "\n", capture_output=True, text=True)
    results = stream.stdout.splitlines()
    if len(results) != len(texts):
        sys.exit(f"decide --jsonl gave {len(results)} lines for {len(texts)}: {stream.stderr}")
    for (path, _), result in zip(probes, results[len(lines):]):
        message = json.loads(result).get("error", {}).get("message")
        check_keys("scenario " + "/".join(path or ["(root)"]), schemas["scenario"], path, message)
    for (name, case, text), result in zip(lines, results):
        out = json.loads(result)
        refused = out["error"].get("field", "(a limit)") if "error" in out else None
        judge(name, case, text, v["scenario"], refused)

    # Ballot files: the examples, then the cases, one `vote` each.
    ballots = [(f"examples/{p.name}", {"accept": p.name}, p.read_text())
               for p in sorted((docs / "examples").glob("vote-*.json"))]
    ballots += [("ballot", c, t) for c, t in documents(cases["ballot"], cases["ballot_base"])]
    for name, case, text in ballots:
        r = subprocess.run([intervote, "vote", "-"], input=text, capture_output=True, text=True)
        refused = None
        if r.returncode != 0:
            refused = r.stderr.removeprefix("intervote: ").split(": ")[0]
        judge(name, case, text, v["ballot"], refused)

    r = subprocess.run([intervote, "vote", "-"], capture_output=True, text=True,
                       input=json.dumps({**cases["ballot_base"], PROBE: 1}))
    check_keys("ballot (root)", schemas["ballot"], (), r.stderr.strip())
    check_catalogues(intervote, schemas["scenario"], without)
    for f in FAILURES:
        print(f"schema drift: {f}", file=sys.stderr)
    print(f"schema_drift.py: {len(lines)} scenarios, {len(ballots)} ballot files, "
          f"{len(FAILURES)} failures")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
