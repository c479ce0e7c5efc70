"""The problem schema (docs/schema/problem.schema.json) against what ships
and against the parser.

1. Every shipped example validates: tests/data/problem_*.json, the
   mission.create lines of scenarios/*.jsonl, and the mission.create
   examples of docs/protocol.md that the page answers with a result; those
   it answers with an invalid-params error do not.
2. The schema and the parser agree: a set of problems, each a valid one
   with one thing wrong (or right at a limit), is judged by both, and
   `uavroute solve` must accept exactly the ones the schema accepts.

Usage: schema_test.py SOURCE_DIR UAVROUTE_CLI
"""
import copy
import glob
import json
import os
import subprocess
import sys
import tempfile

import jsonschema

SOURCE, CLI = sys.argv[1], sys.argv[2]
with open(os.path.join(SOURCE, "docs/schema/problem.schema.json")) as f:
    SCHEMA = json.load(f)
jsonschema.Draft202012Validator.check_schema(SCHEMA)
VALIDATOR = jsonschema.Draft202012Validator(SCHEMA)
failures = []


def valid(doc):
    return VALIDATOR.is_valid(doc)


def expect(doc, want, where):
    if valid(doc) != want:
        errors = "; ".join(e.message for e in VALIDATOR.iter_errors(doc))
        failures.append(f"{where}: schema says {'valid' if not want else 'invalid'}: {errors}")


# 1. Shipped examples.
examples = 0
for path in sorted(glob.glob(os.path.join(SOURCE, "tests/data/problem_*.json"))):
    with open(path) as f:
        expect(json.load(f), True, os.path.relpath(path, SOURCE))
    examples += 1
for path in sorted(glob.glob(os.path.join(SOURCE, "scenarios/*.jsonl"))):
    with open(path) as f:
        for n, line in enumerate(f, 1):
            event = json.loads(line)
            if event.get("method") == "mission.create":
                expect(event["params"], True, f"{os.path.relpath(path, SOURCE)}:{n}")
                examples += 1
with open(os.path.join(SOURCE, "docs/protocol.md")) as f:
    lines = f.read().splitlines()
pending = None
for n, line in enumerate(lines, 1):
    if line.startswith("--> "):
        try:
            request = json.loads(line[4:])
        except json.JSONDecodeError:
            request = None  # the page's examples of lines that are not JSON
        is_create = isinstance(request, dict) and request.get("method") == "mission.create"
        pending = (n, request) if is_create else None
    elif line.startswith("<-- ") and pending:
        answer = json.loads(line[4:])
        if isinstance(answer, list):
            answer = answer[0]
        where = f"docs/protocol.md:{pending[0]}"
        if "result" in answer:
            expect(pending[1]["params"], True, where)
        elif answer.get("error", {}).get("code") == -32602:
            expect(pending[1]["params"], False, where)
        examples += 1
        pending = None
# A live mission (a mission name) takes max_uavs 1 - 10,000; solve takes 0 too.
for cap, want in ((1, True), (3, True), (10000, True), (0, False), (10001, False), (2.5, False)):
    expect({"mission": "m", "uavs": [], "max_uavs": cap}, want, f"mission.create max_uavs {cap}")
expect({"uavs": [], "max_uavs": 0}, True, "solve max_uavs 0")
site = [{"id": "t", "x": 0, "y": 0}]
expect({"mission": "m", "uavs": [], "terminals": site, "max_uavs": 1}, False,
       "mission.create max_uavs with landing sites")
expect({"mission": "m", "uavs": [], "terminals": [], "max_uavs": 1}, True,
       "mission.create max_uavs with no landing sites")
expect({"uavs": [], "terminals": site, "max_uavs": 1}, True, "solve max_uavs with terminals")
if examples < 5:
    failures.append(f"only {examples} examples found: the test lost its inputs")

# 2. The schema and the parser agree, one change from a valid problem at a time.
BASE = {
    "uavs": [{"id": "u1", "x": 0, "y": 0, "heading": 0, "turn_radius": 50,
              "home": {"x": 10, "y": 0}}],
    "destinations": [{"id": "d1", "x": 500, "y": 250}, {"id": "d2", "x": -300, "y": 400}],
}


def variant(change):
    doc = copy.deepcopy(BASE)
    change(doc)
    return doc


def set_in(path, value):
    def change(doc):
        target = doc
        for key in path[:-1]:
            target = target[key]
        if value is DELETE:
            del target[path[-1]]
        else:
            target[path[-1]] = value
    return change


