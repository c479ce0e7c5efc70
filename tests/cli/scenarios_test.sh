#!/usr/bin/env bash
# The shipped demo scenarios are what their generators write (deterministic,
# fixed seeds): each scenarios/*.jsonl against its clients/python/make_*.py.
set -euo pipefail
python=$1 root=$2
status=0
for pair in make_demo:demo make_geo_demo:zurich make_landing_demo:landing; do
  gen=${pair%%:*} file=${pair##*:}
  if ! "$python" "$root/clients/python/$gen.py" | cmp - "$root/scenarios/$file.jsonl"; then
    echo "FAILED: scenarios/$file.jsonl is not what clients/python/$gen.py writes" >&2
    status=1
  fi
done
exit $status
