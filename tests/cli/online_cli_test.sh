#!/usr/bin/env bash
# The online uavroute commands against a real uavrouted, as a user runs
# them: the server from --server (before or after the command) or from
# UAVROUTE_SERVER; replay (twice: the hint, then --replace); routes (and a
# mission larger than one answer), every
# change command, improve, stats, verify; watch (the state at start, its
# changes, --timeout on a missing mission, a deleted mission, a server that
# shuts down); named errors and their exit statuses.
set -euo pipefail
uavrouted=$1 uavroute=$2 scenario=$3
. "$(dirname "$0")/cli_lib.sh"
passed=0
ok() { passed=$((passed + 1)); }
wait_for() {  # PATTERN FILE: up to 10 s
  for _ in $(seq 100); do grep -q -- "$1" "$2" 2>/dev/null && return 0; sleep 0.1; done
  fail "'$1' never appeared in $2: $(cat "$2")"
}

start_server
# The first commands find the server from --server alone.
server=$UAVROUTE_SERVER
unset UAVROUTE_SERVER

# --- the server: before the command, after it, from the environment.
run --server "$server" mission list; want_rc 0 "--server before"; has "no missions on $server" "$work/out"
run mission list --server "$server"; want_rc 0 "--server after"; has "no missions on $server" "$work/out"
UAVROUTE_SERVER=$server run mission list; want_rc 0 "UAVROUTE_SERVER"; has "no missions on $server" "$work/out"
# --server wins over the environment; the environment over the default.
UAVROUTE_SERVER=127.0.0.1:1 run mission list --server "$server"; want_rc 0 "--server over env"
UAVROUTE_SERVER=127.0.0.1:1 run mission list; want_rc 1 "unreachable env server"
has "cannot connect" "$work/err"; has "127.0.0.1:1" "$work/err"; has "^hint: " "$work/err"
run --server nonsense mission list; want_rc 2 "bad --server"; has "error: --server: expected HOST:PORT" "$work/err"
ok
export UAVROUTE_SERVER=$server

# --- watch on a mission that does not exist: --timeout ends the wait.
run watch ghost --timeout 1; want_rc 1 "watch ghost"
has "waiting for mission ghost" "$work/out"; has "error: mission: no mission 'ghost' after 1 s" "$work/err"
ok

# --- replay, then again (a hint), then again with --replace.
run replay "$scenario" --speed 0; want_rc 0 "replay"
has "162/162 changes applied" "$work/out"; has "^mission demo  version [0-9]*  cost " "$work/out"
has "^verify: ok" "$work/out"
run replay "$scenario" --speed 0; want_rc 1 "replay again"
has "error: mission: 'demo' already exists" "$work/err"; has "^hint: .*--replace" "$work/err"
run replay "$scenario" --speed 0 --replace; want_rc 0 "replay --replace"
has "deleted the earlier mission demo" "$work/out"; has "^verify: ok" "$work/out"
ok

# --- routes: the table, --uavs, --json.
run routes demo; want_rc 0 "routes"
has "^uav  *stops  *length (m)  *time (s)  sequence" "$work/out"
[ "$(grep -cE '^(hawk|kite|owl|swift) ' "$work/out")" = 4 ] || fail "routes: not 4 rows: $(cat "$work/out")"
run routes demo --uavs hawk,owl; want_rc 0 "routes --uavs"
grep -qE '^(kite|swift) ' "$work/out" && fail "routes --uavs shows other UAVs: $(cat "$work/out")"
has "^hawk " "$work/out"; has "^owl " "$work/out"
run routes demo --json; want_rc 0 "routes --json"; has '"lower_bound"' "$work/out"
ok

# --- a mission larger than one answer: routes joins the pages (10,000 legs
# each) into whole routes, in flying order.
awk 'BEGIN { srand(5); printf "{\"uavs\":[{\"id\":\"u1\",\"x\":0,\"y\":0}],\"destinations\":["
  for (i = 0; i < 10050; i++) printf "%s{\"id\":\"p%d\",\"x\":%.1f,\"y\":%.1f}", (i ? "," : ""), i, rand() * 9000, rand() * 9000
  print "]}" }' > "$work/big.json"
