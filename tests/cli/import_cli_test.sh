#!/usr/bin/env bash
# `uavroute import` on the shipped GeoJSON and QGroundControl plan (also the
# seeds of the importers' fuzzers): every Point and MultiPoint member, ids
# from properties.id, the Feature's id, else p<n>, a LineString skipped;
# only a plan's NAV_WAYPOINT items (not its take-off or return), in order.
# A file that is neither is refused naming it.
set -euo pipefail
uavroute=$1 data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }

"$uavroute" import "$data/points.geojson" > "$work/points.json" || fail "import geojson"
"$uavroute" import "$data/survey.plan" > "$work/plan.json" || fail "import plan"
python3 - "$work" <<'PY'
import json, os, sys
work = sys.argv[1]
p = json.load(open(os.path.join(work, "points.json")))
assert p["frame"] == "wgs84", p
ids = [d["id"] for d in p["destinations"]]
assert ids == ["north-gate", "7", "p3", "p4", "p5"], ids
assert p["destinations"][0]["lat"] == 47.3769 and p["destinations"][0]["lon"] == 8.5417
q = json.load(open(os.path.join(work, "plan.json")))
assert [d["id"] for d in q["destinations"]] == ["wp1", "wp2"], q
assert (q["destinations"][1]["lat"], q["destinations"][1]["lon"]) == (47.3745, 8.5502), q
PY
printf 'not json\n' > "$work/bad.geojson"
rc=0; "$uavroute" import "$work/bad.geojson" > /dev/null 2> "$work/err" || rc=$?
[ "$rc" != 0 ] || fail "a broken file was imported"
grep -q "bad.geojson" "$work/err" || fail "the error does not name the file: $(cat "$work/err")"
echo "import: ok"