DELETE = object()
cases = {
    "base": variant(lambda d: None),
    "x at the limit": variant(set_in(["destinations", 0, "x"], 1e7)),
    "x over the limit": variant(set_in(["destinations", 0, "x"], 1.0000001e7)),
    "y a string": variant(set_in(["destinations", 0, "y"], "250")),
    "x missing": variant(set_in(["destinations", 0, "x"], DELETE)),
    "unknown field": variant(set_in(["destinations", 0, "weight"], 2)),
    "unknown top-level field": variant(set_in(["deadline"], 10)),
    "priority 2": variant(set_in(["destinations", 0, "priority"], 2)),
    "priority fractional": variant(set_in(["destinations", 0, "priority"], 1.5)),
    "priority negative": variant(set_in(["destinations", 0, "priority"], -1)),
    "objective makespan": variant(set_in(["objective"], "makespan")),
    "objective unknown": variant(set_in(["objective"], "fastest")),
    "speed 0": variant(set_in(["uavs", 0, "speed"], 0)),
    "speed 12.5": variant(set_in(["uavs", 0, "speed"], 12.5)),
    "max_length negative": variant(set_in(["uavs", 0, "max_length"], -1)),
    "max_length 5000": variant(set_in(["uavs", 0, "max_length"], 5000)),
    "radius 0": variant(set_in(["uavs", 0, "turn_radius"], 0)),
    "radius 0.01": variant(set_in(["uavs", 0, "turn_radius"], 0.01)),
    "radius 0.001": variant(set_in(["uavs", 0, "turn_radius"], 0.001)),
    "radius negative": variant(set_in(["uavs", 0, "turn_radius"], -1)),
    "radius too large": variant(set_in(["uavs", 0, "turn_radius"], 2e5)),
    "heading too large": variant(set_in(["uavs", 0, "heading"], 1e5)),
    "empty id": variant(set_in(["destinations", 0, "id"], "")),
    "id of 128 characters": variant(set_in(["destinations", 0, "id"], "a" * 128)),
    "id of 129 characters": variant(set_in(["destinations", 0, "id"], "a" * 129)),
    "id with a control character": variant(set_in(["destinations", 0, "id"], "a\nb")),
    "id a number": variant(set_in(["destinations", 0, "id"], 7)),
    "home without y": variant(set_in(["uavs", 0, "home", "y"], DELETE)),
    "home with a stray field": variant(set_in(["uavs", 0, "home", "z"], 1)),
    "negative fixed cost": variant(set_in(["uavs", 0, "fixed_cost"], -1)),
    "max_uavs fractional": variant(set_in(["max_uavs"], 1.5)),
    "max_uavs 1": variant(set_in(["max_uavs"], 1)),
    "uavs not an array": variant(set_in(["uavs"], {})),
}
# The same in WGS84 (docs/maps.md): lat/lon degrees, headings in degrees.
GEO = {
    "frame": "wgs84",
    "origin": {"lat": 47.3769, "lon": 8.5417},
    "uavs": [{"id": "u1", "lat": 47.38, "lon": 8.54, "heading": 90, "turn_radius": 50,
              "home": {"lat": 47.381, "lon": 8.541}}],
    "destinations": [{"id": "d1", "lat": 47.39, "lon": 8.55}, {"id": "d2", "lat": 47.37,
                                                               "lon": 8.52}],
}


def geo_variant(change):
    doc = copy.deepcopy(GEO)
    change(doc)
    return doc


def near(lat, lon):
    """Everything of GEO moved next to (lat, lon), within the 1,000 km the
    schema cannot express, so that a limit of lat or lon is what is judged."""
    def change(doc):
        doc["origin"] = {"lat": lat, "lon": lon}
        doc["uavs"][0].update(lat=lat, lon=lon)
        doc["uavs"][0]["home"] = {"lat": lat, "lon": lon}
        for d in doc["destinations"]:
            d.update(lat=lat, lon=lon)
    return change


def both(*changes):
    def change(doc):
        for c in changes:
            c(doc)
    return change


cases.update({
    "wgs84 base": geo_variant(lambda d: None),
    "wgs84 without an origin": geo_variant(set_in(["origin"], DELETE)),
    "wgs84 heading 360": geo_variant(set_in(["uavs", 0, "heading"], 360)),
    "wgs84 heading 361": geo_variant(set_in(["uavs", 0, "heading"], 361)),
    "wgs84 home heading -360": geo_variant(set_in(["uavs", 0, "home", "heading"], -360)),
    "wgs84 lat at 90": geo_variant(both(near(89.99, 0), set_in(["destinations", 0, "lat"], 90))),
    "wgs84 lat over 90": geo_variant(both(near(89.99, 0),
                                          set_in(["destinations", 0, "lat"], 90.0001))),
    "wgs84 lon at 180": geo_variant(both(near(0, 179.99), set_in(["destinations", 0, "lon"], 180))),
    "wgs84 lon under -180": geo_variant(both(near(0, -179.99),
                                             set_in(["destinations", 0, "lon"], -180.0001))),
    "wgs84 origin lat over 90": geo_variant(set_in(["origin", "lat"], 91)),
    "wgs84 origin with a stray field": geo_variant(set_in(["origin", "alt"], 400)),
    "wgs84 position in x/y": geo_variant(set_in(["destinations", 0, "x"], 10)),
    "wgs84 lon missing": geo_variant(set_in(["destinations", 0, "lon"], DELETE)),
    "wgs84 lat a string": geo_variant(set_in(["destinations", 0, "lat"], "47.39")),
    "wgs84 home in x/y": geo_variant(set_in(["uavs", 0, "home"], {"x": 0, "y": 0})),
    "plane position in lat/lon": variant(set_in(["destinations", 0, "lat"], 47.0)),
    "plane with an origin": variant(set_in(["origin"], {"lat": 47.0, "lon": 8.0})),
    "frame plane": variant(set_in(["frame"], "plane")),
    "frame unknown": variant(set_in(["frame"], "utm")),
})
with tempfile.TemporaryDirectory() as tmp:
    for name, doc in cases.items():
        path = os.path.join(tmp, "problem.json")
        with open(path, "w") as f:
            json.dump(doc, f)
        run = subprocess.run([CLI, "solve", "--algorithm", "mva", "--json", "-i", path],
                             capture_output=True, text=True)
        parser_ok = run.returncode == 0
        if parser_ok != valid(doc):
            failures.append(f"'{name}': the schema says {'valid' if valid(doc) else 'invalid'}, "
                            f"`uavroute solve` {'accepts' if parser_ok else 'refuses'} it "
                            f"({run.stderr.strip()[:200]})")
    if not valid(cases["base"]) or valid(cases["x over the limit"]):
        failures.append("the schema does not tell a valid problem from an invalid one")

for failure in failures:
    print("FAILED:", failure)
print(f"{examples} shipped examples, {len(cases)} parser cases: "
      f"{'ok' if not failures else str(len(failures)) + ' failures'}")
sys.exit(1 if failures else 0)
