#!/usr/bin/env bash
# A mission with landing sites through a real uavrouted, as a user runs it:
# the landing demo replayed and verified (CF rebuilt from scratch), the
# routes ending at sites, `uavroute terminal add|remove` with the error of
# a site in use and none free, then a restart of the server on the same
# data: the mission comes back with its sites and verifies again.
set -euo pipefail
uavrouted=$1 uavroute=$2 scenario=$3
run_timeout=120
. "$(dirname "$0")/cli_lib.sh"
# No background optimiser: the sites in use, read below, stay in use until
# the next command (a background improvement could move a UAV to a free one).
start_server --optimiser-threads 0
lines=$(wc -l < "$scenario")
run replay "$scenario" --mission landing --speed 0; want_rc 0 "replay"
has "$lines/$lines changes applied" "$work/out"; has "^verify: ok" "$work/out"
# Every route ends at a site: the table has an end column, never home.
run routes landing --json; want_rc 0 "routes"
has '"end": *"pad-' "$work/out"
if grep -q '"end": *"home"' "$work/out"; then fail "a route ends at home: $(cat "$work/out")"; fi
run terminal add landing pad-z 10 10; want_rc 0 "terminal add"; has "^version [0-9]*" "$work/out"
run terminal add landing heron 10 10; want_rc 1 "terminal add, id of a UAV"
has "terminals\[0\].id" "$work/err"
# Four UAVs, six sites (pad-z included): two free. Three sites in use
# cannot all go: the third finds no free site.
in_use=$(grep -o '"end": *"[^"]*"' <(timeout 60 "$uavroute" routes landing --json) | sed 's/.*: *"//; s/"//' | sort -u)
set -- $in_use
run terminal remove landing "$1" "$2" "$3"; want_rc 1 "terminal remove, none free"
has "ids\[2\]" "$work/err"; has "no other site is free" "$work/err"
run terminal remove landing "$1"; want_rc 0 "terminal remove, one in use"
run verify landing; want_rc 0 "verify"; has "^verify: ok" "$work/out"
run uav set-home landing heron 0 0; want_rc 1 "set-home on a landing mission"; has "home" "$work/err"
# --- a restart: the log replayed, the certificate solved again.
run routes landing --json; want_rc 0 "routes before"
before=$(grep -o '"lower_bound":[^,]*' "$work/out")
kill "$pid"; wait "$pid" 2>/dev/null || true; pid=""
start_server --optimiser-threads 0
for _ in $(seq 100); do
  run routes landing --json; [ "$rc" = 0 ] && break; sleep 0.1
done
want_rc 0 "routes after restart"
after=$(grep -o '"lower_bound":[^,]*' "$work/out")
[ "$before" = "$after" ] || fail "the bound changed across a restart: $before, then $after"
has '"end": *"pad-' "$work/out"
run verify landing; want_rc 0 "verify after restart"; has "^verify: ok" "$work/out"
echo "landing cli: all passed"
