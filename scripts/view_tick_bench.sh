#!/usr/bin/env bash
# The control tick with and without a viewer: tactusd in real time on the simulated bench for
# DURATION seconds (enabled, servoing), alone and then with tactus-view serving headless
# Chromium on the same machine, in a network namespace (root). Prints the daemon's own loop
# summary of each run (wake and compute p50/p99/max, overruns) for docs/benchmarks.md.
#
#   scripts/view_tick_bench.sh [--duration-s 60] [--build build]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$ROOT/build
DURATION=60
while [ $# -gt 0 ]; do
  case "$1" in
    --duration-s) DURATION=$2; shift 2 ;;
    --build) BUILD=$2; shift 2 ;;
    -h|--help) sed -n 2,8p "$0"; exit 0 ;;
    *) echo "view_tick_bench.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
PY=$ROOT/.venv/bin/python
. "$ROOT/tests/apps/netns.sh"
URL='udpm://239.255.76.67:7667?ttl=0'
PIDS=()
cleanup() { for p in "${PIDS[@]:-}"; do [ -n "$p" ] && kill "$p" 2>/dev/null || true; done; netns_down; }
trap cleanup EXIT
netns_up "tactus-viewbench-$$"

run() {  # run NAME WITH_VIEW
  local log; log=$(mktemp)
  # ip netns exec itself, not the in_ns function: $! must be the process, not a subshell.
  ip netns exec "$NS" "$BUILD/apps/tactusd/tactusd" --lcm-url "$URL" > "$log" 2>&1 &
  local daemon=$!
  sleep 1
  in_ns "$BUILD/apps/tactus/tactus" send enable --lcm-url "$URL" > /dev/null
  local extra=()
  if [ "$2" = 1 ]; then
    ip netns exec "$NS" "$ROOT/.venv/bin/tactus-view" --lcm-url "$URL" --port 8767 --data-dir "$ROOT" \
      --exit-after-s $((DURATION + 30)) > /dev/null 2>&1 &
    extra+=($!)
    sleep 2
    ip netns exec "$NS" "$PY" - "$DURATION" <<'PYEOF' &
import sys, time
duration = float(sys.argv[1])
sys.argv = ["view_tick_bench", "http://127.0.0.1:8767", "/tmp"]  # what the test module reads
sys.path.insert(0, "tests/python")
from view_browser_test import browser
d = browser()
d.get("http://127.0.0.1:8767")
try:
    time.sleep(duration - 3)  # quits before the daemon stops
finally:
    d.quit()
PYEOF
    extra+=($!)
  fi
  PIDS=("$daemon" "${extra[@]:-}")
  sleep "$DURATION"
  # The browser's script quits Chromium itself when its time is up: wait for it (killing
  # it first would leave Chromium running), then stop the viewer and the daemon.
  if [ "$2" = 1 ]; then wait "${extra[1]}" 2>/dev/null || true; kill "${extra[0]}" 2>/dev/null || true; fi
  kill -TERM "$daemon"; wait "$daemon" || true
  PIDS=()
  echo "$1: $(grep -o 'loop: .*' "$log")"
  rm -f "$log"
}
cd "$ROOT"
run "no viewer" 0
run "tactus-view + headless Chromium" 1
