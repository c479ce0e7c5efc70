#!/usr/bin/env bash
# The CLI's change commands on a mission created in WGS84 with the fleet's
# fields: `uav add --wgs84 --speed --max-length`, `add --wgs84 --priority`,
# `uav update --wgs84 --max-length` (the range shrinking), `uav set-home
# --wgs84`, `objective`; what the server holds afterwards is what was sent
# (read back with `routes --json`), and a planar position sent to the
# geographic mission is refused naming the field.
set -euo pipefail
uavrouted=$1 uavroute=$2
. "$(dirname "$0")/cli_lib.sh"

start_server --optimiser-threads 0

cat > "$work/mission.json" <<'JSON'
{"frame": "wgs84", "origin": {"lat": 47.3769, "lon": 8.5417},
 "uavs": [{"id": "a", "lat": 47.3769, "lon": 8.5417, "heading": 90, "turn_radius": 30}],
 "destinations": [{"id": "p1", "lat": 47.3790, "lon": 8.5450}]}
JSON
run mission create fleet --in "$work/mission.json"; want_rc 0 "create"
run uav add fleet b 47.3800 8.5300 180 20 --wgs84 --speed 2.5 --max-length 6000; want_rc 0 "uav add"
run add fleet --wgs84 --priority 7 p2 47.3745 8.5502 p3 47.3712 8.5501; want_rc 0 "add"
run uav update fleet b 47.3801 8.5301 170 --wgs84 --max-length 5000; want_rc 0 "uav update"
run uav set-home fleet a 47.3760 8.5410 45 --wgs84; want_rc 0 "uav set-home"
run objective fleet makespan; want_rc 0 "objective"
run objective fleet fastest; want_rc 2 "an unknown objective"
run add fleet q1 100 200; want_rc 2 "a planar destination on a WGS84 mission"
grep -q "destinations\[0\].x" "$work/err" || fail "the refusal does not name the field: $(cat "$work/err")"
run routes fleet --json; want_rc 0 "routes"
python3 - "$work/out" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["frame"] == "wgs84", r
assert r["objective"] == "makespan", r["objective"]
served = sorted(d for route in r["routes"] for d in route["sequence"])
left = sorted(u["id"] for u in r["unassigned"])
assert sorted(served + left) == ["p1", "p2", "p3"], (served, left)
assert all("time" in route for route in r["routes"]), r["routes"]
b = next(route for route in r["routes"] if route["uav"] == "b")
assert b["length"] <= 5000 * (1 + 1e-9), b  # within the range it reported last
assert abs(b["time"] - b["length"] / 2.5) < 1e-6 * max(1.0, b["time"]), b  # its speed
PY
echo "fleet cli: ok"
