#!/usr/bin/env bash
# The live map in a real browser: installs the test's driver (playwright-core,
# from npm, into the build directory) and Debian's chromium when missing,
# then runs map_test.mjs against a uavrouted of its own.
#   tests/browser/run.sh UAVROUTED WORKDIR [SCREENSHOT.png]
# (the screenshot is of the geographic demo, scenarios/zurich.jsonl:
# docs/map.png is taken this way).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
uavrouted="$1"
work="$2"
mkdir -p "$work"
if ! command -v chromium >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  echo "browser test: installing chromium and npm (Debian)"
  apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
    chromium $(command -v npm >/dev/null 2>&1 || echo npm)
fi
# A machine where chromium cannot start (no binary, a broken install) skips
# the test, saying why (ctest: SKIP_RETURN_CODE 77); anything else fails it.
browser="$(command -v chromium || true)"
if [ -z "$browser" ] || ! timeout 60 "$browser" --headless=new --no-sandbox --disable-gpu \
    --dump-dom about:blank >/dev/null 2>"$work/chromium-probe.log"; then
  echo "browser test SKIPPED: chromium cannot run here (see $work/chromium-probe.log)"
  exit 77
fi
cp "$here/package.json" "$work/package.json"
if [ ! -d "$work/node_modules/playwright-core" ]; then
  (cd "$work" && npm install --no-audit --no-fund --loglevel=error)
fi
NODE_PATH="$work/node_modules" node "$here/map_test.mjs" "$uavrouted" "$work" \
  "$here/../../scenarios/zurich.jsonl" "${3:-}" "$browser"
