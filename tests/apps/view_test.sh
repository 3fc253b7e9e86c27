#!/usr/bin/env bash
# tactus-view against a lockstep scenario run live (tactus scenario --live, slowed) over
# UDP multicast, in a network namespace the test creates, watched by headless Chromium:
# tests/python/view_browser_test.py. The screenshots stay in OUT. Exits 77 (skipped) without
# root, Chromium or the view's Python packages, 1 instead under TACTUS_REQUIRE_NETNS=1.
set -u
TACTUS=$1
PYTHON=$2
OUT=$3
HERE=$(cd "$(dirname "$0")" && pwd)
SRC=$(cd "$HERE/../.." && pwd)
. "$HERE/netns.sh"
URL='udpm://239.255.76.67:7667?ttl=0'
PORT=8765
LOG=$(mktemp)
PID=""
skip() {
  [ "${TACTUS_REQUIRE_NETNS:-0}" = 1 ] && { echo "FAIL: $*"; exit 1; }
  echo "SKIP: $*"; exit 77
}
fail() { echo "FAIL: $*"; echo "--- tactus-view log:"; cat "$LOG"; exit 1; }
cleanup() { [ -n "$PID" ] && kill "$PID" 2>/dev/null; netns_down; rm -f "$LOG"; }
trap cleanup EXIT
VIEW=$(dirname "$PYTHON")/tactus-view
"$PYTHON" -c "import tactus.view, viser, yourdfpy, selenium" 2>/dev/null && [ -x "$VIEW" ] ||
  skip "$PYTHON lacks tactus-view's packages (scripts/bootstrap.sh installs python/[view,test])"
[ -x /usr/bin/chromium ] && [ -x /usr/bin/chromedriver ] ||
  skip "no /usr/bin/chromium and chromedriver (scripts/bootstrap.sh installs chromium, chromium-driver)"
netns_up "tactus-view-$$"
# ip netns exec itself, not the in_ns function: $! must be tactus-view, not a subshell.
ip netns exec "$NS" "$VIEW" --lcm-url "$URL" --port "$PORT" --data-dir "$SRC" --exit-after-s 240 \
  > "$LOG" 2>&1 &
PID=$!
for _ in $(seq 1 100); do grep -q "tactus-view: http" "$LOG" && break; sleep 0.2; done
grep -q "tactus-view: http" "$LOG" || fail "tactus-view did not start"
in_ns "$PYTHON" "$HERE/../python/view_browser_test.py" "http://127.0.0.1:$PORT" "$OUT" \
  "$TACTUS" scenario "$SRC/config/scenarios/acquire_ball.yaml" --live --live-url "$URL" \
  --live-rate 0.2 --quiet ||
  fail "the view in the browser"
kill "$PID"; wait "$PID" 2>/dev/null; PID=""
echo "1 passed, 0 failed"
