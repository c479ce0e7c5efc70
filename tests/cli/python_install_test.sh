#!/usr/bin/env bash
# The Python client as the README says to use it: installed offline with
# pip into a fresh virtual environment, then the README's snippet run from
# another directory against a real uavrouted; and in place, through
# PYTHONPATH, from another directory too.
set -euo pipefail
uavrouted=$1 python=$2 client_dir=$(cd "$3" && pwd) readme=$4
. "$(dirname "$0")/cli_lib.sh"

# A copy, so that the build leaves nothing in the source tree.
cp -r "$client_dir" "$work/src"
"$python" -m venv --system-site-packages "$work/venv"
"$work/venv/bin/pip" install --quiet --no-build-isolation --no-index --no-cache-dir "$work/src" \
  > "$work/pip.log" 2>&1 || fail "pip install: $(cat "$work/pip.log")"

start_server
port=${UAVROUTE_SERVER##*:}

# The README's snippet: its indented block that imports the client.
"$python" - "$readme" "$port" > "$work/snippet.py" <<'PY'
import sys
text = open(sys.argv[1]).read()
blocks = [b for b in text.split("\n\n") if b.startswith("    ")]
snippet = next(b for b in blocks if "from uavroute_client import" in b)
print("\n".join(line[4:] for line in snippet.splitlines()).replace("7878", sys.argv[2]))
PY
grep -q "from uavroute_client import Client" "$work/snippet.py" || fail "no snippet in the README"

mkdir "$work/elsewhere"
cd "$work/elsewhere"
"$work/venv/bin/python" - <<PY
from uavroute_client import Client
with Client("127.0.0.1", $port) as c:
    c.call("mission.create", mission="demo", uavs=[{"id": "u", "x": 0, "y": 0}],
           destinations=[{"id": "d", "x": 30, "y": 40}])
PY
out=$("$work/venv/bin/python" "$work/snippet.py") || fail "the snippet failed (installed)"
[ "$out" = "100.0" ] || fail "installed: printed '$out', expected the cost 100.0"
out=$(PYTHONPATH="$client_dir" "$python" "$work/snippet.py") || fail "the snippet failed (PYTHONPATH)"
[ "$out" = "100.0" ] || fail "PYTHONPATH: printed '$out', expected the cost 100.0"
echo "python install: 2 passed, 0 failed"
