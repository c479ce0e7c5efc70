#!/usr/bin/env bash
# The geographic demo (scenarios/zurich.jsonl, a mission in WGS84) as the
# README runs it: replayed through a real uavrouted, then its live routes
# exported with `uavroute export` as GeoJSON, QGroundControl plans (one per
# UAV, and one UAV's alone) and SVG, each parsed back and checked: the
# GeoJSON's LineStrings start where routes.get's UAVs are and pass their
# stops in order, longitude first; every plan's waypoints are its UAV's
# stops; a planar mission asked for GeoJSON without --origin is refused
# naming --origin.
set -euo pipefail
uavrouted=$1 uavroute=$2 scenario=$3
run_timeout=120
. "$(dirname "$0")/cli_lib.sh"
has() { grep -q -- "$1" "$2" || fail "'$1' not in $2: $(cat "$2")"; }

# No optimiser: the routes exported are those routes.get read.
start_server --optimiser-threads 0

run replay "$scenario" --speed 0 --mission zurich; want_rc 0 "replay"
has "changes applied" "$work/out"; has "verify: ok" "$work/out"
run routes zurich --json; want_rc 0 "routes"; cp "$work/out" "$work/routes.json"
run export zurich --format geojson -o "$work/zurich.geojson"; want_rc 0 "export geojson"
run export zurich --format plan --out-dir "$work/plans"; want_rc 0 "export plans"
run export zurich --format plan --uav heron -o "$work/heron.plan"; want_rc 0 "export one plan"
run export zurich --format svg -o "$work/zurich.svg"; want_rc 0 "export svg"
has "<svg" "$work/zurich.svg"
python3 - "$work" "$scenario" <<'PY'
import glob, json, math, os, sys
work, scenario = sys.argv[1], sys.argv[2]
routes = json.load(open(os.path.join(work, "routes.json")))
assert routes["frame"] == "wgs84", routes.get("frame")
# Where the scenario last put every UAV and destination, in degrees.
at = {}
for line in open(scenario):
    p = json.loads(line)["params"]
    for x in p.get("uavs", []) + p.get("destinations", []):
        at[x["id"]] = (x["lon"], x["lat"])
    if "uav" in p:
        at[p["uav"]["id"]] = (p["uav"]["lon"], p["uav"]["lat"])
def near(a, b):  # 1e-8 degrees: about 1 mm
    return abs(a[0] - b[0]) < 1e-8 and abs(a[1] - b[1]) < 1e-8
gj = json.load(open(os.path.join(work, "zurich.geojson")))
assert gj["type"] == "FeatureCollection"
lines = {f["properties"]["uav"]: f["geometry"]["coordinates"] for f in gj["features"]
         if f["geometry"]["type"] == "LineString"}
flying = [r for r in routes["routes"] if r["sequence"]]
assert len(flying) >= 3, "the demo should keep most UAVs busy"
for r in flying:
    line = lines[r["uav"]]
    assert near(line[0], at[r["uav"]]), (r["uav"], line[0], at[r["uav"]])
    k = 0
    for c in line:
        if k < len(r["sequence"]) and near(c, at[r["sequence"][k]]):
            k += 1
    assert k == len(r["sequence"]), (r["uav"], k, len(r["sequence"]))
    for c in line:
        assert -180 <= c[0] <= 180 and -90 <= c[1] <= 90
        assert 8.3 < c[0] < 8.8 and 47.2 < c[1] < 47.5, c  # longitude first, in the area
plans = sorted(glob.glob(os.path.join(work, "plans", "*.plan")))
assert len(plans) == 5, plans
for path in plans + [os.path.join(work, "heron.plan")]:
    plan = json.load(open(path))
    assert plan["fileType"] == "Plan" and plan["mission"]["items"], path
    uav = os.path.basename(path)[:-5]
    route = next(r for r in routes["routes"] if r["uav"] == uav)
    # NAV_WAYPOINT (16) items that are stops, in order (intermediate ones
    # along the arcs lie between them).
    pts = [(i["params"][5], i["params"][4]) for i in plan["mission"]["items"] if i["command"] == 16]
    k = 0
    for p in pts:
        if k < len(route["sequence"]) and near(p, at[route["sequence"][k]]):
            k += 1
    assert k == len(route["sequence"]), (path, k, len(route["sequence"]))
print(f"geo demo: {len(flying)} routes in GeoJSON, {len(plans)} plans: ok")
PY

# A planar mission: GeoJSON needs --origin, and says so.
run replay "$(dirname "$scenario")/demo.jsonl" --speed 0 --mission flat; want_rc 0 "planar replay"
run export flat --format geojson; want_rc 2 "planar without --origin"
has "origin" "$work/err"
run export flat --format geojson --origin 47.3769,8.5417; want_rc 0 "planar with --origin"
has "FeatureCollection" "$work/out"
echo "geo demo test: ok"
