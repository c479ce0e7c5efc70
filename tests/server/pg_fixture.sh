#!/usr/bin/env bash
# The PostgreSQL server of the test run: `start STATE` makes a private
# server in a new temporary directory (scripts/pg-setup local, fsync off)
# and writes that directory and its URL to STATE, one a line; `stop STATE`
# stops it and removes the directory.
set -euo pipefail
setup="$(dirname "$0")/../../scripts/pg-setup"
case $1 in
  start)
    dir=$(mktemp -d -t uavroute-pg.XXXXXX)
    chmod 755 "$dir"
    url=$(bash "$setup" local "$dir/pg" --fast)
    printf '%s\n%s\n' "$dir" "$url" >"$2.tmp"
    mv "$2.tmp" "$2"
    ;;
  stop)
    [ -f "$2" ] || exit 0
    dir=$(head -n 1 "$2")
    bash "$setup" stop "$dir/pg" || true
    rm -rf "$dir" "$2"
    ;;
  *)
    echo "usage: pg_fixture.sh start|stop STATE" >&2
    exit 2
    ;;
esac