run mission create big -i "$work/big.json"; want_rc 0 "mission create -i"
run routes big --json; want_rc 0 "routes of a paged mission"
[ "$(grep -c '"to":' "$work/out")" = 10051 ] || fail "paged routes: not 10051 legs"
grep -q '"next"' "$work/out" && fail "paged routes: a cursor left in the answer"
python3 - "$work/out" <<'PY' || fail "paged routes: legs and sequence out of step"
import json, sys
r = json.load(open(sys.argv[1]))["routes"][0]
assert len(r["sequence"]) == 10050 and len(set(r["sequence"])) == 10050
assert [leg["to"] for leg in r["legs"]] == r["sequence"] + ["home"]
PY
run routes big; want_rc 0 "routes table of a paged mission"; has "^u1  *10050 " "$work/out"
run mission delete big; want_rc 0 "mission delete big"
ok

# --- watch: the state at start, then each change (with --routes).
timeout 30 "$uavroute" watch demo --count 2 --timeout 10 --routes > "$work/watch.txt" 2>&1 &
watcher=$!
wait_for "(current state)" "$work/watch.txt"
state=$(sed -n 's/^version \([0-9]*\) .*(current state)$/\1/p' "$work/watch.txt")
grep -q "^hawk " "$work/watch.txt" || fail "watch --routes shows no routes at start"
run add demo extra 10 10 more 2000 2500; want_rc 0 "add"; has "^version [0-9]*; routes changed: " "$work/out"
run remove demo extra; want_rc 0 "remove"
wait $watcher || fail "watch --count 2 failed: $(cat "$work/watch.txt")"
first=$(grep -m1 "changed:" "$work/watch.txt" | sed 's/^version \([0-9]*\) .*/\1/')
[ "$first" = $((state + 1)) ] || fail "watch: first change is version $first after state $state"
[ "$(grep -c 'changed:' "$work/watch.txt")" = 2 ] || fail "watch: not 2 changes: $(cat "$work/watch.txt")"
ok

# --- the other changes, improve, stats, verify.
run uav add demo eagle 100 -100 -1.57 50; want_rc 0 "uav add"; has "routes changed: .*eagle" "$work/out"
run uav update demo eagle 120 80 0.5 --visited more; want_rc 0 "uav update"
run uav set-home demo eagle 0 0; want_rc 0 "uav set-home"; has "routes changed: eagle" "$work/out"
run uav remove demo eagle; want_rc 0 "uav remove"
run improve demo --budget-ms 20; want_rc 0 "improve"; has "lower bound" "$work/out"
run stats; want_rc 0 "stats"; has "^server $server: missions 1" "$work/out"
run verify demo; want_rc 0 "verify"; has "^verify: ok" "$work/out"
ok

# --- errors: named fields, exit 2 for bad input, 1 for a refusal.
run routes ghost; want_rc 1 "routes ghost"; has "error: mission: no mission 'ghost'" "$work/err"
run add demo x 1 abc; want_rc 2 "add bad y"; has "error: x.y: not a number: 'abc'" "$work/err"
run add demo x 1; want_rc 2 "add 2 words"; has "error: DESTINATION: " "$work/err"
run remove demo nope; want_rc 1 "remove unknown"; has "error: ids\[0\]: " "$work/err"
run watch demo --timeout -1; want_rc 2 "watch bad timeout"; has "error: --timeout: " "$work/err"
run routes; want_rc 2 "routes without mission"; has "error: MISSION: missing" "$work/err"
ok

# --- watch: a deleted mission, then a server that shuts down.
timeout 30 "$uavroute" watch demo --timeout 2 > "$work/watch.txt" 2> "$work/watch.err" &
watcher=$!
wait_for "(current state)" "$work/watch.txt"
run mission delete demo; want_rc 0 "mission delete"
rc=0; wait $watcher || rc=$?
[ "$rc" = 1 ] || fail "watch of a deleted mission: exit $rc"
has "mission demo was deleted" "$work/watch.txt"; has "no mission 'demo' after 2 s" "$work/watch.err"
run mission create later; want_rc 0 "mission create"
timeout 30 "$uavroute" watch later > "$work/watch.txt" 2>&1 &
watcher=$!
wait_for "(current state)" "$work/watch.txt"
kill -INT $pid; wait $pid || true; pid=""
rc=0; wait $watcher || rc=$?
[ "$rc" = 1 ] || fail "watch through a shutdown: exit $rc"
has "server $server shut down; stopped watching later" "$work/watch.txt"
grep -q '"jsonrpc"' "$work/watch.txt" && fail "watch printed raw JSON"
ok

echo "online cli: $passed passed, 0 failed"
