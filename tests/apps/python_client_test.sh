#!/usr/bin/env bash
# The Python package (python/, installed in the project's .venv by scripts/bootstrap.sh)
# against a real tactusd over UDP multicast, in a network namespace the test creates, with
# lcm-logger recording: tests/python/client_e2e_test.py. Exits 77 (skipped) without root or
# without the environment, 1 instead under TACTUS_REQUIRE_NETNS=1 (as .ci/run sets).
set -u
TACTUSD=$1
TACTUS=$2
PYTHON=$3
HERE=$(cd "$(dirname "$0")" && pwd)
. "$HERE/netns.sh"
URL='udpm://239.255.76.67:7667?ttl=0'
LOG=$(mktemp)
LCMLOG=$(mktemp -u /tmp/tactus-py-XXXXXX.lcmlog)
PID=""
LOGGER_PID=""
fail() { echo "FAIL: $*"; echo "--- tactusd log:"; cat "$LOG"; exit 1; }
cleanup() {
  [ -n "$PID" ] && kill "$PID" 2>/dev/null
  [ -n "$LOGGER_PID" ] && kill "$LOGGER_PID" 2>/dev/null
  netns_down; rm -f "$LOG" "$LCMLOG"
}
trap cleanup EXIT
if ! "$PYTHON" -c "import tactus, tactus.log" 2>/dev/null; then
  msg="$PYTHON cannot import tactus: run scripts/bootstrap.sh (it makes .venv with python/ in it)"
  [ "${TACTUS_REQUIRE_NETNS:-0}" = 1 ] && { echo "FAIL: $msg"; exit 1; }
  echo "SKIP: $msg"; exit 77
fi
LOGGER=$(command -v lcm-logger) || fail "lcm-logger not found (Debian liblcm-bin)"
netns_up "tactus-py-$$"
ip netns exec "$NS" "$LOGGER" --lcm-url="$URL" -f "$LCMLOG" > /dev/null 2>&1 &
LOGGER_PID=$!
ip netns exec "$NS" "$TACTUSD" --lcm-url "$URL" > "$LOG" 2>&1 &  # $! must be tactusd
PID=$!
sleep 1
kill -0 "$PID" 2>/dev/null || fail "tactusd did not start"
TEST="$HERE/../python/client_e2e_test.py"
in_ns "$PYTHON" "$TEST" "$URL" "$LCMLOG" "$TACTUS" session || fail "the Python client's session"
kill "$PID"; wait "$PID"; rc=$?; PID=""
[ $rc -eq 0 ] || fail "tactusd exited $rc"
kill -TERM "$LOGGER_PID"; wait "$LOGGER_PID" 2>/dev/null; LOGGER_PID=""  # (a background job ignores SIGINT)
"$PYTHON" "$TEST" "$URL" "$LCMLOG" "$TACTUS" log || fail "the log of the session"
echo "1 passed, 0 failed"
