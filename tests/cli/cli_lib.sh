# Sourced by the CLI tests that drive a real uavrouted: a scratch directory
# ($work) removed at exit with the server stopped, and the helpers these
# tests share. Set $uavrouted (and $uavroute for `run`) before sourcing.
work=$(mktemp -d)
pid=""
trap '[ -n "$pid" ] && kill $pid 2>/dev/null; wait 2>/dev/null || true; rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
# run ARG...: the CLI; $rc, $work/out and $work/err keep what it did
# (it may take $run_timeout seconds, 60 unless set).
run() { rc=0; timeout "${run_timeout:-60}" "$uavroute" "$@" > "$work/out" 2> "$work/err" || rc=$?; }
want_rc() { [ "$rc" = "$1" ] || fail "$2: exit status $rc, expected $1; $(cat "$work/out" "$work/err")"; }
has() { grep -q -- "$1" "$2" || fail "'$1' not in $2: $(cat "$2")"; }
# start_server [OPTION...]: uavrouted on a free loopback port over
# $work/data with OPTION...; $pid is its process, UAVROUTE_SERVER its address.
start_server() {
  "$uavrouted" --listen 127.0.0.1:0 --data "$work/data" --log-level warn --no-fsync "$@" \
    > "$work/server.out" &
  pid=$!
  for _ in $(seq 100); do grep -q "listening on" "$work/server.out" 2>/dev/null && break; sleep 0.1; done
  UAVROUTE_SERVER=$(sed -n 's/^listening on //p' "$work/server.out")
  [ -n "$UAVROUTE_SERVER" ] || fail "the server did not start: $(cat "$work/server.out")"
  export UAVROUTE_SERVER
}
