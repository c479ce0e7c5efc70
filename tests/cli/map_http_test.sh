#!/usr/bin/env bash
# The live map's HTTP side (`uavrouted --http`) with a token file: the page
# and its files answer only with the token (as ?token= or as
# "Authorization: Bearer"), anything but GET is refused, an unknown path is
# 404, and a keep-alive connection answers a second request after the
# first; the metrics endpoint, which shares the HTTP connection code, asks
# for the same token.
set -euo pipefail
uavrouted=$1
work=$(mktemp -d)
pid=""
trap '[ -n "$pid" ] && kill $pid 2>/dev/null; wait 2>/dev/null || true; rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
token=map-test-token-0123456789abcdef
printf '%s\n' "$token" > "$work/tokens"
chmod 600 "$work/tokens"
"$uavrouted" --listen 127.0.0.1:0 --http 127.0.0.1:0 --metrics 127.0.0.1:0 \
  --token-file "$work/tokens" --data "$work/data" --log-level warn --no-fsync \
  --optimiser-threads 0 > "$work/server.out" 2> "$work/server.err" &
pid=$!
for _ in $(seq 100); do grep -q "map on" "$work/server.out" 2>/dev/null && break; sleep 0.1; done
map=$(sed -n 's|^map on http://\([^/]*\)/$|\1|p' "$work/server.out")
metrics=$(sed -n 's|^metrics on http://\([^/]*\)/metrics$|\1|p' "$work/server.out")
[ -n "$map" ] && [ -n "$metrics" ] || fail "no addresses: $(cat "$work/server.out" "$work/server.err")"
code() { curl -s -o "$work/body" -w '%{http_code}' "$@"; }
[ "$(code "http://$map/")" = 401 ] || fail "the page without a token"
[ "$(code "http://$map/?token=wrong")" = 401 ] || fail "the page with a wrong token"
[ "$(code "http://$map/?mission=a&token=$token")" = 200 ] || fail "the page with ?token="
grep -q "<html" "$work/body" || fail "the page is not HTML"
[ "$(code -H "Authorization: Bearer $token" "http://$map/")" = 200 ] || fail "Bearer"
[ "$(code -H "Authorization: Bearer $token" "http://$map/nothing-here")" = 404 ] || fail "404"
[ "$(code -X POST -H "Authorization: Bearer $token" "http://$map/")" = 405 ] || fail "POST"
# Two requests on one keep-alive connection: both answered.
n=$(curl -s -o /dev/null -w '%{http_code}\n' -H "Authorization: Bearer $token" \
  "http://$map/" "http://$map/" | grep -c '^200$')
[ "$n" = 2 ] || fail "keep-alive: $n of 2 answered"
[ "$(code "http://$metrics/metrics")" = 401 ] || fail "metrics without a token"
[ "$(code -H "Authorization: Bearer $token" "http://$metrics/metrics")" = 200 ] || fail "metrics"
grep -q "^# TYPE" "$work/body" || fail "metrics are not the Prometheus text format"
echo "map http: ok"
