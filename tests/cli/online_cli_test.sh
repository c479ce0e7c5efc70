#!/usr/bin/env bash
# The online uavroute commands against a real uavrouted: replay the demo,
# query, verify, watch, and a named error for an unknown mission.
set -euo pipefail
uavrouted=$1 uavroute=$2 scenario=$3
data=$(mktemp -d)
out=$(mktemp)
trap 'kill $pid 2>/dev/null || true; wait $pid 2>/dev/null || true; rm -rf "$data" "$out"' EXIT
"$uavrouted" --listen 127.0.0.1:0 --data "$data" --log-level warn --no-fsync > "$out" &
pid=$!
for _ in $(seq 50); do grep -q "listening on" "$out" && break; sleep 0.1; done
server=$(sed -n 's/^listening on //p' "$out")
"$uavroute" replay "$scenario" --speed 0 --server "$server" > "$data/replay.txt"
grep -q "162/162 changes applied" "$data/replay.txt"
grep -q "^verify: ok" "$data/replay.txt"
# Outputs go to files first: grep -q on a pipe would close it early (SIGPIPE).
"$uavroute" routes demo --json --server "$server" > "$data/routes.json"
grep -q '"lower_bound"' "$data/routes.json"
"$uavroute" add demo extra 10 10 --server "$server" > "$data/add.txt"
grep -q "routes changed" "$data/add.txt"
"$uavroute" verify demo --server "$server" > "$data/verify.txt"
grep -q "^verify: ok" "$data/verify.txt"
if "$uavroute" routes ghost --server "$server" 2> "$data/err.txt"; then exit 1; fi
grep -q "no mission 'ghost'" "$data/err.txt"
("$uavroute" watch demo --count 1 --timeout 5 --server "$server" > "$data/watch.txt") &
watcher=$!
sleep 0.5
"$uavroute" remove demo extra --server "$server" > /dev/null
wait $watcher
grep -q "^version " "$data/watch.txt"
echo "online cli: 1 passed, 0 failed"
