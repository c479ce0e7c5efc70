#!/usr/bin/env bash
# The CLI with a list of servers on one PostgreSQL (the test run's, from the
# `pg` fixture's state file): it follows a mission to the server holding it,
# takes UAVROUTE_SERVER as a list, and fails over when that server dies.
set -euo pipefail
uavrouted=$1 uavroute=$2 state=$3
work=$(mktemp -d)
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
run() { rc=0; timeout 60 "$uavroute" "$@" > "$work/out" 2> "$work/err" || rc=$?; }
want_rc() { [ "$rc" = "$1" ] || fail "$2: exit status $rc, expected $1; stderr: $(cat "$work/err")"; }
has() { grep -q -- "$1" "$2" || fail "'$1' not in $2: $(cat "$2")"; }

url=$(sed -n 2p "$state")
db="cli_$$_$RANDOM"
createdb=$(ls /usr/lib/postgresql/*/bin/createdb | sort -V | tail -n 1)
port=$(echo "$url" | sed -E 's#.*:([0-9]+)/.*#\1#')
"$createdb" -h 127.0.0.1 -p "$port" -U uavroute "$db"
store="${url%/*}/$db"

start() {  # NAME: a server; sets NAME_addr and NAME_pid
  "$uavrouted" --listen 127.0.0.1:0 --store "$store" --lease 1s --log-level error \
    > "$work/$1.out" &
  local pid=$!
  pids+=("$pid")
  for _ in $(seq 100); do grep -q "listening on" "$work/$1.out" 2>/dev/null && break; sleep 0.1; done
  eval "$1_addr=$(sed -n 's/^listening on //p' "$work/$1.out") $1_pid=$pid"
}
start a
start b

run --server "$a_addr" mission create m; want_rc 0 "create on A"
run --server "$a_addr" uav add m hawk 0 0 0 20; want_rc 0 "a UAV on A"
run --server "$a_addr" add m d1 100 100 d2 300 -50; want_rc 0 "add on A"
# B first in the list: the CLI follows "moved" to A.
run --server "$b_addr,$a_addr" routes m; want_rc 0 "routes via B"; has "d1" "$work/out"
UAVROUTE_SERVER="$b_addr,$a_addr" run add m d3 50 400; want_rc 0 "UAVROUTE_SERVER list"
# One server named, the other holding: followed too.
run --server "$b_addr" verify m; want_rc 0 "verify via B alone"; has "ok" "$work/out"
# A dies: the list fails over to B once A's lease has run out.
kill -9 "$a_pid"
run --server "$a_addr,$b_addr" add m d4 -200 10; want_rc 0 "add after A died"
run --server "$a_addr,$b_addr" routes m; want_rc 0 "routes after A died"
for d in d1 d2 d3 d4; do has "$d" "$work/out"; done
run --server "$a_addr,nowhere" routes m; want_rc 2 "a bad list"
echo "pg cli: ok"
