#!/usr/bin/env bash
# `uavroute mission create --max-uavs N`: a mission that flies at most N of
# its UAVs. The server holds the cap (read back with `routes --json`), the
# routes keep it through changes, the verification holds, and a bad cap is
# refused naming the field with no mission made.
set -euo pipefail
uavrouted=$1 uavroute=$2
. "$(dirname "$0")/cli_lib.sh"

start_server --optimiser-threads 0

cat > "$work/mission.json" <<'JSON'
{"uavs": [{"id": "a", "x": 0, "y": 0, "turn_radius": 30},
          {"id": "b", "x": 3000, "y": 0, "turn_radius": 30},
          {"id": "c", "x": 0, "y": 3000, "turn_radius": 30}],
 "destinations": [{"id": "p1", "x": 200, "y": 100}, {"id": "p2", "x": 2800, "y": 200},
                  {"id": "p3", "x": 100, "y": 2900}]}
JSON
run mission create bad --in "$work/mission.json" --max-uavs 0; want_rc 2 "max_uavs 0"
grep -q "max_uavs" "$work/err" || fail "the refusal does not name the field: $(cat "$work/err")"
run mission create capped --in "$work/mission.json" --max-uavs 1; want_rc 0 "create"
run add capped q1 2900 2900 q2 1500 1500; want_rc 0 "add"
run routes capped --json; want_rc 0 "routes"
python3 - "$work/out" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["max_uavs"] == 1, r
flying = [route["uav"] for route in r["routes"] if route["sequence"]]
assert len(flying) == 1 and r["flying"] == 1, flying
served = sorted(d for route in r["routes"] for d in route["sequence"])
assert served == ["p1", "p2", "p3", "q1", "q2"], served
PY
run verify capped; want_rc 0 "verify"
run mission list --json; want_rc 0 "list"
grep -q '"bad"' "$work/out" && fail "a refused create made a mission: $(cat "$work/out")"
echo "cap cli: ok"
